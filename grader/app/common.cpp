#include "grader/app/common.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "grader/rubric/load.h"

namespace grader::app {

void addRubricOptions(CLI::App& command, RubricOptions& options) {
  command.add_option("--rubric", options.rubricPath,
                     "rubric TOML file, or builtin:ID (default: builtin:" + std::string(rubric::kDefaultRubricId) + ")");
  command.add_option("--timeout", options.timeoutSeconds, "seconds before a shader counts as hanging")
      ->check(CLI::Range(0.5, 600.0));
  command.add_option("--memory-mib", options.memoryMiB, "address-space limit of a worker process, MiB")
      ->check(CLI::Range(256.0, 65536.0));
}

void addOutputOptions(CLI::App& command, OutputOptions& options) {
  command.add_option("--format", options.format, "text or json")->check(CLI::IsMember({"text", "json"}));
  command.add_option("--lang", options.language, "feedback language: en, ca or es (default: the rubric's)")
      ->check(CLI::IsMember({"en", "ca", "es"}));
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

bool stdoutIsColourTerminal() {
  const char* term = std::getenv("TERM");
  return ::isatty(STDOUT_FILENO) != 0 && std::getenv("NO_COLOR") == nullptr && term != nullptr &&
         std::string(term) != "dumb";
}

}  // namespace grader::app
