#pragma once
/// The files a class's grading leaves in its output folder, each written atomically (a temporary file beside
/// it, synced, then renamed over it):
///   gradebook.csv       for Moodle's "Upload grading worksheet": the worksheet the teacher
///                       downloaded, filled (moodle::fillWorksheet), or one written in a language
///                       (report::gradebookCsv)
///   moodle-worksheet.csv  the downloaded worksheet as given, when there was one (`grader merge` fills it)
///   results.json        every student's full outcome (report::classResultsJson)
///   run-manifest.json   what varies from run to run: times, host, versions, counts, peak memory
///   journal.jsonl       the batch journal (batch/journal.h)
///   summary.html        the class at a glance (charts, a table linking every report.html)
///   summary.csv         the numbers of its charts
///   students/<id>/      report.txt, report.json and report.html (with pictures) of each student
///   .grader.lock        held while a run writes the folder (batch/output_folder.h)
/// Everything but the manifest is byte-identical for the same submissions and rubric. Everything is written
/// through an OutputFolder: never through a link planted in the folder.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/batch/output_folder.h"
#include "grader/core/result.h"
#include "grader/moodle/worksheet.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/report/class_report.h"
#include "grader/report/html_report.h"
#include "grader/report/report.h"

namespace grader::batch {

/// Writes `bytes` to `path` atomically: readers see the old file or the new one, never a part. The new file is
/// made beside it without following links (a link at `path` is replaced, not written through).
Result<Done> writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// The folder of a student's reports inside the output folder: "students/<name>", the id made safe as one
/// folder name (report::safeFileName: unique per id, bounded in length).
std::string studentFolder(const std::string& studentId);

/// Writes report.txt and report.json of one student into `folder` (studentFolder), and report.html with the
/// pictures `html` makes (or, without a codec, none, the page saying why) unless `html` is null;
/// without it a report.html of an earlier run is removed, so no stale report is left beside the new ones.
Result<Done> writeStudentReports(const OutputFolder& out, const std::string& folder, const pipeline::GradingSetup& setup,
                                 const pipeline::SubmissionResult& result, const report::ReportContext& context,
                                 const report::PictureMaker* html);

/// Removes what earlier runs left in students/ that this run's students do not own: the folder of a student
/// no longer in the class (when it holds only the grader's reports), and temporary files of killed runs.
/// Returns a note for each folder it left because it holds files the grader did not write.
Diagnostics removeStaleStudentFolders(const OutputFolder& out, const std::vector<std::string>& studentIds);

/// What the class-wide HTML needs to name mistakes.
struct SummaryWords {
  const diagnose::Catalogue& catalogue;
  diagnose::Language language = diagnose::Language::English;
};

/// How gradebook.csv is made: in a language, or by filling the worksheet Moodle gave.
struct GradebookChoice {
  report::GradebookOptions options;
  std::optional<moodle::Worksheet> worksheet;
};

/// The choice for a run: the worksheet at `worksheetPath` read (refused as moodle::readWorksheet refuses one,
/// or when it cannot be read), or none when the path is empty; gradebooks written anew in `language` ("en",
/// "ca", "es").
Result<GradebookChoice> gradebookChoice(const std::string& worksheetPath, std::string_view language,
                                        bool ungradedAsZero);

/// What the gradebook holds that the instructor should know before uploading it: shown in the run summary
/// (gradebookSummaryText) and kept in run-manifest.json.
struct GradebookReport {
  std::string language = "en";  ///< of its headers: the language of the Moodle session to upload it in
  bool ungradedAsZero = false;
  std::string worksheet;      ///< the worksheet filled, as given; "" when the gradebook was written anew
  std::string worksheetHash;  ///< of its bytes
  double maximumGrade = 0.0;  ///< the worksheet's Maximum grade (0 without a worksheet: the rubric's total)
  double rubricTotal = 0.0;
  std::size_t rows = 0;         ///< students in the gradebook (filled rows with a worksheet)
  std::size_t emptyGrades = 0;  ///< of them with an empty grade (not graded)
  std::vector<std::string> rowsWithoutSubmission;  ///< worksheet rows (Identifier) the grader saw no work of
  std::vector<std::string> submissionsWithoutRow;  ///< students (id) the worksheet has no row for
  std::vector<std::string> ambiguousParticipants;  ///< participant numbers two submissions claim
  std::vector<std::string> withoutParticipantNumber;  ///< students (id) not from a Moodle download
  Diagnostics notes;                                  ///< the worksheet reader's notes
};

/// Writes gradebook.csv, results.json, summary.html and summary.csv into `out`, the records sorted by
/// student id, and (with a worksheet) moodle-worksheet.csv. results.json is written a student at a time, each
/// one's result from `resultOf`.
Result<GradebookReport> writeClassOutputs(const OutputFolder& out, std::vector<report::StudentRecord> records,
                                          const report::RubricStamp& rubric, const SummaryWords& words,
                                          const GradebookChoice& gradebook, const report::ResultJsonOf& resultOf);

/// The lines of the run summary about the gradebook: its language, what was filled or scaled, the rows and
/// submissions that do not meet, and what to do about each.
std::string gradebookSummaryText(const GradebookReport& report);

/// The worksheet saved beside a run's outputs (moodle-worksheet.csv), read again; nullopt when `report`
/// used none. Fails when it is missing or changed.
Result<std::optional<moodle::Worksheet>> savedWorksheet(const std::filesystem::path& outFolder,
                                                        const GradebookReport& report);

/// What varies between runs of the same class, kept apart from the results.
struct RunManifest {
  std::string graderVersion;
  report::RubricStamp rubric;
  std::string rubricOrigin;
  std::string glDescription;
  std::string glslangVersion;
  std::string host;
  std::string startedAt;   ///< UTC, ISO 8601
  std::string finishedAt;
  std::string shard;       ///< "2/4", or "" for the whole class
  std::vector<std::string> mergedFrom;  ///< for `grader merge`: the shard folders
  std::size_t students = 0;
  std::size_t resumed = 0;
  std::size_t gradedNow = 0;
  std::size_t workers = 0;
  std::size_t workerStarts = 0;
  /// Submissions graded now whose shader ran under Mesa's default settings rather than the fast ones (not
  /// proven for them, or it crashed or timed out under them: sandbox::GlSettings).
  std::size_t mesaDefaultRuns = 0;
  /// Submissions graded now from the worker run of an identical one (pipeline/shared_jobs.h).
  std::size_t sharedRuns = 0;
  double seconds = 0.0;
  /// What the grading options were (those that can change a grade or a report: the journal key holds them).
  std::string options;
  /// What needs the instructor's attention (students not graded for a reason outside their work, duplicate
  /// participant numbers, names shortened for folders), one sentence each.
  std::vector<std::string> attention;
  std::uint64_t peakWorkerResidentKiB = 0;
  std::uint64_t peakParentResidentKiB = 0;
  GradebookReport gradebook;
};
Result<Done> writeManifest(const OutputFolder& out, const RunManifest& manifest);
Result<RunManifest> readManifest(const std::filesystem::path& outFolder);

/// The records of a finished run's results.json in `outFolder`, and its rubric.
struct ClassResults {
  report::RubricStamp rubric;
  std::vector<report::StudentRecord> records;
};
Result<ClassResults> readClassResults(const std::filesystem::path& outFolder);

/// "2026-12-12T16:08:16Z".
std::string utcNow();
/// This host's name.
std::string hostName();

}  // namespace grader::batch
