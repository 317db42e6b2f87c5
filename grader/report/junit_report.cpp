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

/// The test case of one criterion.
std::string testCase(const score::CriterionResult& c, const pipeline::SubmissionResult& result,
                     const ReportContext& context, const std::string& source) {
  std::string out = "    <testcase" + attribute("classname", "shader-grader." + context.rubric.id) +
                    attribute("name", c.id + ": " + c.title) + " time=\"0\"";
  const char* verdict = pipeline::verdictName(result.verdict);
  if (!pipeline::isGraded(result.verdict)) {
    std::string body = result.summary + "\n";
    const std::string findings = feedback::findingsText(result, context, source);
    if (!findings.empty()) body += "\n" + findings;
    return out + ">\n      <error" + attribute("message", result.summary) + attribute("type", verdict) + ">" +
           xmlEscapeText(body) + "</error>\n    </testcase>\n";
  }
  if (c.passed) return out + "/>\n";
  return out + ">\n      <failure" + attribute("message", c.explanation) + attribute("type", verdict) + ">" +
         xmlEscapeText(feedback::criterionFeedback(c, result, context, source)) +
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
  std::string cases;
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const score::CriterionResult& c : result.score.criteria) {
    cases += testCase(c, result, context, source);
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

  const std::string counts = fmt::format(
      " tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\" time=\"0\"", tests, failures, errors);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites" + attribute("name", "shader-grader") + counts + ">\n";
  out += "  <testsuite" + attribute("name", result.submission) + counts + ">\n";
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
