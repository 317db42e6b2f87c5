#pragma once
// A small model of Moodle's "Upload grading worksheet" (the assignfeedback_offline plugin), to run the
// grader's gradebook.csv through what Moodle would do with it. Written from Moodle's source (read, not
// copied), github.com/moodle/moodle:
//  - lib/csvlib.class.php, csv_import_reader::load_csv_content(): the byte order mark dropped, "\r\n" and
//    "\r" made "\n", the content trimmed, rows read with fgetcsv (',' or the separator chosen on the form,
//    '"', PHP's default escape '\'), empty lines skipped, every row must have the header's cell count or
//    the whole file is refused;
//  - mod/assign/feedback/offline/importgradeslib.php, assignfeedback_offline_grade_importer::init(): the
//    Grade (get_string('gradenoun')), Identifier (recordid) and Last modified (grade) (lastmodifiedgrade)
//    columns found by exact header in the uploading teacher's language, the file refused without all three;
//    feedback columns matched by the feedback plugin's field description;
//  - the same file, next(): the participant number is what follows strlen(get_string('hiddenuser')) bytes
//    of the Identifier, looked up among the assignment's participants (a database integer comparison,
//    which ignores surrounding spaces); unknown rows are passed over silently; a feedback column at index 0
//    is never read (`!empty($details['index'])`);
//  - mod/assign/feedback/offline/locallib.php, assign_feedback_offline::process_import_grades(): the grade
//    read with unformat_float() (lib/moodlelib.php: spaces removed, the language's decimal separator made
//    '.', then PHP's float cast, which reads a leading number); the modified date with strtotime(); a row is
//    skipped when its grade equals the one Moodle holds, is empty or negative, is stale (Moodle's grade was
//    modified more than 60 s after the row's date) unless the override box is ticked, is locked, or is above
//    the assignment's maximum; feedback is written unless the row is stale (or the box is ticked).
// strtotime() is modelled for what the grader and Moodle's English userdate() write ("now", "Thursday, 10
// December 2026, 9:14 AM"); any other text (a Catalan or Spanish date, "-", "") is false, which PHP makes 0.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grader::moodle_model {

/// One participant of the assignment, as Moodle holds them.
struct Participant {
  std::optional<double> grade;        ///< assign_grades.grade (nullopt: no grade yet)
  std::optional<long> gradeModified;  ///< assign_grades.timemodified; nullopt: no grade record at all
  std::string feedback;               ///< the feedback comments Moodle holds
  bool locked = false;                ///< grading disabled for them
};

/// A Moodle site, as the importer sees it for the uploading teacher.
struct Site {
  // The uploading teacher's language strings (get_string() with their language pack).
  std::string identifierHeader = "Identifier";
  std::string gradeHeader = "Grade";
  std::string lastModifiedHeader = "Last modified (grade)";
  std::string feedbackHeader = "Feedback comments";  ///< the comments plugin's field description
  std::string participantPrefix = "Participant ";    ///< get_string('hiddenuser', 'assign')
  char decimalSeparator = '.';                       ///< get_string('decsep', 'langconfig')
  char separator = ',';                              ///< the upload form's separator
  double maximumGrade = 10.0;                        ///< the assignment's grade (points)
  long now = 1797238800;                             ///< the upload's time: Monday 14 December 2026, 9:00 UTC
  std::map<long, Participant> participants;          ///< by participant number (unique id)
};

/// What one upload did.
struct Import {
  bool refused = false;
  std::string reason;                    ///< why the whole file was refused
  std::map<long, double> grades;         ///< participant -> the grade set
  std::map<long, std::string> feedback;  ///< participant -> the feedback set
  std::map<long, std::string> skipped;   ///< participant -> why their grade was not set
  std::vector<std::string> unmatched;    ///< Identifier cells that named no participant
};

/// Uploads `csv` to `site`; `overrideBox`: "Allow updating records that have been modified more recently in
/// Moodle than in the spreadsheet" ticked.
Import upload(const Site& site, const std::string& csv, bool overrideBox = false);

/// PHP's strtotime() for the texts above, or nullopt (false).
std::optional<long> strtotime(const std::string& text, long now);

}  // namespace grader::moodle_model
