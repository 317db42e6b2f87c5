#pragma once
/// `grader merge --out DIR SHARD...`: joins shard output folders into one gradebook (batch/merge.h).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace grader::app {

struct MergeOptions {
  std::string outFolder;
  std::vector<std::string> shards;
  std::string language = "en";
};

CLI::App* addMergeCommand(CLI::App& app, MergeOptions& options);
int runMerge(const MergeOptions& options);

}  // namespace grader::app
