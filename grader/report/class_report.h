#pragma once
/// What a class's grading keeps of each student, and the class-wide outputs made from it: the gradebook that
/// Moodle imports, results.json and the closing summary. Nothing here varies from run to run: the same
/// submissions and rubric give the same bytes.

#include <cstddef>
#include <map>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/core/result.h"
#include "grader/moodle/moodle_strings.h"
#include "grader/report/report.h"

namespace grader::report {

/// Who a submission belongs to, as the course platform knows them.
struct StudentIdentity {
  std::string id;          ///< unique key: "12345" (Moodle's participant number) or the folder name
  std::string name;        ///< "Anna Puig"
  std::string identifier;  ///< what the gradebook import matches on: "Participant 12345"
};

/// One student's outcome as a batch journals it.
struct StudentRecord {
  StudentIdentity student;
  std::string key;       ///< hash of the submission, the rubric and the grader version
  std::string verdict;   ///< pipeline::verdictName
  bool graded = false;   ///< pipeline::isGraded: the work was graded (even with 0 points)
  /// The grade, absent only when the grader itself failed (internal error): the gradebook leaves it empty
  /// rather than give a zero nobody earned.
  std::optional<double> points;
  double maxPoints = 0.0;
  std::string summary;              ///< one sentence
  std::vector<std::string> faults;  ///< diagnosed fault keys (colour, then position), for the class summary
  std::vector<std::string> failedCriteria;  ///< ids of the rubric's criteria that failed
  std::string diagnosis;  ///< one line: the diagnosed mistakes' titles, "unexplained", or "" when correct
  std::string feedback;             ///< plain text, one line per item, for the gradebook
  std::string resultJson;           ///< the student's grader-result/1 document, compact
};

/// The record of `result`, graded for `student`.
StudentRecord studentRecord(const pipeline::SubmissionResult& result, const StudentIdentity& student, std::string key,
                            const ReportContext& context);

/// The record as one line of JSON (no newline), and back. Decoding names what is wrong.
std::string encodeRecord(const StudentRecord& record);
Result<StudentRecord> decodeRecord(std::string_view line);

/// A student id as one file or folder name (grader::safeFileName: unchanged when safe, else made safe with a
/// hash of the id, so that two ids never share a folder and none is too long).
std::string safeFileName(const std::string& id);
/// `text` percent-encoded for a relative URL path segment (RFC 3986 unreserved characters kept).
std::string percentEncode(const std::string& text);

/// The rubric as class outputs name it.
struct RubricStamp {
  std::string id;
  std::string title;
  double totalPoints = 0.0;
  std::string hash;  ///< of the rubric's text
};

/// How gradebook.csv is written.
struct GradebookOptions {
  /// The language of the Moodle the teacher uploads it in: the importer matches headers in the uploading
  /// teacher's language, and reads decimals with its separator.
  moodle::Language language = moodle::Language::English;
  /// Students who could not be graded (no shader, refused, timed out, crashed) get 0 instead of an empty
  /// grade. A failure of the grader itself (internal error) stays empty even then.
  bool ungradedAsZero = false;
};

/// What the "Last modified (grade)" cell of a gradebook written without a worksheet holds: "now", which
/// PHP's strtotime() reads as the moment of the upload, so Moodle's stale-grade check (a grade modified in
/// Moodle more than 60 s after this date is kept) never skips a student.
inline constexpr std::string_view kGradebookLastModified = "now";

/// The grade a gradebook gives a record: its points when it was graded; when not, 0 with `ungradedAsZero`
/// for the verdicts that have points (not an internal error), else nothing (an empty cell, which Moodle's
/// importer skips, keeping what it has).
std::optional<double> gradebookPoints(const StudentRecord& record, bool ungradedAsZero);

/// The Feedback comments cell: the record's feedback as HTML (escaped, lines joined with <br>).
std::string gradebookFeedback(const StudentRecord& record);

/// Moodle's participant number of a record ("12345" for the identifier "Participant 12345"), or nullopt
/// for a submission that did not come from a Moodle download (Moodle matches no row of it).
std::optional<std::string> participantNumber(const StudentRecord& record);

/// gradebook.csv for Moodle's "Upload grading worksheet" when there is no downloaded worksheet to fill: the
/// columns the importer reads, headed in `options.language` (Identifier, Full name, Grade, Maximum grade,
/// Last modified (grade), Feedback comments), one row per record in the given order, written as Moodle
/// writes its own worksheet (a UTF-8 byte order mark, PHP fputcsv quoting, "\n" line ends). Grades are the
/// rubric's points with 2 decimals (Moodle's default) and the language's decimal separator; Identifier is
/// "Participant N" in the language (moodle::identifierFor), or the student's id when the submission has no
/// participant number. Text cells are neutralised for spreadsheets (a leading ' before = + - @ TAB CR);
/// Moodle identifiers never need it.
std::string gradebookCsv(const std::vector<StudentRecord>& records, const GradebookOptions& options);

/// How results.json gets a student's grader-result/1 document: the record's own resultJson, or read back from
/// the journal (batch::Journal::resultJson) when the record was kept without it.
using ResultJsonOf = std::function<Result<std::string>(const StudentRecord&)>;

/// results.json: schema "grader-class/1", the rubric, and every student's record with its full result, given
/// to `put` a student at a time (a class of thousands is never one string). Fails with resultOf's or put's
/// first failure.
Result<Done> classResultsJson(const std::vector<StudentRecord>& records, const RubricStamp& rubric,
                              const ResultJsonOf& resultOf, const std::function<Result<Done>(std::string_view)>& put);
/// The whole document, from the records' own resultJson.
std::string classResultsJson(const std::vector<StudentRecord>& records, const RubricStamp& rubric);

struct FaultCount {
  std::string fault;  ///< catalogue key
  std::size_t students = 0;
};

/// The class at a glance.
struct ClassSummary {
  std::size_t students = 0;
  std::size_t passed = 0;     ///< every criterion passed
  std::size_t failed = 0;     ///< graded, some criteria failed (compile errors included)
  std::size_t notGraded = 0;  ///< timed out, crashed, no shader, unreadable, internal error
  std::map<std::string, std::size_t> verdicts;  ///< verdict name -> students
  std::vector<FaultCount> faults;               ///< most frequent first (then by key)
  double meanPoints = 0.0;                      ///< over the graded students
  double maxPoints = 0.0;
};
ClassSummary summariseClass(const std::vector<StudentRecord>& records);

/// A table for a terminal: one line per record (id, verdict, points, failed criteria, diagnosis).
std::string classTable(const std::vector<StudentRecord>& records);

/// The closing summary for a terminal: the counts, then the most frequent diagnoses (at most `topFaults`)
/// by their titles in `context`'s language.
std::string classSummaryText(const ClassSummary& summary, const ReportContext& context, std::size_t topFaults = 5);

}  // namespace grader::report
