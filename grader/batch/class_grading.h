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
#include "grader/batch/output_folder.h"
#include "grader/core/outside_fault.h"
#include "grader/core/diagnostic.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/class_report.h"
#include "grader/report/html_report.h"
#include "grader/report/report.h"

namespace grader::batch {

/// One student's submission to grade, as intake found it.
struct ClassJob {
  report::StudentIdentity student;
  std::filesystem::path folder;          ///< empty when refused or not taken in
  std::optional<std::string> refusal;    ///< intake refused it for a reason of the student's: verdict refused
  /// Intake could not take it in for a reason outside the student's work (unreadable, a full disk, the class
  /// limit): not graded, retried.
  std::optional<OutsideFault> problem;
  /// Another student of the download has the same participant number: graded, but no grade goes into the
  /// gradebook (the worksheet could not tell them apart). For the instructor.
  std::optional<std::string> identityConflict;
  Diagnostics notes;                     ///< intake's notes (refused entries, unpacked archives)
  std::string key;                       ///< journalKey of its content and the grading options
  std::filesystem::path intakeCopy;      ///< intake's copy of the files, removed once journaled (unless kept)
};

/// The journal key of a submission: its content hash, the rubric's hash, the grader's version and `options`,
/// a text of every option that can change a grade or a report (GradingOptions::keyText).
std::string journalKey(const std::string& submissionHash, const std::string& rubricHash, const std::string& options);

/// The options of a run that can change a grade or a report, beyond the rubric's text: each one is in the
/// journal key, so that --resume with another value grades again.
struct GradingOptions {
  double timeoutSeconds = 0.0;  ///< the processor-time budget in force (the rubric's or --timeout)
  double memoryMiB = 0.0;       ///< the worker's address-space limit in force
  std::string language;         ///< of the reports: en, ca, es
  bool html = true;             ///< report.html is written
  /// "timeout=20 memory-mib=2048 lang=en html=yes": exact (shortest round-trip) numbers.
  std::string keyText() const;
};

struct ClassOptions {
  std::size_t workers = 0;  ///< worker processes; 0: one per core
  /// Also report.html with the pictures this makes (without a codec, none: the page says why); null: no HTML.
  const report::PictureMaker* html = nullptr;
  bool keepIntake = false;  ///< keep intake's copy of a student's files once journaled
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
  /// One per job, in the jobs' order, as the journal holds them but without their resultJson: the journal
  /// reads each back when results.json is written (Journal::resultJson).
  std::vector<report::StudentRecord> records;
  std::size_t resumed = 0;                     ///< taken from the journal
  std::size_t gradedNow = 0;
  std::size_t workers = 0;
  std::size_t workerStarts = 0;                ///< worker processes started (replacements included)
  std::size_t mesaDefaultRuns = 0;             ///< graded now under Mesa's default GL settings (RunManifest)
  std::size_t sharedRuns = 0;                  ///< graded now from an identical submission's run (RunManifest)
  std::uint64_t peakWorkerResidentKiB = 0;     ///< the largest peak resident memory a worker reported
  std::string glDescription;                   ///< from a worker that drew
  std::string glslangVersion;
  double seconds = 0.0;
};

/// Grades every job not in `journal` (Journal::find) and appends it there, its reports written into `out`'s
/// students/<folder>/ first. A job whose first run timed out or was not graded for a reason outside the
/// student's work (pipeline::deservesRetry) is graded again once every other job is done, one at a time on an
/// idle worker; only that second run is recorded. A record not graded for such a reason has the instructor's
/// reason as its summary (the student's stays in the report and the feedback). Intake's copy of a job's files
/// is removed once it is journaled (and at once for a job the journal already holds) unless
/// options.keepIntake. Fails only when a file cannot be written (the journal, a report): the records appended
/// so far stay, and --resume carries on.
Result<ClassRun> gradeClass(const pipeline::GradingSetup& setup, const report::ReportContext& context,
                            const std::vector<ClassJob>& jobs, Journal& journal, const OutputFolder& out,
                            const ClassOptions& options, const ProgressListener& onProgress);

}  // namespace grader::batch
