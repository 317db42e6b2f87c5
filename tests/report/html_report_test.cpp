// The HTML reports as a browser shows them: student text escaped, the diagnosed line marked and linked,
// pictures embedded, the class summary's charts and links.

#include "grader/report/html_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "grader/rubric/load.h"

namespace grader::report {
namespace {

using testing::HasSubstr;
using testing::Not;

class HtmlReportTest : public testing::Test {
 protected:
  pipeline::SubmissionResult diagnosed() const {
    pipeline::SubmissionResult r;
    r.submission = "<b>anna</b>";
    r.shaderPath = "shaders/basicLlumShader.vert";
    r.verdict = pipeline::Verdict::Failed;
    r.summary = "1 of 1 criteria failed";
    score::CriterionResult colour;
    colour.id = "specular", colour.title = "Specular term", colour.maxPoints = 3;
    colour.explanation = "the colour matches the reference in 0 of 24 scenarios";
    r.score = {{colour}, 0, 3};
    r.diagnosis = diagnose::Diagnosis{};
    r.diagnosis->colour.matches = {{model::FaultSet{model::FaultId::LNotNormalised}, 0.0}};
    r.diagnosis->position.matches = {{model::FaultSet{}, 0.0}};
    r.faultLines[model::FaultId::LNotNormalised] = {r.shaderPath, 3, 0};
    r.diagnostics.push_back({Severity::Warning, {r.shaderPath, 2, 0}, "a 'quoted' <thing> & more", "a hint"});
    return r;
  }

  rubric::Rubric rubric = rubric::builtInRubric(rubric::kDefaultRubricId).value();
  diagnose::Catalogue catalogue = diagnose::Catalogue::builtIn().value();
  ReportContext context{rubric, catalogue, diagnose::Language::English};
  std::string source = "// <script>alert('owned')</script>\nvoid f();\nvec3 L = focus - vertex;\n";
};

TEST_F(HtmlReportTest, StudentTextIsEscapedEverywhere) {
  EXPECT_EQ(escapeHtml("<a href=\"x\">'&'</a>"), "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;");
  const std::string html = htmlReport(diagnosed(), context, source, {});
  EXPECT_THAT(html, Not(HasSubstr("<script")));
  EXPECT_THAT(html, HasSubstr("// &lt;script&gt;alert(&#39;owned&#39;)&lt;/script&gt;"));
  EXPECT_THAT(html, HasSubstr("&lt;b&gt;anna&lt;/b&gt;"));
  EXPECT_THAT(html, HasSubstr("a &#39;quoted&#39; &lt;thing&gt; &amp; more"));
}

TEST_F(HtmlReportTest, TheDiagnosisPointsAtItsMarkedLine) {
  const std::string html = htmlReport(diagnosed(), context, source, {});
  EXPECT_THAT(html, HasSubstr("<b>L is not normalised</b>"));
  EXPECT_THAT(html, HasSubstr("<a href=\"#line-3\">shaders/basicLlumShader.vert:3</a>"));
  EXPECT_THAT(html, HasSubstr("<span class=\"line marked\" id=\"line-3\">"));
  EXPECT_THAT(html, HasSubstr("<span class=\"line\" id=\"line-2\">"));  // a warning does not mark its line
  EXPECT_THAT(html, HasSubstr("fix:</b> vec3 L = normalize("));
}

TEST_F(HtmlReportTest, PicturesAreEmbeddedWithTheScenarioInWords) {
  ScenarioPictures p;
  p.scenarioId = "camera-orbit-60";
  p.description = "camera orbited 60 degrees around the scene";
  p.why = "a reference view";
  p.width = p.height = 2;
  p.comparison.pixels = 4;
  p.comparison.psnr = std::numeric_limits<double>::infinity();
  p.studentPng = p.referencePng = p.differencePng = std::string("\x89PNG\r\n\x1a\n", 8);
  const std::string html = htmlReport(diagnosed(), context, source, {p});
  EXPECT_THAT(html, HasSubstr("camera orbited 60 degrees around the scene"));
  EXPECT_THAT(html, HasSubstr("<img src=\"data:image/png;base64,iVBORw0KGgo"));
  EXPECT_THAT(html, HasSubstr("PSNR infinite (identical)"));
}

TEST_F(HtmlReportTest, WithoutThePictureModuleThePageSaysWhyItHasNoPictures) {
  pipeline::GradingSetup setup = pipeline::makeGradingSetup(rubric, "/nonexistent/grader-worker");
  pipeline::SubmissionResult ran = diagnosed();
  ran.reference = rubric::referenceSettings(rubric, {});
  ran.outputs.resize(setup.scenarios.size());
  const PictureMaker missing(ImageCodec::load("/nonexistent/grader_image.so"));
  const std::string html = htmlPage(missing, setup, ran, context, source);
  EXPECT_THAT(html, HasSubstr("No pictures: the grader could not draw them (cannot load the picture module "
                              "/nonexistent/grader_image.so"));
  EXPECT_THAT(html, HasSubstr("Your grade does not depend on them."));
  EXPECT_THAT(html, HasSubstr("<b>L is not normalised</b>"));  // everything else is there
}

TEST_F(HtmlReportTest, TheClassSummaryChartsAndLinksEveryStudent) {
  std::vector<StudentRecord> records(2);
  records[0].student = {"12345", "Núria Vidal", "Participant 12345"};
  records[0].verdict = "failed", records[0].graded = true, records[0].points = 4, records[0].maxPoints = 10;
  records[0].faults = {"l-not-normalised"};
  records[1].student = {"pau soler/x", "Pau <Soler>", "pau soler/x"};
  records[1].verdict = "passed", records[1].graded = true, records[1].points = 10, records[1].maxPoints = 10;
  const std::string html = classSummaryHtml(records, {"lab", "Lab 3.1", 10, "h"}, catalogue, diagnose::Language::English);
  EXPECT_THAT(html, HasSubstr("<a href=\"students/12345/report.html\">Núria Vidal</a>"));
  // An id that is not a safe folder name links to the folder safeFileName gives it (with a hash of the id).
  EXPECT_THAT(html, HasSubstr("<a href=\"students/" + percentEncode(safeFileName("pau soler/x")) +
                              "/report.html\">Pau &lt;Soler&gt;</a>"));
  EXPECT_THAT(html, HasSubstr("<a href=\"students/pau%20soler_x~"));
  EXPECT_THAT(html, HasSubstr("aria-label=\"score distribution\""));
  EXPECT_THAT(html, HasSubstr(">L is not normalised</text>"));
  const std::string csv = classSummaryCsv(records);
  EXPECT_THAT(csv, HasSubstr("measure,category,students\r\nverdict,failed,1\r\nverdict,passed,1\r\n"));
  EXPECT_THAT(csv, HasSubstr("score,4,1\r\n"));
  EXPECT_THAT(csv, HasSubstr("score,10,1\r\nmistake,l-not-normalised,1\r\n"));
}

}  // namespace
}  // namespace grader::report
