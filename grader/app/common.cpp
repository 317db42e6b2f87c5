#include "grader/app/common.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <ostream>

#include "grader/batch/class_outputs.h"
#include "grader/rubric/load.h"

namespace grader::app {

CLI::Validator finiteRange(double min, double max) {
  const std::string range = "[" + CLI::detail::to_string(min) + " - " + CLI::detail::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double value = std::strtod(begin, &end);
        if (end == begin || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(value)) return "'" + text + "' is not a finite number";
        if (value < min || value > max) return "'" + text + "' is not in " + range;
        return "";
      },
      "NUMBER in " + range, "FINITE_RANGE");
}

void addRubricOptions(CLI::App& command, RubricOptions& options) {
  command.add_option("--rubric", options.rubricPath,
                     "rubric TOML file, or builtin:ID (default: builtin:" + std::string(rubric::kDefaultRubricId) + ")");
  command.add_option("--timeout", options.timeoutSeconds,
                     "processor seconds one submission may use before it counts as hanging (default: the rubric's)")
      ->check(finiteRange(0.5, 600.0));
  command.add_option("--memory-mib", options.memoryMiB, "address-space limit of a worker process, MiB")
      ->check(finiteRange(rubric::kMinWorkerMemoryMiB, 65536.0));
}

void addOutputOptions(CLI::App& command, OutputOptions& options) {
  command.add_option("--format", options.format, "text or json")->check(CLI::IsMember({"text", "json"}));
  command.add_option("--lang", options.language, "feedback language: en, ca or es (default: the rubric's)")
      ->check(CLI::IsMember({"en", "ca", "es"}));
}

namespace {

struct NamedFormat {
  ReportFormat format;
  const char* name;
};
constexpr std::array<NamedFormat, 6> kReportFormats{{{ReportFormat::Text, "text"},
                                                     {ReportFormat::Json, "json"},
                                                     {ReportFormat::Junit, "junit"},
                                                     {ReportFormat::Github, "github"},
                                                     {ReportFormat::Gradescope, "gradescope"},
                                                     {ReportFormat::Html, "html"}}};

/// Why `path` cannot be written as a report file, or "" when it can be: its folder must exist.
std::string unwritablePathReason(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "'" + path + "' is a folder, not a file";
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec)) return "there is no folder '" + folder.string() + "'";
  return "";
}

}  // namespace

const char* reportFormatName(ReportFormat format) {
  for (const NamedFormat& f : kReportFormats)
    if (f.format == format) return f.name;
  return "text";
}

void addReportOutputOptions(CLI::App& command, OutputOptions& options) {
  command
      .add_option("--format", options.formats,
                  "FORMAT or FORMAT=PATH, repeatable; FORMAT: text, json, junit, github, gradescope or html. Without a "
                  "path to stdout (one at most), with one written to that file (default: text)")
      ->allow_extra_args(false)
      ->type_name("FORMAT[=PATH]");
  command.add_option("--lang", options.language, "feedback language: en, ca or es (default: the rubric's)")
      ->check(CLI::IsMember({"en", "ca", "es"}));
  command.add_option("--github-summary", options.githubSummary,
                     "with --format github: append a Markdown summary to this file (default: $GITHUB_STEP_SUMMARY)");
  command.add_option("--github-path-prefix", options.githubPathPrefix,
                     "with --format github: prepended to the shader's path in annotations (the path from the "
                     "repository's root to where grader runs)");
}

Result<std::vector<ReportDestination>> parseReportDestinations(const OutputOptions& options) {
  namespace fs = std::filesystem;
  std::vector<ReportDestination> destinations;
  Diagnostics errors;
  const auto error = [&errors](const std::string& value, const std::string& message, const std::string& hint = "") {
    errors.push_back({Severity::Error, {}, "--format " + value + ": " + message, hint});
  };
  std::string stdoutValue;  // the value that goes to stdout, once one does
  std::vector<std::string> paths;  // lexically normal, to find one given twice
  std::vector<std::string> values = options.formats;
  if (values.empty()) values.push_back("text");
  for (const std::string& value : values) {
    const std::size_t equals = value.find('=');
    const std::string name = value.substr(0, equals);
    const auto known = std::find_if(kReportFormats.begin(), kReportFormats.end(),
                                    [&name](const NamedFormat& f) { return name == f.name; });
    if (known == kReportFormats.end()) {
      error(value, "unknown format '" + name + "'", "use text, json, junit, github, gradescope or html, each alone or as FORMAT=PATH");
      continue;
    }
    ReportDestination destination{known->format, equals == std::string::npos ? "" : value.substr(equals + 1)};
    if (equals != std::string::npos && destination.path.empty()) {
      error(value, "no file after '='", "write " + name + "=PATH, or " + name + " alone for stdout");
      continue;
    }
    if (destination.path.empty()) {
      if (!stdoutValue.empty()) {
        error(value, "'" + stdoutValue + "' already goes to stdout", "give all formats but one a file: " + name + "=PATH");
        continue;
      }
      stdoutValue = value;
    } else {
      if (const std::string reason = unwritablePathReason(destination.path); !reason.empty()) {
        error(value, "cannot write the report: " + reason);
        continue;
      }
      const std::string normal = fs::path(destination.path).lexically_normal().string();
      if (std::find(paths.begin(), paths.end(), normal) != paths.end()) {
        error(value, "'" + destination.path + "' is given twice");
        continue;
      }
      paths.push_back(normal);
    }
    destinations.push_back(std::move(destination));
  }
  if (!options.githubSummary.empty()) {
    if (const std::string reason = unwritablePathReason(options.githubSummary); !reason.empty())
      errors.push_back({Severity::Error, {}, "--github-summary " + options.githubSummary + ": " + reason, ""});
  }
  if (!errors.empty()) return Failure{std::move(errors)};
  return destinations;
}

std::string githubSummaryPath(const OutputOptions& options) {
  if (!options.githubSummary.empty()) return options.githubSummary;
  if (const char* env = std::getenv("GITHUB_STEP_SUMMARY"); env != nullptr) return env;
  return "";
}

Status writeReportFile(const std::string& path, const std::string& text) {
  return batch::writeFileAtomically(path, text);
}

Status appendToFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << text;
  out.flush();
  if (!out) return fail("cannot append to " + path + ": " + std::strerror(errno), {path, 0, 0});
  return success();
}

diagnose::Language reportLanguage(const OutputOptions& options, const rubric::Rubric& rubric) {
  return diagnose::parseLanguage(options.language.empty() ? rubric.language : options.language)
      .value_or(diagnose::Language::English);
}

Result<rubric::Rubric> chooseRubric(const RubricOptions& options) {
  Result<rubric::Rubric> chosen = [&]() -> Result<rubric::Rubric> {
    if (options.rubricPath.empty()) return rubric::builtInRubric(rubric::kDefaultRubricId);
    if (options.rubricPath.rfind("builtin:", 0) == 0) return rubric::builtInRubric(options.rubricPath.substr(8));
    return rubric::loadRubricFile(options.rubricPath);
  }();
  if (chosen && options.timeoutSeconds) chosen->limits.timeoutSeconds = *options.timeoutSeconds;
  if (chosen && options.memoryMiB) chosen->limits.memoryMiB = *options.memoryMiB;
  return chosen;
}

std::variant<Grading, ExitCode> prepareGrading(const RubricOptions& options) {
  Result<rubric::Rubric> rubric = chooseRubric(options);
  if (!rubric) {
    printDiagnostics(std::cerr, rubric.diagnostics());
    return ExitCode::UsageError;
  }
  Result<diagnose::Catalogue> catalogue = diagnose::Catalogue::builtIn();
  if (!catalogue) {
    printDiagnostics(std::cerr, catalogue.diagnostics());
    return ExitCode::CouldNotGrade;
  }
  Grading grading{pipeline::makeGradingSetup(std::move(rubric).value(), workerExecutable()), std::move(catalogue).value()};
  // $GRADER_GL_SETTINGS=mesa-default: every shader under Mesa's own settings (the fast ones are proven to grade
  // the same: glsl/fast_gl.h; this is the way to see it, or to rule them out).
  if (const char* gl = std::getenv("GRADER_GL_SETTINGS"); gl != nullptr && *gl != '\0') {
    const std::string value = gl;
    if (value == sandbox::glSettingsName(sandbox::GlSettings::MesaDefault)) {
      grading.setup.glSettings = sandbox::GlSettings::MesaDefault;
    } else if (value != sandbox::glSettingsName(sandbox::GlSettings::Fast)) {
      std::cerr << "grader: GRADER_GL_SETTINGS=" << value << " is not a GL setting: use fast (the default) or "
                << "mesa-default\n";
      return ExitCode::UsageError;
    }
  }
  if (grading.setup.scenarios.empty()) {
    std::cerr << grading.setup.rubric.origin << ": error: the rubric's [scenarios] leave no scenario to grade with\n";
    return ExitCode::UsageError;
  }
  return grading;
}

std::string workerExecutable() {
  if (const char* env = std::getenv("GRADER_WORKER"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "grader-worker";
  return (self.parent_path() / "grader-worker").string();
}

void printDiagnostics(std::ostream& out, const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) out << formatDiagnostic(d) << "\n";
}

std::unique_ptr<report::PictureMaker> startPictures() {
  std::shared_future<report::PictureCodec> loading =
      std::async(std::launch::async, [] { return report::ImageCodec::load(report::ImageCodec::defaultModulePath()); })
          .share();
  return std::make_unique<report::PictureMaker>(std::move(loading));
}

void announcePictures(const report::PictureMaker& pictures) {
  if (const report::PictureCodec& codec = pictures.codec(); !codec) {
    std::cerr << "grader: report.html has no pictures (the grades do not depend on them):\n";
    printDiagnostics(std::cerr, codec.diagnostics());
  }
}

bool stdoutIsColourTerminal() {
  const char* term = std::getenv("TERM");
  return ::isatty(STDOUT_FILENO) != 0 && std::getenv("NO_COLOR") == nullptr && term != nullptr &&
         std::string(term) != "dumb";
}

}  // namespace grader::app
