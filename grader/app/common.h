#pragma once
/// What the subcommands share: choosing the rubric, finding the worker, printing diagnostics.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <optional>
#include <string>
#include <variant>

#include "grader/core/result.h"
#include "grader/app/exit_codes.h"
#include "grader/diagnose/catalogue.h"
#include "grader/pipeline/grade_submission.h"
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
/// How results are shown.
struct OutputOptions {
  std::string format = "text";  ///< text | json
  std::string language;         ///< en | ca | es; empty: the rubric's
};

/// Registers --format and --lang.
void addOutputOptions(CLI::App& command, OutputOptions& options);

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

/// True when `out` is a terminal that takes ANSI colours.
bool stdoutIsColourTerminal();

}  // namespace grader::app
