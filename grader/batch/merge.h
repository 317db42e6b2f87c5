#pragma once
/// `grader merge`: joins the output folders of a class's shards (`grader grade --shard K/N`) into one, with
/// the same gradebook.csv and results.json an unsharded run gives.

#include <filesystem>
#include <vector>

#include "grader/batch/class_outputs.h"
#include "grader/core/result.h"

namespace grader::batch {

struct MergeOutcome {
  std::vector<report::StudentRecord> records;  ///< sorted by student id
  RunManifest manifest;                        ///< of the merged folder
  Diagnostics notes;                           ///< stale folders of earlier runs left in place
};

/// Reads every shard folder's results.json and run-manifest.json and writes the merged outputs (gradebook,
/// results, manifest, students/) into `out`, never through a link. Fails, writing nothing, when the shards were graded with
/// different rubrics or grader versions, when a student appears in two shards, or when shards of one N are
/// missing or repeated.
Result<MergeOutcome> mergeShards(const OutputFolder& out, const std::vector<std::filesystem::path>& shards,
                                 const SummaryWords& words);

}  // namespace grader::batch
