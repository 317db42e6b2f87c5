#include "grader/app/merge_command.h"

#include <filesystem>
#include <iostream>

#include "grader/app/common.h"
#include "grader/app/exit_codes.h"
#include "grader/batch/merge.h"

namespace grader::app {

CLI::App* addMergeCommand(CLI::App& app, MergeOptions& options) {
  CLI::App* merge = app.add_subcommand("merge", "Join the output folders of `grader grade --shard K/N` runs");
  merge->add_option("-o,--out", options.outFolder, "the merged output folder")->required();
  merge->add_option("shards", options.shards, "the shards' output folders")->required();
  return merge;
}

int runMerge(const MergeOptions& options) {
  const std::vector<std::filesystem::path> shards(options.shards.begin(), options.shards.end());
  Result<batch::MergeOutcome> merged = batch::mergeShards(options.outFolder, shards);
  if (!merged) {
    printDiagnostics(std::cerr, merged.diagnostics());
    return toInt(ExitCode::UsageError);
  }
  std::cout << "merged " << shards.size() << " shards: " << merged->records.size() << " students into "
            << options.outFolder << "\n";
  return toInt(ExitCode::Passed);
}

}  // namespace grader::app
