// The tool formats (JUnit, GitHub, Gradescope) on results made here, without a GL: their escaping of
// hostile student text (markup, quotes, separators, control characters, malformed UTF-8) and the choices
// each format documents. The real CLI's output is tested against goldens in tests/e2e/formats_test.cpp.

#include "grader/report/formats.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "grader/rubric/load.h"
#include "tests/e2e/format_checks.h"

namespace grader::report {
namespace {

using nlohmann::json;
using testing::HasSubstr;
using testing::Not;

/// Student text with everything a format must escape: markup, quotes, the formats' separators, a tab, CR,
/// LF, C0 controls, DEL, U+FFFE, a lone continuation byte and a truncated sequence.
const std::string kHostile =
    "a < b && c > d \"q\" 'a' %0A ::x, y: `t` *s* _u_ |p| [l](h) # $m$\t\r\nnext "
    "\x01\x1f\x7f \xEF\xBF\xBE \x80 \xC3";

class FormatsTest : public testing::Test {
 protected:
  pipeline::SubmissionResult compileError() const {
    pipeline::SubmissionResult r;
    r.submission = "course, lab: 100%";
    r.shaderPath = "shaders/basic<&\">.vert";
    r.shaderFile = "course, lab: 100%/shaders/basic<&\">.vert";
    r.verdict = pipeline::Verdict::CompileError;
    r.summary = "the shader does not compile: 1 error, at line 2";
    r.diagnostics.push_back({Severity::Error,
                             {r.shaderPath, 2, 5},
                             "'" + kHostile + "' : undeclared identifier",
                             "declare it: " + kHostile});
    r.diagnostics.push_back({Severity::Warning, {r.shaderPath, 0, 0}, "a warning without a line", ""});
    score::CriterionResult compiles;
    compiles.id = "compiles", compiles.title = "Compiles & <links>", compiles.maxPoints = 1;
    compiles.explanation = r.summary;
    score::CriterionResult colour;
    colour.id = "colour", colour.title = "Colour | \"Phong\"", colour.maxPoints = 3;
    colour.explanation = r.summary;
    r.score = {{compiles, colour}, 0, 4};
    return r;
  }

  rubric::Rubric rubric = rubric::builtInRubric(rubric::kDefaultRubricId).value();
  diagnose::Catalogue catalogue = diagnose::Catalogue::builtIn().value();
  ReportContext context{rubric, catalogue, diagnose::Language::English};
  const std::string source = "void main() {\n    x = ``` " + kHostile + ";\n}\n";
};

TEST(XmlEscape, EscapesMarkupAndDropsWhatXmlForbids) {
  EXPECT_EQ(xmlEscapeAttribute("a<b>&\"c\"'d'\te\nf\rg"),
            "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;&#9;e&#10;f&#13;g");
  EXPECT_EQ(xmlEscapeText("a<b>&\"c\"'d'\te\nf\rg"), "a&lt;b&gt;&amp;\"c\"'d'\te\nf&#13;g");
  EXPECT_EQ(xmlEscapeText("x\x01\x08\x0b\x0c\x1fy"), "xy");                          // C0 controls
  EXPECT_EQ(xmlEscapeText("x\xEF\xBF\xBE\xEF\xBF\xBFy"), "xy");                      // U+FFFE, U+FFFF
  EXPECT_EQ(xmlEscapeText("x\xEF\xBF\xBDy"), "x\xEF\xBF\xBDy");                      // U+FFFD stays
  EXPECT_EQ(xmlEscapeText("\xC3\xA9\xF0\x9F\x98\x80"), "\xC3\xA9\xF0\x9F\x98\x80");  // é, an emoji
  EXPECT_EQ(xmlEscapeText("a\x80"), "a\xEF\xBF\xBD");                                // lone continuation byte
  EXPECT_EQ(xmlEscapeText("a\xC3"), "a\xEF\xBF\xBD");                                // truncated sequence
  EXPECT_EQ(xmlEscapeText("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // an encoded surrogate
  EXPECT_EQ(xmlEscapeText("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
}

TEST(GithubEscape, FollowsTheToolkitsRules) {
  EXPECT_EQ(githubEscapeData("100% done\r\nnext: a, b"), "100%25 done%0D%0Anext: a, b");
  EXPECT_EQ(githubEscapeProperty("100% done\r\nnext: a, b"), "100%25 done%0D%0Anext%3A a%2C b");
}

TEST(MarkdownEscape, LeavesNoMarkupAndNoLineBreaks) {
  EXPECT_EQ(markdownEscape("a*b*_c_ `d` [e](f) <g> |h| ~i~ & $j$ !k #l"),
            "a\\*b\\*\\_c\\_ \\`d\\` \\[e\\](f) \\<g\\> \\|h\\| \\~i\\~ \\& \\$j\\$ \\!k \\#l");
  EXPECT_EQ(markdownEscape("- item"), "\\- item");
  EXPECT_EQ(markdownEscape("  + item"), "  \\+ item");
  EXPECT_EQ(markdownEscape("12. item and 3.5 - 2"), "12\\. item and 3.5 - 2");
  EXPECT_EQ(markdownEscape("a\nb\r\tc\x01"), "a b  c");
}

TEST_F(FormatsTest, JunitIsWellFormedWhateverTheStudentWrote) {
  const std::string xml = junitReport(compileError(), context, source);
  e2e::XmlChecker checker(xml);
  const std::optional<e2e::XmlElement> root = checker.parse();
  ASSERT_TRUE(root) << checker.error() << "\n" << xml;
  e2e::expectValidJunit(xml, 2);
  const e2e::XmlElement& suite = root->children.at(0);
  EXPECT_EQ(suite.attributes.at("name"), "course, lab: 100%");
  const e2e::XmlElement& colour = suite.children.at(2);
  EXPECT_EQ(colour.attributes.at("name"), "colour: Colour | \"Phong\"");
  const e2e::XmlElement& failure = colour.children.at(0);
  EXPECT_EQ(failure.name, "failure");  // a compile error is graded: the student's failure
  EXPECT_EQ(failure.attributes.at("type"), "compile-error");
  EXPECT_THAT(failure.text, HasSubstr("shaders/basic<&\">.vert:2:5: error: 'a < b && c > d \"q\" 'a'"));
  EXPECT_THAT(failure.text, HasSubstr("hint: declare it: "));
  EXPECT_THAT(failure.text, HasSubstr("   2 |     x = ``` a < b"));  // the quoted line
  EXPECT_THAT(xml, Not(HasSubstr("\x01")));
  EXPECT_EQ(e2e::junitSchemaErrors(xml), "");
  // Where a test reporter annotates: the suite's file, and the line at the end of the failure (junit-10.xsd
  // allows no file or line on a test case).
  EXPECT_EQ(suite.attributes.at("file"), "course, lab: 100%/shaders/basic<&\">.vert");
  EXPECT_EQ(colour.attributes.count("file") + colour.attributes.count("line"), 0u);
  EXPECT_THAT(failure.text, testing::EndsWith("\nat course, lab: 100%/shaders/basic<&\">.vert:2\n"));
}

TEST_F(FormatsTest, JunitReportsAShaderThatCouldNotBeGradedAsErrors) {
  pipeline::SubmissionResult r = compileError();
  r.verdict = pipeline::Verdict::TimedOut;
  r.summary = "your shader used more than 10 s of processor time while the GL ran it";
  r.diagnostics.clear();
  const std::string xml = junitReport(r, context, "");
  e2e::expectValidJunit(xml, 2);
  EXPECT_THAT(xml, HasSubstr("tests=\"2\" failures=\"0\" errors=\"2\""));
  EXPECT_THAT(
      xml,
      HasSubstr(
          "<error message=\"your shader used more than 10 s of processor time while the GL ran it\" type=\"timed-out\">"));
  EXPECT_EQ(e2e::junitSchemaErrors(xml), "");
}

TEST_F(FormatsTest, TheSchemaTheJunitIsCheckedWithRefusesWhatJenkinsXunitRefuses) {
  // The check can fail: junit-10.xsd has no skipped on <testsuites> and no file or line on <testcase>.
  const std::string xml = junitReport(compileError(), context, source);
  std::string withSkipped = xml;
  withSkipped.replace(withSkipped.find("<testsuites "), 12, "<testsuites skipped=\"0\" ");
  EXPECT_THAT(e2e::junitSchemaErrors(withSkipped), HasSubstr("attribute 'skipped': The attribute 'skipped' is not allowed"));
  std::string withLine = xml;
  withLine.replace(withLine.find("<testcase "), 10, "<testcase line=\"2\" ");
  EXPECT_THAT(e2e::junitSchemaErrors(withLine), HasSubstr("attribute 'line': The attribute 'line' is not allowed"));
}

TEST_F(FormatsTest, GithubAnnotationsKeepToTheGrammarAndRoundTrip) {
  const pipeline::SubmissionResult r = compileError();
  const std::string text = githubAnnotations(r, context, {});
  const std::vector<e2e::Annotation> annotations = e2e::parseAnnotations(text);
  ASSERT_EQ(annotations.size(), 3u) << text;
  EXPECT_EQ(annotations[0].command, "error");
  EXPECT_EQ(annotations[0].file, "course, lab: 100%/shaders/basic<&\">.vert");
  EXPECT_EQ(annotations[0].line, 2);
  EXPECT_EQ(annotations[0].message, r.diagnostics[0].message + "\nhint: " + r.diagnostics[0].hint);
  EXPECT_EQ(annotations[1].command, "warning");
  EXPECT_EQ(annotations[1].line, 1);  // no line: the file's first
  EXPECT_EQ(annotations[2].command, "notice");
  EXPECT_EQ(annotations[2].title, "shader-grader: compile-error: 0 / 4 points");
  EXPECT_THAT(annotations[2].message, HasSubstr("\nFAIL colour (0 / 3): Colour | \"Phong\""));
}

TEST_F(FormatsTest, GithubPathsAreRelativeToTheRepository) {
  pipeline::SubmissionResult r;
  r.submission = "./students//ana";
  r.shaderPath = "Lab3/shaders/basicLlumShader.vert";
  r.shaderFile = "./students//ana/Lab3/shaders/basicLlumShader.vert";
  EXPECT_EQ(githubAnnotationPath(r, {}), "students/ana/Lab3/shaders/basicLlumShader.vert");
  EXPECT_EQ(githubAnnotationPath(r, {"course/"}), "course/students/ana/Lab3/shaders/basicLlumShader.vert");
  r.submission = "my.vert", r.shaderPath = "my.vert", r.shaderFile = "my.vert";
  EXPECT_EQ(githubAnnotationPath(r, {}), "my.vert");
  r.submission = "shaders/my.vert", r.shaderPath = "my.vert", r.shaderFile = "shaders/my.vert";
  EXPECT_EQ(githubAnnotationPath(r, {}), "shaders/my.vert");  // a file: not joined with its own name
  r.shaderPath.clear(), r.shaderFile.clear();                 // no shader found
  EXPECT_EQ(githubAnnotationPath(r, {}), "shaders/my.vert");
}

TEST_F(FormatsTest, TheStepSummaryEscapesTheStudentsText) {
  const std::string md = githubStepSummary(compileError(), context, source, {});
  EXPECT_THAT(md, HasSubstr("`course, lab: 100%/shaders/basic<&\">.vert`"));  // inline code: taken literally
  EXPECT_THAT(md, HasSubstr("a \\< b \\&\\& c \\> d"));
  EXPECT_THAT(md, HasSubstr("| \xE2\x9D\x8C | `colour` Colour \\| \"Phong\" | 0 / 3 |  |"));
  // The quoted line is fenced with more backticks than it holds.
  EXPECT_THAT(md, HasSubstr("````glsl\n"));
  EXPECT_THAT(md, Not(HasSubstr("\x01")));
  EXPECT_THAT(md, Not(HasSubstr("\r")));
}

TEST_F(FormatsTest, GradescopeResultsAreValidJson) {
  const std::string text = gradescopeResults(compileError(), context, source);
  const json results = json::parse(text);  // malformed UTF-8 was replaced
  e2e::expectValidGradescope(results, 2);
  EXPECT_EQ(results.at("tests").at(1).at("status"), "failed");
  EXPECT_THAT(results.at("tests").at(1).at("output").get<std::string>(), HasSubstr("undeclared identifier"));
  EXPECT_EQ(results.at("extra_data").at("graded"), true);
  EXPECT_EQ(results.at("visibility"), "visible");
}

TEST_F(FormatsTest, GradescopeShowsWhatTheRubricSaysWhenItSaysIt) {
  rubric.gradescope.visibility = "after_published";
  rubric.gradescope.visibleCriteria = {"compiles"};
  const json results = json::parse(gradescopeResults(compileError(), context, source));
  e2e::expectValidGradescope(results, 2);
  EXPECT_EQ(results.at("visibility"), "after_published");
  EXPECT_EQ(results.at("tests").at(0).at("visibility"), "visible");  // compiles: always shown
  EXPECT_EQ(results.at("tests").at(1).at("visibility"), "after_published");
}

TEST_F(FormatsTest, GradescopeNamesNoFolderOfTheGradingMachine) {
  pipeline::SubmissionResult r = compileError();
  r.verdict = pipeline::Verdict::NoShader;
  r.submission = "/autograder/submission";
  r.shaderPath.clear();
  r.shaderFile.clear();
  r.summary = "no vertex shader found in /autograder/submission (looked for **/*.vert)";
  r.diagnostics = {{Severity::Error, {r.submission, 0, 0}, r.summary, "hand in your vertex shader"}};
  for (score::CriterionResult& c : r.score.criteria) c.explanation = r.summary;
  const std::string text = gradescopeResults(r, context, "");
  EXPECT_EQ(text.find("/autograder"), std::string::npos) << text;
  EXPECT_THAT(text, HasSubstr("no vertex shader found in your submission (looked for **/*.vert)"));
}

}  // namespace
}  // namespace grader::report
