#include "grader/app/check_command.h"

#include <iostream>

#include "grader/app/exit_codes.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/report.h"

namespace grader::app {

CLI::App* addCheckCommand(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand("check", "Grade one vertex shader (a .vert file or a submission folder)");
  check->add_option("path", options.path, "the .vert file or the submission folder")->required();
  addRubricOptions(*check, options.rubric);
  addOutputOptions(*check, options.output);
  check->add_flag("-v,--verbose", options.verbose, "show every criterion's explanation and every scenario");
  return check;
}

int runCheck(const CheckOptions& options) {
  std::variant<Grading, ExitCode> prepared = prepareGrading(options.rubric);
  if (const ExitCode* failed = std::get_if<ExitCode>(&prepared)) return toInt(*failed);
  const Grading& grading = std::get<Grading>(prepared);
  const pipeline::SubmissionResult result = pipeline::gradeSubmission(grading.setup, options.path);

  const report::ReportContext context{grading.setup.rubric, grading.catalogue,
                                      reportLanguage(options.output, grading.setup.rubric)};
  if (options.output.format == "json") {
    std::cout << report::jsonReport(result, context);
  } else {
    std::cout << report::textReport(result, context, pipeline::shaderTextForQuoting(result), {stdoutIsColourTerminal(), options.verbose});
  }
  if (result.verdict == pipeline::Verdict::Passed) return toInt(ExitCode::Passed);
  return toInt(pipeline::isGraded(result.verdict) ? ExitCode::FailedCriteria : ExitCode::CouldNotGrade);
}

}  // namespace grader::app
