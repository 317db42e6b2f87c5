#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "grader/report/feedback_text.h"
#include "grader/report/formats.h"
#include "grader/report/student_paths.h"

namespace grader::report {

std::string gradescopeResults(const pipeline::SubmissionResult& original, const ReportContext& context,
                              const std::string& source) {
  using nlohmann::json;
  // Students read this: files are named relative to their submission, never /autograder/submission.
  const pipeline::SubmissionResult result = relativeToSubmission(original);
  const rubric::GradescopeSettings& settings = context.rubric.gradescope;
  const bool graded = pipeline::isGraded(result.verdict);
  const std::string findings = feedback::findingsText(result, context, source);

  json tests = json::array();
  int number = 0;
  for (const score::CriterionResult& c : result.score.criteria) {
    ++number;
    std::string output;
    if (graded) {
      output = feedback::criterionFeedback(c, result, context, source);
    } else {
      // Not the student's mistake, or not only: the reason, not a criterion's judgement.
      output = result.summary + "\n";
    }
    const bool alwaysVisible = std::find(settings.visibleCriteria.begin(), settings.visibleCriteria.end(), c.id) !=
                               settings.visibleCriteria.end();
    tests.push_back({{"name", c.id + ": " + c.title},
                     {"number", std::to_string(number)},
                     {"score", c.points},
                     {"max_score", c.maxPoints},
                     {"status", c.passed && graded ? "passed" : "failed"},
                     {"output", output},
                     {"visibility", alwaysVisible ? std::string("visible") : settings.visibility}});
  }

  std::string output = fmt::format(
      "{}\n{}: {}\nscore: {} / {}\n", result.shaderPath.empty() ? result.submission : result.shaderPath,
      pipeline::verdictName(result.verdict), result.summary, feedback::points(result.score.points),
      feedback::points(result.score.maxPoints));
  if (!findings.empty()) output += "\n" + findings;

  const json results{{"score", result.score.points},
                     {"output", output},
                     {"output_format", "text"},
                     {"visibility", settings.visibility},
                     {"stdout_visibility", "hidden"},
                     {"tests", tests},
                     {"extra_data",
                      {{"schema", "grader-gradescope/1"},
                       {"verdict", pipeline::verdictName(result.verdict)},
                       {"graded", graded},
                       {"rubric", context.rubric.id},
                       {"max_score", result.score.maxPoints}}}};
  return results.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace grader::report
