#pragma once
/// The grader's exit codes: stable, documented in README.md. Scripts and CI rely on them.

namespace grader::app {

enum class ExitCode : int {
  Passed = 0,          ///< check: every criterion passed; grade: every submission was graded
  FailedCriteria = 1,  ///< check: graded, some criteria failed (incl. compile errors, empty files)
  CouldNotGrade = 2,   ///< no shader found, it hung or crashed the compiler, or the grader failed
  UsageError = 3,      ///< bad command line or bad rubric
};

inline int toInt(ExitCode code) { return static_cast<int>(code); }

}  // namespace grader::app
