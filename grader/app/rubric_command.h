#pragma once
/// `grader rubric check FILE`: validates a rubric and shows what it will do, with a power analysis: for each
/// catalogue fault, whether this rubric's scenarios detect it and name it, and which criteria it costs.

#include <CLI/CLI.hpp>
#include <string>

namespace grader::app {

struct RubricCheckOptions {
  std::string rubric;  ///< a TOML file, or builtin:ID
  bool pairs = false;  ///< also analyse every pair of faults (a few seconds)
};

CLI::App* addRubricCommand(CLI::App& app, RubricCheckOptions& options);
int runRubricCheck(const RubricCheckOptions& options);

}  // namespace grader::app
