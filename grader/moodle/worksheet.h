#pragma once
/// Moodle's grading worksheet ("View all submissions" -> "Download grading worksheet"), read in whatever
/// language and column order it has, and filled with grades and feedback: only the Grade and Feedback
/// comments cells of the rows the grader graded change; every other byte (the byte order mark, the header,
/// the other cells with their quoting, the line ends) stays as Moodle wrote it.
///
/// What Moodle's importer does with it (mod/assign/feedback/offline/importgradeslib.php, init() and next();
/// locallib.php, process_import_grades()): finds the Identifier, Grade and Last modified (grade) columns by
/// their exact header in the uploading teacher's language and refuses the file without all three; takes the
/// participant number after the language's "Participant" prefix; skips a grade that is empty, above the
/// assignment's maximum, unchanged, locked, or older than the grade Moodle holds (the "Last modified
/// (grade)" date more than 60 s before Moodle's, unless the override box is ticked); reads decimals with the
/// language's decimal separator.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/core/diagnostic.h"
#include "grader/core/result.h"
#include "grader/moodle/csv.h"
#include "grader/moodle/moodle_strings.h"

namespace grader::moodle {

/// Where the columns are (indexes into a row's cells).
struct WorksheetColumns {
  std::size_t identifier = 0;
  std::size_t grade = 0;
  std::size_t lastModified = 0;
  std::size_t maximumGrade = 0;
  /// Absent: the assignment has no feedback comments (or a header no known pack writes).
  std::optional<std::size_t> feedback;
};

/// One participant's row.
struct WorksheetRow {
  std::size_t row = 0;                     ///< index into table.rows
  std::string identifier;                  ///< the Identifier cell as it is
  std::optional<std::string> participant;  ///< the number in it, when it has Moodle's form
};

struct Worksheet {
  std::string name;   ///< as given, for messages
  std::string bytes;  ///< the file as read
  CsvTable table;
  Language language = Language::English;  ///< of the headers: the language to upload it in
  WorksheetColumns columns;
  std::string feedbackHeader;  ///< the Feedback comments header, "" when none
  double maximumGrade = 0.0;   ///< the assignment's maximum, from the Maximum grade column
  int decimals = 2;            ///< the grade item's decimals, as the Maximum grade cells show them
  char decimalSeparator = '.';
  std::vector<WorksheetRow> rows;  ///< every participant row, in the file's order
  /// What the grader noticed that a teacher should know before uploading: a separator other than a comma
  /// (choose it on the upload form), a Feedback comments header found by its place, dates Moodle cannot read
  /// (those students are skipped unless the override box is ticked).
  Diagnostics notes;
};

/// Reads a worksheet. `name` is how messages call it (the path given). Refuses, with a message naming the
/// file and what to do, a file that is not UTF-8, whose first row lacks an Identifier, Grade or Last
/// modified (grade) column in every language the table knows, an assignment graded with a scale, a
/// worksheet without a readable Maximum grade, or rows whose cell count differs from the header's (Moodle
/// refuses those too). The separator is found: comma (Moodle's), else semicolon, tab or colon (a
/// spreadsheet's re-save).
Result<Worksheet> readWorksheet(std::string name, std::string bytes);

/// `value` with `decimals` decimals and `separator`, as Moodle's format_float() writes a grade: "7,25".
std::string formatDecimal(double value, int decimals, char separator);

/// `points` out of `maxPoints` on a scale of `maximum`, rounded half up to `decimals` decimals, within
/// [0, maximum]. maxPoints <= 0 gives 0.
double scaleGrade(double points, double maxPoints, double maximum, int decimals);

/// What to write for one graded submission.
struct WorksheetEntry {
  std::string student;           ///< the grader's id, for messages
  std::string participant;       ///< Moodle's participant number ("12345"); "" when the submission has none
  std::optional<double> points;  ///< nullopt: leave the grade empty (Moodle then keeps what it has)
  double maxPoints = 0.0;        ///< the rubric's total
  std::string feedback;          ///< the Feedback comments cell's text (HTML)
};

struct FilledWorksheet {
  std::string bytes;
  std::size_t filledRows = 0;
  /// Identifier cells of participants the grader saw no submission of.
  std::vector<std::string> rowsWithoutSubmission;
  std::vector<std::string> submissionsWithoutRow;  ///< students the worksheet has no row for
  /// Participant numbers two submissions claim: their row is left as it was.
  std::vector<std::string> ambiguousParticipants;
};

/// Writes each entry's scaled grade (formatted as the worksheet formats grades) and its feedback into the
/// row of its participant; everything else stays byte for byte.
FilledWorksheet fillWorksheet(const Worksheet& worksheet, const std::vector<WorksheetEntry>& entries);

}  // namespace grader::moodle
