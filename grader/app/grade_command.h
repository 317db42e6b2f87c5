#pragma once
/// `grader grade DIR`: grade every submission folder in DIR, one after another, and print a table.

#include <CLI/CLI.hpp>
#include <string>

#include "grader/app/common.h"

namespace grader::app {

struct GradeOptions {
  std::string directory;
  RubricOptions rubric;
  OutputOptions output;
};

CLI::App* addGradeCommand(CLI::App& app, GradeOptions& options);
int runGrade(const GradeOptions& options);

}  // namespace grader::app
