// The class outputs as their readers see them: Moodle's CSV import, the journal's records, the summary.

#include "grader/report/class_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
  const std::string csv = gradebookCsv({record});
  EXPECT_EQ(csv.substr(0, csv.find("\r\n")), "Identifier,Full name,Grade,Maximum Grade,Feedback comments");
  EXPECT_THAT(csv, HasSubstr("\r\nParticipant 12345,Núria Vidal,1,4,\""));
  // Feedback is HTML for Moodle: the student's text is escaped, quotes doubled for CSV, lines joined by <br>.
  EXPECT_THAT(csv, HasSubstr("&lt;script&gt;alert(1)&lt;/script&gt;"));
  EXPECT_THAT(csv, Not(HasSubstr("<script>")));
  EXPECT_THAT(csv, HasSubstr("[failed] Specular term, &quot;Phong&quot; (0/3)"));
  EXPECT_THAT(csv, HasSubstr("1/4: 1 of 2 criteria failed<br>[ok] Compiles and links (1/1)<br>"));
}

TEST_F(ClassReportTest, AGraderFailureLeavesTheGradeEmptyRatherThanAZero) {
  pipeline::SubmissionResult r = failedResult();
  r.verdict = pipeline::Verdict::InternalError;
  r.summary = "the grader could not run its worker";
  const StudentRecord record = studentRecord(r, {"a", "a", "a"}, "k", context);
  EXPECT_FALSE(record.points.has_value());
  EXPECT_THAT(gradebookCsv({record}), HasSubstr("\r\na,a,,4,Not graded: the grader failed on this submission"));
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
