// grader: the command line. Parses arguments, runs one subcommand, maps its outcome to an exit code.
// The only place exceptions are caught; nothing below calls exit().

#include <CLI/CLI.hpp>
#include <iostream>

#include "grader/app/check_command.h"
#include "grader/app/exit_codes.h"
#include "grader/app/explain_command.h"
#include "grader/app/grade_command.h"
#include "grader/app/merge_command.h"
#include "grader/app/rubric_command.h"
#include "grader/core/process_memory.h"

int main(int argc, char** argv) {
  using namespace grader::app;
  grader::keepFreedMemoryForReuse();
  CLI::App app{"grader: grades GLSL lighting shaders (Lambert / Phong per vertex) against a reference"};
  app.require_subcommand(1);
  CheckOptions check;
  GradeOptions grade;
  ExplainOptions explain;
  RubricCheckOptions rubricCheck;
  MergeOptions merge;
  CLI::App* checkCommand = addCheckCommand(app, check);
  CLI::App* gradeCommand = addGradeCommand(app, grade);
  CLI::App* explainCommand = addExplainCommand(app, explain);
  CLI::App* rubricCheckCommand = addRubricCommand(app, rubricCheck);
  CLI::App* mergeCommand = addMergeCommand(app, merge);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return toInt(ExitCode::UsageError);
  }
  try {
    if (checkCommand->parsed()) return runCheck(check);
    if (gradeCommand->parsed()) return runGrade(grade);
    if (explainCommand->parsed()) return runExplain(explain);
    if (rubricCheckCommand->parsed()) return runRubricCheck(rubricCheck);
    if (mergeCommand->parsed()) return runMerge(merge);
  } catch (const std::exception& e) {
    std::cerr << "grader: internal error: " << e.what() << "\n";
    return toInt(ExitCode::CouldNotGrade);
  }
  return toInt(ExitCode::UsageError);
}
