#include "grader/app/check_command.h"

#include <algorithm>
#include <iostream>
#include <optional>

#include "grader/app/exit_codes.h"
#include "grader/pipeline/grade_program.h"
#include "grader/report/formats.h"
#include "grader/report/html_report.h"
#include "grader/report/report.h"

namespace grader::app {

CLI::App* addCheckCommand(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand("check", "Grade one vertex shader (a .vert file or a submission folder)");
  check->add_option("path", options.path, "the .vert file or the submission folder")->required();
  addRubricOptions(*check, options.rubric);
  addReportOutputOptions(*check, options.output);
  check->add_flag("-v,--verbose", options.verbose, "show every criterion's explanation and every scenario");
  return check;
}

namespace {

/// The report in `format`. Colours only for text on a terminal.
std::string reportText(ReportFormat format, bool toStdout, const pipeline::GradingSetup& setup,
                       const pipeline::SubmissionResult& result, const report::ReportContext& context,
                       const std::string& source, const CheckOptions& options, const report::PictureMaker* pictures) {
  switch (format) {
    case ReportFormat::Text:
      return report::textReport(result, context, source, {toStdout && stdoutIsColourTerminal(), options.verbose});
    case ReportFormat::Json: return report::jsonReport(result, context);
    case ReportFormat::Junit: return report::junitReport(result, context, source);
    case ReportFormat::Github:
      return report::githubAnnotations(result, context, {options.output.githubPathPrefix});
    case ReportFormat::Gradescope: return report::gradescopeResults(result, context, source);
    case ReportFormat::Html: return report::htmlPage(*pictures, setup, result, context, source);  // made for html
  }
  return "";
}

}  // namespace

int runCheck(const CheckOptions& options) {
  const Result<std::vector<ReportDestination>> destinations = parseReportDestinations(options.output);
  if (!destinations) {
    printDiagnostics(std::cerr, destinations.diagnostics());
    return toInt(ExitCode::UsageError);
  }
  std::variant<Grading, ExitCode> prepared = prepareGrading(options.rubric);
  if (const ExitCode* failed = std::get_if<ExitCode>(&prepared)) return toInt(*failed);
  Grading& grading = std::get<Grading>(prepared);
  grading.setup.pictures = std::any_of(destinations->begin(), destinations->end(),
                                       [](const ReportDestination& d) { return d.format == ReportFormat::Html; });
  // The pictures' module is loaded only when a page with pictures is asked for (it brings OpenImageIO).
  std::unique_ptr<report::PictureMaker> pictures;
  if (grading.setup.pictures) pictures = startPictures();
  const pipeline::SubmissionResult result = pipeline::gradeLab(grading.setup, options.path);
  // Not graded for a reason outside the student's work: the report says so to the student; whoever runs the
  // check also learns what failed and what to do.
  if (result.outsideFault) std::cerr << "grader: " << result.outsideFault->forInstructor << "\n";

  const report::ReportContext context{grading.setup.rubric, grading.catalogue,
                                      reportLanguage(options.output, grading.setup.rubric)};
  const std::string source = pipeline::shaderTextForQuoting(result);
  bool written = true;
  bool github = false;
  for (const ReportDestination& destination : *destinations) {
    github = github || destination.format == ReportFormat::Github;
    const std::string text = reportText(destination.format, destination.path.empty(), grading.setup, result, context, source, options,
                                         pictures.get());
    if (destination.path.empty()) {
      std::cout << text;
    } else if (const Status status = writeReportFile(destination.path, text); !status) {
      printDiagnostics(std::cerr, status.diagnostics());
      written = false;
    }
  }
  if (const std::string summary = github ? githubSummaryPath(options.output) : ""; !summary.empty()) {
    const report::GithubOptions githubOptions{options.output.githubPathPrefix};
    if (const Status status = appendToFile(summary, report::githubStepSummary(result, context, source, githubOptions));
        !status) {
      printDiagnostics(std::cerr, status.diagnostics());
      written = false;
    }
  }
  if (pictures) announcePictures(*pictures);
  if (!written) return toInt(ExitCode::CouldNotGrade);
  if (result.verdict == pipeline::Verdict::Passed) return toInt(ExitCode::Passed);
  return toInt(pipeline::isGraded(result.verdict) ? ExitCode::FailedCriteria : ExitCode::CouldNotGrade);
}

}  // namespace grader::app
