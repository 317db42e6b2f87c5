#pragma once
/// Grading a whole class: N worker processes (each serving one submission after another under the rubric's
/// limits, replaced when a shader hangs or crashes it), one journal line per finished submission, the
/// per-student reports written atomically before their line. One submission = one record, always.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grader/batch/journal.h"
#include "grader/core/diagnostic.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/class_report.h"
#include "grader/report/report.h"

namespace grader::batch {

/// One student's submission to grade, as intake found it.
struct ClassJob {
  report::StudentIdentity student;
  std::filesystem::path folder;         ///< empty when refused
  std::optional<std::string> refusal;   ///< intake could not take it in: graded as refused, no worker
  Diagnostics notes;                    ///< intake's notes (refused entries, unpacked archives)
  std::string key;                      ///< journalKey of its content
};

/// The journal key of a submission: its content hash, the rubric's hash and the grader's version.
std::string journalKey(const std::string& submissionHash, const std::string& rubricHash);

struct ClassOptions {
  std::size_t workers = 0;                ///< worker processes; 0: one per core
  std::filesystem::path studentsFolder;   ///< per-student reports go to studentsFolder/<id>/
  bool html = true;                       ///< also report.html with pictures
};

/// Where a batch is, after each submission.
struct ClassProgress {
  std::size_t done = 0;       ///< finished now or found in the journal
  std::size_t total = 0;
  std::size_t resumed = 0;    ///< found in the journal
  std::size_t notGraded = 0;  ///< so far: timed out, crashed, refused, no shader, internal error
  double elapsedSeconds = 0.0;
  const report::StudentRecord* last = nullptr;  ///< the one just finished (null for the initial call)
};
/// Called from the grading threads, one call at a time.
using ProgressListener = std::function<void(const ClassProgress&)>;

struct ClassRun {
  std::vector<report::StudentRecord> records;  ///< one per job, in the jobs' order
  std::size_t resumed = 0;                     ///< taken from the journal
  std::size_t gradedNow = 0;
  std::size_t workers = 0;
  std::size_t workerStarts = 0;                ///< worker processes started (replacements included)
  std::uint64_t peakWorkerResidentKiB = 0;     ///< the largest peak resident memory a worker reported
  std::string glDescription;                   ///< from a worker that drew
  std::string glslangVersion;
  double seconds = 0.0;
};

/// Grades every job not in `journal` and appends it there. A job whose first run timed out or was stopped by
/// the machine (pipeline::deservesRetry) is graded again once every other job is done, one at a time on an idle
/// worker; only that second run is recorded. Fails only when a file cannot be written (the
/// journal, a report): the records appended so far stay, and --resume carries on.
Result<ClassRun> gradeClass(const pipeline::GradingSetup& setup, const report::ReportContext& context,
                            const std::vector<ClassJob>& jobs, Journal& journal, const ClassOptions& options,
                            const ProgressListener& onProgress);

}  // namespace grader::batch
