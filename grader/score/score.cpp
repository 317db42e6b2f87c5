#include "grader/score/score.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace grader::score {
namespace {

using rubric::CriterionCheck;

std::string objectAt(const scene::HarnessScene& scene, std::size_t vertex) {
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    if (vertex < scene.firstVertex(o + 1)) return scene.objects[o].name;
  return "";
}

std::string percent(double share) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << share * 100.0 << "%";
  return out.str();
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

double earned(const rubric::Criterion& c, std::size_t matched, std::size_t checked) {
  if (checked == 0) return 0.0;
  if (matched == checked) return c.points;
  if (c.credit == rubric::Credit::AllOrNothing) return 0.0;
  const double raw = c.points * static_cast<double>(matched) / static_cast<double>(checked);
  return std::floor(raw * 4.0 + 1e-9) / 4.0;
}

/// One scenario's verdict for a criterion: matched, and the error figures to report if not.
struct ScenarioCheck {
  bool matches = true;
  double error = 0.0;
  double shareWithin = 1.0;
  std::size_t worstVertex = 0;
};

CriterionResult evaluate(const rubric::Criterion& c, const Tolerances& tolerances, const scene::HarnessScene& scene,
                         const Evidence& evidence) {
  CriterionResult r{c.id, c.title, c.check, 0.0, c.points, false, 0, 0, std::nullopt, ""};
  if (c.check == CriterionCheck::Compiles) {
    r.points = c.points;
    r.passed = true;
    r.explanation = "the shader compiles, links and has every input, uniform and output the harness needs";
    return r;
  }

  std::optional<std::size_t> worstScenario;
  ScenarioCheck worst;
  for (std::size_t s = 0; s < evidence.scenarios.size(); ++s) {
    const Scenario& scenario = evidence.scenarios[s];
    ScenarioCheck check;
    if (c.check == CriterionCheck::CameraInvariance) {
      if (!scenario.cameraInvariantTo) continue;
      const compare::ColourComparison same = compare::compareColours(
          evidence.student[s].colour, evidence.student[*scenario.cameraInvariantTo].colour, tolerances);
      check = {same.matches, same.maxError, same.shareWithin, same.worstVertex};
    } else {
      if (!selects(c, scenario)) continue;
      const compare::ScenarioComparison& cmp = evidence.comparisons[s];
      if (c.check == CriterionCheck::Position) {
        check = {cmp.position.matches, cmp.position.maxError, cmp.position.shareWithin, cmp.position.worstVertex};
      } else {
        check = {cmp.colour.matches, cmp.colour.maxError, cmp.colour.shareWithin, cmp.colour.worstVertex};
      }
    }
    ++r.scenariosChecked;
    if (check.matches) {
      ++r.scenariosMatched;
    } else if (!worstScenario || check.error > worst.error) {
      worstScenario = s;
      worst = check;
    }
  }

  r.points = earned(c, r.scenariosMatched, r.scenariosChecked);
  r.passed = r.scenariosChecked > 0 && r.scenariosMatched == r.scenariosChecked;
  if (worstScenario) {
    const Scenario& s = evidence.scenarios[*worstScenario];
    r.worst = WorstCase{s.id, s.description, objectAt(scene, worst.worstVertex), worst.error, worst.shareWithin};
  }

  const std::string counted =
      std::to_string(r.scenariosMatched) + " of " + std::to_string(r.scenariosChecked) + " scenarios";
  if (r.scenariosChecked == 0) {
    r.explanation = "the rubric selects no scenario for this criterion (a rubric problem: tell your instructor)";
  } else if (c.check == CriterionCheck::CameraInvariance) {
    r.explanation = r.passed ? "the diffuse shading stays put when only the camera moves (" + counted + ")"
                             : "your diffuse shading changes when only the camera moves (" + counted +
                                   " unchanged): the light or the normals are not in eye space";
  } else if (c.check == CriterionCheck::Position) {
    r.explanation = r.passed ? "gl_Position matches in " + counted
                             : "gl_Position differs from proj * view * TG * vertex (" + counted + " match)";
  } else {
    r.explanation = "the colour matches the reference in " + counted;
  }
  if (r.worst) {
    r.explanation += "; worst: " + r.worst->scenarioId + " (" + r.worst->scenarioDescription + "), " +
                     (c.check == CriterionCheck::Position ? "relative error " : "colour off by ") +
                     number(r.worst->error) + " on the " + r.worst->object + ", " + percent(r.worst->shareWithin) +
                     " of vertices within tolerance";
  }
  return r;
}

}  // namespace

bool Score::passedAll() const {
  return std::all_of(criteria.begin(), criteria.end(), [](const CriterionResult& c) { return c.passed; });
}

bool selects(const rubric::Criterion& criterion, const Scenario& scenario) {
  const bool included = std::any_of(criterion.scenarioTags.begin(), criterion.scenarioTags.end(),
                                    [&](const std::string& tag) { return tag == "*" || scenario.hasTag(tag); });
  const bool excluded = std::any_of(criterion.excludeTags.begin(), criterion.excludeTags.end(),
                                    [&](const std::string& tag) { return scenario.hasTag(tag); });
  return included && !excluded;
}

Score scoreRun(const rubric::Rubric& rubric, const scene::HarnessScene& scene, const Evidence& evidence) {
  Score score;
  for (const rubric::Criterion& c : rubric.criteria) {
    score.criteria.push_back(evaluate(c, rubric.tolerances, scene, evidence));
    score.points += score.criteria.back().points;
    score.maxPoints += c.points;
  }
  return score;
}

Score scoreNotRun(const rubric::Rubric& rubric, const std::string& reason) {
  Score score;
  for (const rubric::Criterion& c : rubric.criteria) {
    score.criteria.push_back({c.id, c.title, c.check, 0.0, c.points, false, 0, 0, std::nullopt, reason});
    score.maxPoints += c.points;
  }
  return score;
}

}  // namespace grader::score
