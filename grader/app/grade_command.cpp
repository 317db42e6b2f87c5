#include "grader/app/grade_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "grader/app/exit_codes.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/report.h"

namespace grader::app {

CLI::App* addGradeCommand(CLI::App& app, GradeOptions& options) {
  CLI::App* grade = app.add_subcommand("grade", "Grade every submission folder in a directory");
  grade->add_option("directory", options.directory, "a folder holding one sub-folder per student")->required();
  addRubricOptions(*grade, options.rubric);
  addOutputOptions(*grade, options.output);
  return grade;
}

int runGrade(const GradeOptions& options) {
  std::variant<Grading, ExitCode> prepared = prepareGrading(options.rubric);
  if (const ExitCode* failed = std::get_if<ExitCode>(&prepared)) return toInt(*failed);
  const Grading& grading = std::get<Grading>(prepared);
  const pipeline::GradingSetup& setup = grading.setup;
  std::error_code ec;
  if (!std::filesystem::is_directory(options.directory, ec)) {
    std::cerr << "grader: " << options.directory << " is not a folder: give the folder that holds one folder per "
              << "student\n";
    return toInt(ExitCode::UsageError);
  }
  std::vector<std::filesystem::path> submissions;
  for (const auto& entry : std::filesystem::directory_iterator(options.directory, ec))
    if (entry.is_directory(ec) && entry.path().filename().string().front() != '.') submissions.push_back(entry.path());
  std::sort(submissions.begin(), submissions.end());
  if (submissions.empty()) {
    std::cerr << "grader: " << options.directory << " holds no submission folders\n";
    return toInt(ExitCode::UsageError);
  }

  std::vector<pipeline::SubmissionResult> results;
  for (const std::filesystem::path& submission : submissions) {
    results.push_back(pipeline::gradeSubmission(setup, submission));
    results.back().submission = submission.filename().string();
  }
  const report::ReportContext context{setup.rubric, grading.catalogue, reportLanguage(options.output, setup.rubric)};
  std::cout << (options.output.format == "json" ? report::jsonBatchReport(results, context)
                                                : report::textTable(results, context));
  const bool allGraded = std::all_of(results.begin(), results.end(),
                                     [](const pipeline::SubmissionResult& r) { return pipeline::isGraded(r.verdict); });
  return toInt(allGraded ? ExitCode::Passed : ExitCode::CouldNotGrade);
}

}  // namespace grader::app
