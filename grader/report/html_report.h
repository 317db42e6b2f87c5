#pragma once
/// HTML reports people read in a browser. Each is one self-contained file: styles inline, pictures embedded
/// as PNG data, no script. All student text (file names, source, messages that quote it) is escaped: a
/// shader comment holding <script> shows as text.

#include <string>
#include <vector>

#include "grader/report/class_report.h"
#include "grader/report/pictures.h"
#include "grader/report/report.h"

namespace grader::report {

/// `text` with &, <, >, " and ' escaped for HTML text and attribute values.
std::string escapeHtml(const std::string& text);

/// One student's report: verdict and score per criterion, the diagnosis with its explanation and fix, the
/// checks, the pictures (student, reference, difference per scenario, the scenario in words, the
/// metrics), and the shader with the diagnosed and erroneous lines highlighted and linked.
/// Without pictures, a page whose result has a picturesProblem says why there are none.
std::string htmlReport(const pipeline::SubmissionResult& result, const ReportContext& context, const std::string& source,
                       const std::vector<ScenarioPictures>& pictures);

/// report.html of `result` with the pictures `pictures` makes; without them when it has no codec or a picture
/// cannot be made, the page saying why (the grade never depends on them).
std::string htmlPage(const PictureMaker& pictures, const pipeline::GradingSetup& setup,
                     const pipeline::SubmissionResult& result, const ReportContext& context, const std::string& source);

/// The class at a glance: the counts, the score distribution and the frequency of each diagnosed mistake as
/// bar charts (inline SVG), and a table of students linking to `studentsFolder/<id>/report.html`.
/// Fault titles come from `catalogue` in `language`.
std::string classSummaryHtml(const std::vector<StudentRecord>& records, const RubricStamp& rubric,
                             const diagnose::Catalogue& catalogue, diagnose::Language language,
                             const std::string& studentsFolder = "students");

/// The numbers of the class summary's charts as one tidy CSV: measure,category,students (measure is
/// "verdict", "score" (points rounded down to a whole number) or "mistake" (a catalogue key)).
std::string classSummaryCsv(const std::vector<StudentRecord>& records);

}  // namespace grader::report
