// The class outputs as their readers see them: Moodle's CSV import, the journal's records, the summary.

#include "grader/report/class_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "grader/moodle/csv.h"
#include "grader/report/student_paths.h"
#include "grader/rubric/load.h"

namespace grader::report {
namespace {

using testing::HasSubstr;
using testing::Not;

class ClassReportTest : public testing::Test {
 protected:
  pipeline::SubmissionResult failedResult() const {
    pipeline::SubmissionResult r;
    r.submission = "12345";
    r.shaderPath = "shaders/basicLlumShader.vert";
    r.verdict = pipeline::Verdict::Failed;
    r.summary = "1 of 2 criteria failed";
    score::CriterionResult compiles;
    compiles.id = "compiles", compiles.title = "Compiles and links", compiles.points = 1, compiles.maxPoints = 1;
    compiles.passed = true;
    score::CriterionResult colour;
    colour.id = "specular", colour.title = "Specular term, \"Phong\"", colour.maxPoints = 3;
    colour.check = rubric::CriterionCheck::Colour;
    colour.explanation = "the highlight is wrong where <script>alert(1)</script> says, a, b";
    r.score = {{compiles, colour}, 1, 4};
    return r;
  }

  rubric::Rubric rubric = rubric::builtInRubric(rubric::kDefaultRubricId).value();
  diagnose::Catalogue catalogue = diagnose::Catalogue::builtIn().value();
  ReportContext context{rubric, catalogue, diagnose::Language::English};
};

TEST_F(ClassReportTest, TheGradebookIsWhatMoodlesWorksheetImportReads) {
  const StudentRecord record = studentRecord(failedResult(), {"12345", "Núria Vidal", "Participant 12345"}, "k", context);
  const std::string csv = gradebookCsv({record}, {});
  // As Moodle writes its own worksheet: a byte order mark, PHP fputcsv quoting (a cell with a space is
  // quoted), "\n" line ends; every column its importer reads, "Last modified (grade)" included.
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "\xEF\xBB\xBFIdentifier,\"Full name\",Grade,\"Maximum grade\",\"Last modified "
            "(grade)\",\"Feedback comments\"");
  EXPECT_THAT(csv, HasSubstr("\n\"Participant 12345\",\"Núria Vidal\",1.00,4.00,now,\""));
  EXPECT_THAT(csv, Not(HasSubstr("\r")));
  // Feedback is HTML for Moodle: the student's text is escaped, lines joined by <br>.
  EXPECT_THAT(csv, HasSubstr("&lt;script&gt;alert(1)&lt;/script&gt;"));
  EXPECT_THAT(csv, Not(HasSubstr("<script>")));
  EXPECT_THAT(csv, HasSubstr("[failed] Specular term, &quot;Phong&quot; (0/3)"));
  EXPECT_THAT(csv, HasSubstr("1/4: 1 of 2 criteria failed<br>[ok] Compiles and links (1/1)<br>"));
}

TEST_F(ClassReportTest, TheGradebookSpeaksTheLanguageOfTheMoodleItIsUploadedTo) {
  const StudentRecord record =
      studentRecord(failedResult(), {"12345", "Núria Vidal", "Participant 12345"}, "k", context);
  const std::string ca = gradebookCsv({record}, {moodle::Language::Catalan, false});
  EXPECT_EQ(ca.substr(0, ca.find('\n')),
            "\xEF\xBB\xBFIdentificador,\"Nom complet\",Qualificació,\"Qualificació màxima\","
            "\"Darrera modificació (qualificació)\",\"Comentaris de retroacció.\"");
  // Catalan decimals have a comma, so the cell is quoted; the identifier keeps its space (see identifierFor).
  EXPECT_THAT(ca, HasSubstr("\n\"Participant 12345\",\"Núria Vidal\",\"1,00\",\"4,00\",now,"));
  const std::string es = gradebookCsv({record}, {moodle::Language::Spanish, false});
  EXPECT_EQ(es.substr(0, es.find('\n')),
            "\xEF\xBB\xBFIdentificador,\"Nombre completo\",Calificación,\"Calificación máxima\","
            "\"Última modificación (calificación)\",\"Comentarios de retroalimentación\"");
  EXPECT_THAT(es, HasSubstr("\n\"Participante 12345\","));
}

TEST_F(ClassReportTest, AGraderFailureLeavesTheGradeEmptyRatherThanAZero) {
  pipeline::SubmissionResult r = failedResult();
  r.verdict = pipeline::Verdict::InternalError;
  r.summary = "the grader could not run its worker";
  const StudentRecord record = studentRecord(r, {"a", "a", "a"}, "k", context);
  EXPECT_FALSE(record.points.has_value());
  EXPECT_THAT(gradebookCsv({record}, {}),
              HasSubstr("\na,a,,4.00,now,\"Not graded: the grader failed on this submission"));
  // Not even --ungraded-as-zero makes the grader's own failure a zero.
  EXPECT_THAT(gradebookCsv({record}, {moodle::Language::English, true}), HasSubstr("\na,a,,4.00,now,"));
}

TEST_F(ClassReportTest, AStudentWhoCouldNotBeGradedGetsAnEmptyGradeAndWhyUnlessZerosAreAskedFor) {
  for (const pipeline::Verdict verdict : {pipeline::Verdict::NoShader, pipeline::Verdict::Refused,
                                          pipeline::Verdict::TimedOut, pipeline::Verdict::Crashed}) {
    pipeline::SubmissionResult r = failedResult();
    r.verdict = verdict;
    r.summary = "your shader used more than 10 s of processor time while the GL ran it";
    r.score.points = 0;
    r.diagnostics = {{Severity::Error, {}, r.summary, "simplify the loop at line 12"}};
    const StudentRecord record = studentRecord(r, {"12345", "N", "Participant 12345"}, "k", context);
    EXPECT_FALSE(gradebookPoints(record, false).has_value()) << pipeline::verdictName(verdict);
    EXPECT_EQ(gradebookPoints(record, true), 0.0) << pipeline::verdictName(verdict);
    const std::string csv = gradebookCsv({record}, {});
    EXPECT_THAT(
        csv,
        HasSubstr("\"Participant 12345\",N,,4.00,now,\"Not graded: your shader used more than 10 s of processor time while "
                  "the GL ran it<br>What to do: simplify the loop at line 12\""));
    EXPECT_THAT(gradebookCsv({record}, {moodle::Language::English, true}),
                HasSubstr("\"Participant 12345\",N,0.00,4.00,"));
  }
}

TEST_F(ClassReportTest, CellsASpreadsheetWouldRunAsFormulasAreNeutralisedButMoodlesIdentifiersAreNot) {
  for (const char* name : {"=HYPERLINK(\"http://x\")", "+1", "-2", "@SUM(A1)", "\tx", "\rx"}) {
    const StudentRecord record = studentRecord(failedResult(), {name, name, name}, "k", context);
    const std::string csv = gradebookCsv({record}, {});
    const std::string row = csv.substr(csv.find('\n') + 1);
    // Both text cells (the identifier of a non-Moodle submission, the name) start with ' before the text.
    const std::string cell = moodle::csvCell("'" + std::string(name));
    EXPECT_THAT(row, testing::StartsWith(cell + "," + cell + ",")) << row;
  }
  const StudentRecord moodle =
      studentRecord(failedResult(), {"12345", "-Anna", "Participant 12345"}, "k", context);
  EXPECT_THAT(gradebookCsv({moodle}, {}), HasSubstr("\n\"Participant 12345\",'-Anna,"));
}

TEST_F(ClassReportTest, NoBackslashReachesMoodlesCsvReader) {
  pipeline::SubmissionResult r = failedResult();
  r.score.criteria[1].explanation = "a path C:\\temp\\ and a quote \\\"";
  const StudentRecord record = studentRecord(r, {"x\\", "Anna\\", "x\\"}, "k", context);
  const std::string csv = gradebookCsv({record}, {});
  EXPECT_EQ(csv.find('\\'), std::string::npos) << csv;
  EXPECT_THAT(csv, HasSubstr("C:&#92;temp&#92; and a quote &#92;&quot;"));
}

TEST_F(ClassReportTest, FeedbackNamesFilesRelativeToTheSubmissionNeverByTheGradingMachinesPaths) {
  pipeline::SubmissionResult r = failedResult();
  r.verdict = pipeline::Verdict::NoShader;
  r.submission = "12345";
  r.shaderPath.clear();
  const std::string folder = "/srv/grading/out/intake/12345";
  r.summary = "no vertex shader found in " + folder + " (looked for **/*.vert)";
  r.diagnostics = {
      {Severity::Error, {folder, 0, 0}, r.summary, "hand in your vertex shader"},
      {Severity::Warning, {"shaders/x.vert", 0, 0}, "ignored 'shaders/x.vert': it is a link", ""}};
  r.score.criteria[0].explanation = r.summary;
  const StudentRecord record = studentRecord(r, {"12345", "N", "Participant 12345"}, "k", context);
  EXPECT_EQ(record.feedback.find("/srv"), std::string::npos) << record.feedback;
  EXPECT_EQ(record.resultJson.find("/srv"), std::string::npos) << record.resultJson;
  EXPECT_THAT(record.feedback, HasSubstr("no vertex shader found in your submission (looked for **/*.vert)"));
  EXPECT_THAT(record.feedback, HasSubstr("shaders/x.vert: warning: ignored 'shaders/x.vert'"));

  pipeline::SubmissionResult graded = failedResult();
  graded.shaderFile = "/home/teacher/lab3/out/intake/12345/Lab3/shaders/basicLlumShader.vert";
  graded.shaderPath = "Lab3/shaders/basicLlumShader.vert";
  graded.diagnostics = {{Severity::Note,
                         {},
                         "graded /home/teacher/lab3/out/intake/12345/Lab3/shaders/basicLlumShader.vert",
                         ""}};
  const pipeline::SubmissionResult relative = relativeToSubmission(graded);
  EXPECT_EQ(relative.diagnostics.front().message, "graded Lab3/shaders/basicLlumShader.vert");
}

TEST_F(ClassReportTest, ARecordSurvivesItsJournalLine) {
  const StudentRecord record = studentRecord(failedResult(), {"12345", "Núria \"N\" Vidal", "Participant 12345"},
                                             "0123abcd", context);
  const std::string line = encodeRecord(record);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  Result<StudentRecord> back = decodeRecord(line);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(encodeRecord(*back), line);
  EXPECT_EQ(back->student.name, "Núria \"N\" Vidal");
  EXPECT_EQ(back->failedCriteria, std::vector<std::string>{"specular"});
  EXPECT_FALSE(decodeRecord("{\"id\": 3").ok());
  EXPECT_THAT(decodeRecord("[]").diagnostics().front().message, HasSubstr("not a student record"));
}

TEST_F(ClassReportTest, ResultsJsonIsOneValidDocumentWrittenAStudentAtATime) {
  // Written a student at a time (memory stays flat with the class), it is exactly the document a JSON tree of
  // the whole class dumps: one with three students, and an empty class.
  std::vector<StudentRecord> records;
  for (const char* id : {"12345", "12346", "pau"})
    records.push_back(studentRecord(failedResult(), {id, std::string("Student ") + id, id}, "key", context));
  const RubricStamp stamp{"lab", "Lab 3.1 \"Phong\"", 10, "h"};
  for (const std::vector<StudentRecord>& set : {records, std::vector<StudentRecord>{}}) {
    const std::string written = classResultsJson(set, stamp);
    const nlohmann::json parsed = nlohmann::json::parse(written);
    EXPECT_EQ(parsed.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", written);
    EXPECT_EQ(parsed.at("schema"), "grader-class/1");
    EXPECT_EQ(parsed.at("students").size(), set.size());
  }
}

TEST_F(ClassReportTest, TheSummaryCountsVerdictsAndTheMostFrequentMistakes) {
  std::vector<StudentRecord> records(4);
  records[0].verdict = "passed", records[0].graded = true, records[0].points = 10;
  records[1].verdict = "failed", records[1].graded = true, records[1].points = 4;
  records[1].faults = {"l-not-normalised", "no-ambient"};
  records[2].verdict = "failed", records[2].graded = true, records[2].points = 6, records[2].faults = {"no-ambient"};
  records[3].verdict = "timed-out", records[3].graded = false, records[3].points = 0;
  for (StudentRecord& r : records) r.maxPoints = 10;
  const ClassSummary summary = summariseClass(records);
  EXPECT_EQ(summary.passed, 1u);
  EXPECT_EQ(summary.failed, 2u);
  EXPECT_EQ(summary.notGraded, 1u);
  EXPECT_DOUBLE_EQ(summary.meanPoints, 20.0 / 3.0);
  ASSERT_EQ(summary.faults.size(), 2u);
  EXPECT_EQ(summary.faults[0].fault, "no-ambient");
  EXPECT_EQ(summary.faults[0].students, 2u);
  const std::string text = classSummaryText(summary, context);
  EXPECT_THAT(text, HasSubstr("4 submissions: 1 passed, 2 failed, 1 could not be graded; mean 6.67 / 10"));
  EXPECT_THAT(text, HasSubstr("2  The ambient term is missing [no-ambient]"));
}

}  // namespace
}  // namespace grader::report
