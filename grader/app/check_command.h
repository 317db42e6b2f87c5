#pragma once
/// `grader check PATH`: grade one shader or one submission folder and show the result.

#include <CLI/CLI.hpp>
#include <string>

#include "grader/app/common.h"

namespace grader::app {

struct CheckOptions {
  std::string path;
  RubricOptions rubric;
  OutputOptions output;
  bool verbose = false;
};

/// Registers the subcommand; `options` must outlive parsing.
CLI::App* addCheckCommand(CLI::App& app, CheckOptions& options);
int runCheck(const CheckOptions& options);

}  // namespace grader::app
