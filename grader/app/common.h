#pragma once
/// What the subcommands share: choosing the rubric, finding the worker, printing diagnostics.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "grader/core/result.h"
#include "grader/app/exit_codes.h"
#include "grader/diagnose/catalogue.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/html_report.h"
#include "grader/rubric/rubric.h"

namespace grader::app {

/// Options every grading subcommand takes.
struct RubricOptions {
  std::string rubricPath;  ///< empty: the built-in default; "builtin:ID" picks another built-in rubric
  std::optional<double> timeoutSeconds;  ///< overrides the rubric's limit
  std::optional<double> memoryMiB;       ///< overrides the rubric's limit
};

/// Registers --rubric, --timeout and --memory-mib on a grading subcommand.
void addRubricOptions(CLI::App& command, RubricOptions& options);

/// A CLI11 check for a number option: a finite number (not nan, not inf) from `min` to `max`. CLI::Range alone
/// lets NaN through (every comparison with NaN is false), which would turn a limit off.
CLI::Validator finiteRange(double min, double max);
/// A format a report is written in.
enum class ReportFormat { Text, Json, Junit, Github, Gradescope, Html };
const char* reportFormatName(ReportFormat format);

/// One value of check's --format: a format and where it goes.
struct ReportDestination {
  ReportFormat format = ReportFormat::Text;
  std::string path;  ///< the file to write (atomically); empty: stdout
};

/// How results are shown.
struct OutputOptions {
  std::string format = "text";  ///< grade's --format: text | json
  /// check's --format values as given, each FORMAT or FORMAT=PATH (parseReportDestinations reads them);
  /// none: text on stdout.
  std::vector<std::string> formats;
  std::string language;         ///< en | ca | es; empty: the rubric's
  std::string githubSummary;    ///< check --github-summary: where the github format appends its Markdown summary
  std::string githubPathPrefix; ///< check --github-path-prefix: prepended to the shader's path in annotations
};

/// Registers --format (one of text, json) and --lang: grade's options.
void addOutputOptions(CLI::App& command, OutputOptions& options);

/// Registers check's output options: --format (repeatable, FORMAT or FORMAT=PATH), --lang, --github-summary,
/// --github-path-prefix.
void addReportOutputOptions(CLI::App& command, OutputOptions& options);

/// The destinations check's --format values ask for, in the order given, or usage errors (one per bad value):
/// an unknown format, an empty path, a path whose folder does not exist or that is a folder, two values for
/// stdout, a path given twice; and --github-summary's folder not existing. No value: text on stdout.
Result<std::vector<ReportDestination>> parseReportDestinations(const OutputOptions& options);

/// Where the github format's step summary goes: --github-summary, else $GITHUB_STEP_SUMMARY, else "" (none).
std::string githubSummaryPath(const OutputOptions& options);

/// Writes `text` to `path` atomically (a temporary file beside it, then renamed over it).
Status writeReportFile(const std::string& path, const std::string& text);

/// Appends `text` to `path` (created when missing), as GitHub expects of $GITHUB_STEP_SUMMARY.
Status appendToFile(const std::string& path, const std::string& text);

/// The language to report in: --lang, else the rubric's.
diagnose::Language reportLanguage(const OutputOptions& options, const rubric::Rubric& rubric);

/// The rubric to grade with, or the diagnostics of a bad one.
Result<rubric::Rubric> chooseRubric(const RubricOptions& options);

/// Everything a grading subcommand needs: the set-up for the rubric, and the fault texts.
struct Grading {
  pipeline::GradingSetup setup;
  diagnose::Catalogue catalogue;
};

/// The grading set-up for `options`, or the exit code to return after the reasons were printed to stderr
/// (a bad rubric is a usage error).
std::variant<Grading, ExitCode> prepareGrading(const RubricOptions& options);

/// The worker executable: $GRADER_WORKER, else grader-worker beside this executable.
std::string workerExecutable();

void printDiagnostics(std::ostream& out, const Diagnostics& diagnostics);

/// What draws report.html's pictures, its module (report::ImageCodec::defaultModulePath()) loading on a thread
/// of its own meanwhile: OpenImageIO's libraries take about 0.3 s, which the grading need not wait for.
std::unique_ptr<report::PictureMaker> startPictures();
/// When the pictures' module could not be loaded, tells whoever runs the command on stderr that report.html
/// has no pictures, and why.
void announcePictures(const report::PictureMaker& pictures);

/// True when `out` is a terminal that takes ANSI colours.
bool stdoutIsColourTerminal();

}  // namespace grader::app
