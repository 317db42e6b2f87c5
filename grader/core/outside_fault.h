#pragma once
/// The grader's error model for what is not the student's work (DESIGN.md: a grade is written only from the
/// student's own work). A stage that fails for a reason outside the student's submission says so with an
/// OutsideFault, never with a verdict about the work: the instructor's input (a folder the grader may not read,
/// two students with one participant number), the machine (a full disk, a worker killed from outside, a machine
/// too busy to run it) or the grader itself (its worker would not start, an exception). Such a submission gets
/// an empty grade, the instructor a reason with what to do, the student a sentence that is not about their
/// work, and a retry: once within the run, then on every --resume until it is graded.

#include <string>

namespace grader {

/// Whose the failure is. None of them is the student's.
enum class FaultOrigin {
  Instructor,  ///< the instructor's input: permissions, the class-wide disk limit, a download that mixes students
  Machine,     ///< the grading machine: a full disk, a worker killed from outside (the OOM killer), too busy
  Grader,      ///< the grader: its worker could not start or answered badly, an internal error
};
/// "instructor", "machine", "grader".
const char* faultOriginName(FaultOrigin origin);

struct OutsideFault {
  FaultOrigin origin = FaultOrigin::Grader;
  /// What failed, where (paths of the grading machine allowed) and what to do: "cannot read /srv/lab3/anna/shaders
  /// (permission denied): give the grader read access (chmod -R a+rX ...), then run again with --resume".
  std::string forInstructor;
  /// What the student reads: never about their work, no path of the grading machine ("the grader could not
  /// read your files: this is not a problem of your work, and it will be graded again").
  std::string forStudent;
};

}  // namespace grader
