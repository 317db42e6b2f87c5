#include <fmt/format.h>

#include "grader/report/feedback_text.h"
#include "grader/report/formats.h"

namespace grader::report {
namespace {

/// XML 1.0's Char production: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF].
/// Surrogates cannot come out of feedback::validUtf8, so only the controls and U+FFFE/U+FFFF are checked.
bool isXmlControl(unsigned char c) {
  return c < 0x20 && c != '\t' && c != '\n' && c != '\r';
}

std::string attribute(const char* name, const std::string& value) {
  return fmt::format(" {}=\"{}\"", name, xmlEscapeAttribute(value));
}

/// The line of the shader a failed criterion is about: a fault its deductions name, else a fault of the
/// diagnosis of what it checks (gl_Position for the position criterion, the colours for the others), else
/// any diagnosed fault, else the first error with a line (a compile error). 0 when none has one.
int criterionLine(const score::CriterionResult& c, const pipeline::SubmissionResult& result) {
  const auto lineOf = [&result](model::FaultId fault) {
    const auto line = result.faultLines.find(fault);
    return line == result.faultLines.end() ? 0 : line->second.line;
  };
  for (const auto& [fault, deducted] : c.deductions)
    if (const int line = lineOf(fault); line > 0) return line;
  if (result.diagnosis) {
    const diagnose::OutputDiagnosis& own =
        c.check == rubric::CriterionCheck::Position ? result.diagnosis->position : result.diagnosis->colour;
    const diagnose::OutputDiagnosis& other =
        c.check == rubric::CriterionCheck::Position ? result.diagnosis->colour : result.diagnosis->position;
    for (const diagnose::OutputDiagnosis* output : {&own, &other}) {
      if (!output->explained() || output->correct()) continue;
      for (const model::FaultId fault : output->matches.front().faults.list())
        if (const int line = lineOf(fault); line > 0) return line;
    }
  }
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Severity::Error && d.where.line > 0) return d.where.line;
  return 0;
}

/// The body's last line for a test case with a line: "at FILE:LINE" with the test suite's file, which is how
/// test reporters that annotate source (action-junit-report: testParser.ts resolveFileAndLine) find the
/// line when the schema allows no line attribute.
std::string locationLine(const std::string& file, int line) {
  if (file.empty() || line <= 0) return "";
  return fmt::format("\nat {}:{}\n", file, line);
}

/// The test case of one criterion. `file` is the shader's path for annotations ("" when none was found).
std::string testCase(const score::CriterionResult& c, const pipeline::SubmissionResult& result,
                     const ReportContext& context, const std::string& source, const std::string& file) {
  std::string out = "    <testcase" + attribute("classname", "shader-grader." + context.rubric.id) +
                    attribute("name", c.id + ": " + c.title) + " time=\"0\"";
  const char* verdict = pipeline::verdictName(result.verdict);
  if (!pipeline::isGraded(result.verdict)) {
    std::string body = result.summary + "\n";
    const std::string findings = feedback::findingsText(result, context, source);
    if (!findings.empty()) body += "\n" + findings;
    body += locationLine(file, criterionLine(c, result));
    return out + ">\n      <error" + attribute("message", result.summary) + attribute("type", verdict) + ">" +
           xmlEscapeText(body) + "</error>\n    </testcase>\n";
  }
  if (c.passed) return out + "/>\n";
  return out + ">\n      <failure" + attribute("message", c.explanation) + attribute("type", verdict) + ">" +
         xmlEscapeText(feedback::criterionFeedback(c, result, context, source) +
                       locationLine(file, criterionLine(c, result))) +
         "</failure>\n    </testcase>\n";
}

std::string xmlEscape(const std::string& text, bool inAttribute) {
  const std::string valid = feedback::validUtf8(text);
  std::string out;
  out.reserve(valid.size());
  for (std::size_t i = 0; i < valid.size(); ++i) {
    const char c = valid[i];
    const auto u = static_cast<unsigned char>(c);
    // U+FFFE and U+FFFF (EF BF BE, EF BF BF) are not XML characters.
    if (u == 0xEF && i + 2 < valid.size() && static_cast<unsigned char>(valid[i + 1]) == 0xBF &&
        (static_cast<unsigned char>(valid[i + 2]) & 0xFEu) == 0xBE) {
      i += 2;
      continue;
    }
    if (isXmlControl(u)) continue;
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += inAttribute ? "&quot;" : "\"";
        break;
      case '\'':
        out += inAttribute ? "&apos;" : "'";
        break;
      case '\t':
        out += inAttribute ? "&#9;" : "\t";
        break;
      case '\n':
        out += inAttribute ? "&#10;" : "\n";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string xmlEscapeAttribute(const std::string& text) {
  return xmlEscape(text, true);
}
std::string xmlEscapeText(const std::string& text) {
  return xmlEscape(text, false);
}

std::string junitReport(const pipeline::SubmissionResult& result, const ReportContext& context,
                        const std::string& source) {
  const bool graded = pipeline::isGraded(result.verdict);
  const std::string file = result.shaderPath.empty() ? "" : githubAnnotationPath(result, {});
  std::string cases;
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const score::CriterionResult& c : result.score.criteria) {
    cases += testCase(c, result, context, source, file);
    ++tests;
    if (!graded) {
      ++errors;
    } else if (!c.passed) {
      ++failures;
    }
  }
  if (tests == 0) {
    // No criterion to hang the verdict on: one test case holds it.
    ++tests;
    const std::string verdict = pipeline::verdictName(result.verdict);
    std::string item = "    <testcase" + attribute("classname", "shader-grader." + context.rubric.id) +
                       attribute("name", "grading") + " time=\"0\"";
    if (result.verdict == pipeline::Verdict::Passed) {
      cases += item + "/>\n";
    } else {
      const char* element = graded ? "failure" : "error";
      ++(graded ? failures : errors);
      cases += item + ">\n      <" + element + attribute("message", result.summary) +
               attribute("type", verdict) + ">" +
               xmlEscapeText(feedback::findingsText(result, context, source)) + "</" + element +
               ">\n    </testcase>\n";
    }
  }

  // junit-10.xsd (Jenkins xUnit) allows `skipped` and `file` on <testsuite> only, and no file or line on
  // <testcase>: the shader's path goes on the suite, each test case's line at the end of its body.
  const std::string counts = fmt::format(" tests=\"{}\" failures=\"{}\" errors=\"{}\"", tests, failures, errors);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites" + attribute("name", "shader-grader") + counts + " time=\"0\">\n";
  out += "  <testsuite" + attribute("name", result.submission) + counts + " skipped=\"0\" time=\"0\"" +
         (file.empty() ? std::string() : attribute("file", file)) + ">\n";
  out += "    <properties>\n";
  const auto property = [&out](const char* name, const std::string& value) {
    out += "      <property" + attribute("name", name) + attribute("value", value) + "/>\n";
  };
  property("verdict", pipeline::verdictName(result.verdict));
  property("summary", result.summary);
  property("score", feedback::points(result.score.points));
  property("max-score", feedback::points(result.score.maxPoints));
  property("rubric", context.rubric.id);
  property("shader", result.shaderPath);
  out += "    </properties>\n";
  out += cases;
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace grader::report
