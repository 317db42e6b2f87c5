#include "grader/app/check_command.h"

#include <fstream>
#include <iostream>
#include <sstream>

#include "grader/app/exit_codes.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/report.h"

namespace grader::app {
namespace {

/// The graded shader's text, for quoting lines in the report (at most the size glslang accepts).
std::string readForQuoting(const pipeline::SubmissionResult& result) {
  std::filesystem::path file = result.submission;
  if (std::filesystem::is_directory(file)) file /= result.shaderPath;
  std::ifstream in(file, std::ios::binary);
  std::string text(1024 * 1024, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.find('\0') != std::string::npos) return "";
  std::string clean;
  for (char c : text) if (c != '\r') clean += c;
  return clean;
}

}  // namespace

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
    std::cout << report::textReport(result, context, readForQuoting(result), {stdoutIsColourTerminal(), options.verbose});
  }
  if (result.verdict == pipeline::Verdict::Passed) return toInt(ExitCode::Passed);
  return toInt(pipeline::isGraded(result.verdict) ? ExitCode::FailedCriteria : ExitCode::CouldNotGrade);
}

}  // namespace grader::app
