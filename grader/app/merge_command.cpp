#include "grader/app/merge_command.h"

#include <filesystem>
#include <iostream>

#include "grader/app/common.h"
#include "grader/app/exit_codes.h"
#include "grader/batch/merge.h"
#include "grader/batch/output_folder.h"

namespace grader::app {

CLI::App* addMergeCommand(CLI::App& app, MergeOptions& options) {
  CLI::App* merge = app.add_subcommand("merge", "Join the output folders of `grader grade --shard K/N` runs");
  merge->add_option("-o,--out", options.outFolder, "the merged output folder")->required();
  merge->add_option("shards", options.shards, "the shards' output folders")->required();
  merge->add_option("--lang", options.language, "language of the class summary: en, ca or es")
      ->check(CLI::IsMember({"en", "ca", "es"}))
      ->capture_default_str();
  return merge;
}

int runMerge(const MergeOptions& options) {
  const std::vector<std::filesystem::path> shards(options.shards.begin(), options.shards.end());
  Result<diagnose::Catalogue> catalogue = diagnose::Catalogue::builtIn();
  if (!catalogue) {
    printDiagnostics(std::cerr, catalogue.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  const diagnose::Language language = diagnose::parseLanguage(options.language).value_or(diagnose::Language::English);
  Result<batch::OutputFolder> out = batch::OutputFolder::open(options.outFolder);
  if (!out) {
    printDiagnostics(std::cerr, out.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  Result<batch::MergeOutcome> merged = batch::mergeShards(*out, shards, {*catalogue, language});
  if (!merged) {
    printDiagnostics(std::cerr, merged.diagnostics());
    return toInt(ExitCode::UsageError);
  }
  printDiagnostics(std::cerr, merged->notes);
  std::cout << "merged " << shards.size() << " shards: " << merged->records.size() << " students into "
            << options.outFolder << "\n";
  return toInt(ExitCode::Passed);
}

}  // namespace grader::app
