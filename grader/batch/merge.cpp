#include "grader/batch/merge.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "grader/core/process_memory.h"

namespace grader::batch {
namespace {

namespace fs = std::filesystem;

}  // namespace

Result<MergeOutcome> mergeShards(const OutputFolder& out, const std::vector<fs::path>& shards,
                                 const SummaryWords& words) {
  if (shards.empty()) return fail("give the output folders of the shards to merge");
  MergeOutcome merged;
  std::map<std::string, fs::path> owner;  // student id -> the shard that graded them
  std::set<std::string> shardTexts;
  std::optional<std::size_t> shardCount;
  for (const fs::path& shard : shards) {
    Result<RunManifest> manifest = readManifest(shard);
    if (!manifest) return manifest.failure();
    Result<ClassResults> results = readClassResults(shard);
    if (!results) return results.failure();
    const std::string where = shard.string();
    if (merged.manifest.graderVersion.empty()) {
      merged.manifest = *manifest;
      merged.manifest.mergedFrom.clear();
      merged.manifest.students = merged.manifest.resumed = merged.manifest.gradedNow = merged.manifest.workerStarts =
          merged.manifest.mesaDefaultRuns = merged.manifest.sharedRuns = 0;
      merged.manifest.seconds = 0.0;
      merged.manifest.shard.clear();
    } else if (manifest->graderVersion != merged.manifest.graderVersion) {
      return fail(where + " was graded by grader " + manifest->graderVersion + ", the first shard by " +
                      merged.manifest.graderVersion, {where, 0, 0}, "grade every shard with the same grader");
    } else if (manifest->options != merged.manifest.options) {
      return fail(where + " was graded with other options (" + manifest->options + ") than the first shard (" +
                      merged.manifest.options + ")",
                  {where, 0, 0}, "grade every shard with the same --timeout, --memory-mib, --lang and --html");
    } else if (manifest->rubric.hash != merged.manifest.rubric.hash) {
      return fail(where + " was graded with another rubric (" + manifest->rubric.id + ", " + manifest->rubric.hash +
                      ") than the first shard (" + merged.manifest.rubric.id + ", " + merged.manifest.rubric.hash + ")",
                  {where, 0, 0}, "grade every shard with the same rubric file");
    } else if (manifest->gradebook.language != merged.manifest.gradebook.language ||
               manifest->gradebook.ungradedAsZero != merged.manifest.gradebook.ungradedAsZero ||
               manifest->gradebook.worksheetHash != merged.manifest.gradebook.worksheetHash) {
      return fail(where +
                      "'s gradebook was made with other options than the first shard's (--gradebook-lang, "
                      "--ungraded-as-zero, --moodle-worksheet)",
                  {where, 0, 0}, "grade every shard with the same gradebook options");
    }
    if (!manifest->shard.empty()) {
      const std::size_t slash = manifest->shard.find('/');
      const std::size_t count = std::stoul(manifest->shard.substr(slash + 1));
      if (shardCount && *shardCount != count)
        return fail(where + " is shard " + manifest->shard + " but an earlier folder is of " +
                    std::to_string(*shardCount) + " shards", {where, 0, 0});
      shardCount = count;
      if (!shardTexts.insert(manifest->shard).second)
        return fail("shard " + manifest->shard + " is given twice (" + where + ")", {where, 0, 0});
    }
    for (report::StudentRecord& record : results->records) {
      const auto [it, inserted] = owner.emplace(record.student.id, shard);
      if (!inserted) {
        return fail("student " + record.student.id + " was graded in both " + it->second.string() + " and " + where,
                    {where, 0, 0}, "merge the shards of one sharded run (--shard K/N with the same N)");
      }
      merged.records.push_back(std::move(record));
    }
    merged.manifest.mergedFrom.push_back(where);
    merged.manifest.resumed += manifest->resumed;
    merged.manifest.gradedNow += manifest->gradedNow;
    merged.manifest.workerStarts += manifest->workerStarts;
    merged.manifest.mesaDefaultRuns += manifest->mesaDefaultRuns;
    merged.manifest.sharedRuns += manifest->sharedRuns;
    merged.manifest.seconds = std::max(merged.manifest.seconds, manifest->seconds);
    merged.manifest.peakWorkerResidentKiB = std::max(merged.manifest.peakWorkerResidentKiB, manifest->peakWorkerResidentKiB);
    merged.manifest.startedAt = std::min(merged.manifest.startedAt, manifest->startedAt);
    merged.manifest.finishedAt = std::max(merged.manifest.finishedAt, manifest->finishedAt);
  }
  if (shardCount && shardTexts.size() != *shardCount) {
    std::string missing;
    for (std::size_t k = 1; k <= *shardCount; ++k) {
      const std::string text = std::to_string(k) + "/" + std::to_string(*shardCount);
      if (!shardTexts.count(text)) missing += (missing.empty() ? "" : ", ") + text;
    }
    return fail("shards " + missing + " are missing", {}, "give the output folder of every shard");
  }
  std::sort(merged.records.begin(), merged.records.end(),
            [](const report::StudentRecord& a, const report::StudentRecord& b) { return a.student.id < b.student.id; });
  merged.manifest.students = merged.records.size();
  merged.manifest.peakParentResidentKiB = peakResidentKiB();

  // The students' reports, copied from the shard that graded them.
  std::vector<std::string> ids;
  for (const report::StudentRecord& record : merged.records) {
    ids.push_back(record.student.id);
    const std::string folder = studentFolder(record.student.id);
    const fs::path from = owner.at(record.student.id) / folder;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(from, ec)) {
      if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      if (!in && !in.eof()) return fail("cannot read " + entry.path().string(), {entry.path().string(), 0, 0});
      if (Result<Done> written = out.writeFile(folder + "/" + entry.path().filename().string(), bytes.str()); !written)
        return written.failure();
    }
  }
  // The gradebook as each shard made it: the same language and options, the same worksheet filled.
  Result<std::optional<moodle::Worksheet>> worksheet =
      savedWorksheet(shards.front(), merged.manifest.gradebook);
  if (!worksheet) return worksheet.failure();
  GradebookChoice gradebook;
  gradebook.options.language =
      moodle::parseLanguage(merged.manifest.gradebook.language).value_or(moodle::Language::English);
  gradebook.options.ungradedAsZero = merged.manifest.gradebook.ungradedAsZero;
  gradebook.worksheet = std::move(worksheet).value();
  merged.notes = removeStaleStudentFolders(out, ids);
  Result<GradebookReport> written =
      writeClassOutputs(out, merged.records, merged.manifest.rubric, words, gradebook,
                        [](const report::StudentRecord& r) -> Result<std::string> { return r.resultJson; });
  if (!written) return written.failure();
  merged.manifest.gradebook = std::move(written).value();
  if (Result<Done> manifest = writeManifest(out, merged.manifest); !manifest) return manifest.failure();
  return merged;
}

}  // namespace grader::batch
