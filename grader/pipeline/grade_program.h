#pragma once
/// Grading a whole lab: the student's shader (gradeSubmission, unchanged) and, when the rubric has
/// [program], the student's Qt program built and run in the sandbox with its C++ tasks judged
/// (grader/program/). The one function the CLI's check and the batch scheduler call.
///
/// The program path runs first: the vertex shader the program loads is the one the vertex path grades
/// (when it is a file of the submission); the rubric's globs find it otherwise. A machine without the
/// program path's tools (bubblewrap, Qt 5, Xvfb) still grades the shader; the program criteria are then
/// "not run" with the reason, and the submission's grade is left empty (the verdict internal-error): a
/// grade is written only from the student's whole work.

#include <filesystem>
#include <string>

#include "grader/pipeline/grade_submission.h"

namespace grader::pipeline {

/// The program path's tools on this machine, found once per process; `problem` says what is missing.
/// Qt 5, make and g++ and Xvfb are looked for on the grader's PATH, in the folders the sandbox sees (under
/// /usr, /bin): a PATH without them is a machine without them.
struct ProgramTools {
  std::string problem;     ///< empty when every tool is there
  std::string spyLibrary;  ///< the GL spy (gl_spy.so beside the grader, or $GRADER_GL_SPY)
  std::string versions;    ///< "Qt 5.15.8, 12.2.0, bubblewrap 0.8.0" when every tool is there
};
const ProgramTools& programTools();

/// What besides the rubric's text changes a program result, for batch journal keys: the skeleton's content,
/// the harness and the GL spy the grader builds in, the tools' versions, and whether this machine has them
/// at all (a run without them is graded again once they are installed). Empty for a rubric without [program].
std::string programJournalStamp(const GradingSetup& setup);

/// Grades `submission` (a folder; a lone shader file when the rubric has no [program]) with `worker`.
/// `attempt` is 2 when this is the retry of a first run that timed out or was stopped by the machine
/// (deservesRetry): the shader's messages and the program's time-out then say so.
SubmissionResult gradeLab(const GradingSetup& setup, const std::filesystem::path& submission, sandbox::WorkerProcess& worker,
                          int attempt = 1);
/// The same with a worker started for this submission alone; a run stopped for a reason of the machine is
/// retried once (as gradeSubmission does).
SubmissionResult gradeLab(const GradingSetup& setup, const std::filesystem::path& submission);

}  // namespace grader::pipeline
