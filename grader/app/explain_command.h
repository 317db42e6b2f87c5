#pragma once
/// `grader explain [FAULT]`: the fault catalogue. Without FAULT, one line per fault; with it, the fault's
/// explanation, fix and what to look for in the source.

#include <CLI/CLI.hpp>
#include <string>

namespace grader::app {

struct ExplainOptions {
  std::string fault;            ///< a fault id ("l-not-normalised"); empty: list them all
  std::string language = "en";  ///< en | ca | es
};

CLI::App* addExplainCommand(CLI::App& app, ExplainOptions& options);
int runExplain(const ExplainOptions& options);

}  // namespace grader::app
