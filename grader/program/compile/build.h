#pragma once
/// The program path's build stage: qmake and make of a laid-out build tree, in the sandbox, under the
/// rubric's time limit. Compiler and linker errors become diagnostics in the student's terms (their file
/// and line; a course file or the grader's harness named as such).

#include <string>

#include "grader/core/diagnostic.h"
#include "grader/program/jail/jail.h"
#include "grader/program/project/project.h"

namespace grader::program {

enum class BuildStatus {
  Built,
  Failed,        ///< qmake or the compiler or the linker refused the project: the student's errors
  TimedOut,      ///< the build went past its time limit
  GraderFailed,  ///< only the grader's own sources (its harness, the main it wrote) failed to compile
};

struct BuildOutcome {
  BuildStatus status = BuildStatus::Failed;
  Diagnostics diagnostics;    ///< errors (and the first warnings) with file:line, in the student's terms
  std::string executable;     ///< inside the sandbox, when built ("/work/src/Lab3/Lab3")
  double seconds = 0.0;
  std::string log;            ///< qmake's and make's output, cut to its first 256 KiB
};

struct BuildOptions {
  double timeoutSeconds = 300.0;
  double memoryMiB = 4096.0;
  int jobs = 1;  ///< make -j
};

/// Builds `tree` (qmake, then make) in the sandbox, the grader's sources (tree.graderSources) added to the
/// project's after its .pro is read. Fails only when the sandbox cannot be started.
Result<BuildOutcome> buildProject(const Jail& jail, const BuildTree& tree, const BuildOptions& options);

/// The diagnostics in a build log (GCC's "file:line:col: error: ...", the linker's "undefined reference",
/// qmake's and make's errors), with the paths as the student names them. Public for its tests.
Diagnostics parseBuildLog(const std::string& log, const BuildTree& tree);

/// Whether a diagnostic of parseBuildLog is in one of the grader's own sources.
bool inGraderSource(const Diagnostic& diagnostic);

}  // namespace grader::program
