#include "grader/score/score.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace grader::score {
namespace {

using rubric::CriterionCheck;

/// What the compared outputs are: the scene's vertices, or on the fragment path the points sampled in its triangles.
std::string pointsWord(const scene::HarnessScene& scene) {
  const bool samples = !scene.objects.empty() && !scene.objects.front().mesh.interpolated.empty();
  return samples ? "points sampled in the triangles" : "vertices";
}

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
  std::size_t nonFiniteVertices = 0;
};

/// The faults of the diagnosis' best explanation (colour and position), or nullopt when something is unexplained.
std::optional<model::FaultSet> diagnosedFaults(const diagnose::Diagnosis* diagnosis) {
  if (diagnosis == nullptr || !diagnosis->colour.explained() || !diagnosis->position.explained()) return std::nullopt;
  model::FaultSet faults;
  for (const diagnose::OutputDiagnosis* o : {&diagnosis->colour, &diagnosis->position})
    for (model::FaultId f : o->matches.front().faults.list()) faults.add(f);
  return faults;
}

CriterionResult passOrFail(const rubric::Criterion& c, bool passed, std::string explanation) {
  CriterionResult r{c.id, c.title, c.check, passed ? c.points : 0.0, c.points, passed, 0, 0, std::nullopt,
                    std::move(explanation), {}};
  return r;
}

/// Replaces the scenario share by the rubric's deductions when every diagnosed fault has one here.
void applyDeductions(const rubric::Criterion& c, const Evidence& evidence, CriterionResult& r) {
  if (r.passed || c.deductions.empty()) return;
  const std::optional<model::FaultSet> faults = diagnosedFaults(evidence.diagnosis);
  if (!faults || faults->empty()) return;
  double total = 0.0;
  std::vector<std::pair<model::FaultId, double>> applied;
  for (model::FaultId f : faults->list()) {
    const auto d = std::find_if(c.deductions.begin(), c.deductions.end(), [&](const auto& e) { return e.first == f; });
    if (d == c.deductions.end()) {
      if (affectsPositionOnly(f) != (c.check == CriterionCheck::Position)) continue;  // a fault of other outputs
      return;  // a diagnosed fault the rubric has no deduction for: the scenario share stands
    }
    applied.push_back(*d);
    total += d->second;
  }
  if (applied.empty()) return;
  r.points = std::max(0.0, c.points - total);
  r.deductions = std::move(applied);
  r.explanation += "; graded by the rubric's deductions for the diagnosed faults";
}

CriterionResult evaluate(const rubric::Criterion& c, const Tolerances& tolerances, const scene::HarnessScene& scene,
                         const Evidence& evidence) {
  CriterionResult r{c.id, c.title, c.check, 0.0, c.points, false, 0, 0, std::nullopt, "", {}};
  switch (c.check) {
    case CriterionCheck::Program: return passOrFail(c, false, "judged by the program path");
    case CriterionCheck::Compiles: return passOrFail(c, true, "the shader compiles and links");
    case CriterionCheck::Interface:
      return passOrFail(c, true, "the shader has every input, uniform and output the harness needs");
    case CriterionCheck::LightUniforms:
      return passOrFail(c, evidence.lightFromUniforms,
                        evidence.lightFromUniforms
                            ? "the light position and colour are uniforms the program sets"
                            : "the light position or colour is a constant in the shader: make them uniforms the "
                              "program sets (uniform vec3 posFocus, colFocus)");
    case CriterionCheck::FaultAbsent: {
      const std::optional<model::FaultSet> faults = diagnosedFaults(evidence.diagnosis);
      const bool present = faults && c.fault && faults->has(*c.fault);
      return passOrFail(c, !present,
                        std::string(present ? "diagnosed: " : "not diagnosed: ") +
                            std::string(c.fault ? model::faultKey(*c.fault) : ""));
    }
    case CriterionCheck::Term: {
      const diagnose::TermCheck* term = nullptr;
      if (evidence.terms != nullptr)
        for (const diagnose::TermCheck& t : *evidence.terms)
          if (t.term == c.term) term = &t;
      if (term == nullptr || term->verdict == diagnose::TermVerdict::NotChecked) {
        r.explanation = "the " + c.term + " term could not be isolated (its scenarios are missing, or the light "
                        "colour is a constant in the shader): judged with the whole colour";
        break;  // falls back to the colour comparison below
      }
      CriterionResult t = passOrFail(c, term->verdict == diagnose::TermVerdict::Right,
                                     "the " + c.term + " term is " + diagnose::termVerdictName(term->verdict) + " (" +
                                         percent(term->shareWithin) + " of " + pointsWord(scene) + ")");
      applyDeductions(c, evidence, t);
      return t;
    }
    default: break;
  }

  std::optional<std::size_t> worstScenario;
  ScenarioCheck worst;
  for (std::size_t s = 0; s < evidence.scenarios.size(); ++s) {
    const Scenario& scenario = evidence.scenarios[s];
    ScenarioCheck check;
    if (c.check == CriterionCheck::CameraInvariance) {
      if (!scenario.cameraInvariantTo) continue;
      const compare::ColourComparison same = compare::compareColours(
          evidence.student[s].colour, evidence.student[*scenario.cameraInvariantTo].colour, tolerances,
          compare::NonFinite::Skip);
      check = {same.matches, same.maxError, same.shareWithin, same.worstVertex, same.nonFiniteVertices};
    } else {
      if (!selects(c, scenario)) continue;
      const compare::ScenarioComparison& cmp = evidence.comparisons[s];
      if (c.check == CriterionCheck::Position) {
        check = {cmp.position.matches, cmp.position.maxError, cmp.position.shareWithin, cmp.position.worstVertex,
                 cmp.position.nonFiniteVertices};
      } else {
        check = {cmp.colour.matches, cmp.colour.maxError, cmp.colour.shareWithin, cmp.colour.worstVertex,
                 cmp.colour.nonFiniteVertices};
      }
    }
    ++r.scenariosChecked;
    if (check.matches) {
      ++r.scenariosMatched;
    } else if (!worstScenario || check.nonFiniteVertices > worst.nonFiniteVertices ||
               (check.nonFiniteVertices == worst.nonFiniteVertices && check.error > worst.error)) {
      worstScenario = s;
      worst = check;
    }
  }

  const std::string fallback = r.explanation;
  r.points = earned(c, r.scenariosMatched, r.scenariosChecked);
  r.passed = r.scenariosChecked > 0 && r.scenariosMatched == r.scenariosChecked;
  if (worstScenario) {
    const Scenario& s = evidence.scenarios[*worstScenario];
    r.worst = WorstCase{s.id, s.description, objectAt(scene, worst.worstVertex), worst.error, worst.shareWithin,
                        worst.nonFiniteVertices, evidence.student[*worstScenario].size()};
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
    r.explanation = (fallback.empty() ? "" : fallback + "; ") + "the colour matches the reference in " + counted;
  }
  if (r.worst && r.worst->nonFiniteVertices > 0) {
    // A NaN or infinite output is named as such: its "error" after clamping says nothing useful.
    r.explanation += "; worst: " + r.worst->scenarioId + " (" + r.worst->scenarioDescription + "), where your " +
                     (c.check == CriterionCheck::Position ? "gl_Position" : "colour") + " is NaN or infinite at " +
                     std::to_string(r.worst->nonFiniteVertices) + " of " + std::to_string(r.worst->vertices) +
                     " " + pointsWord(scene) + " (a division by zero, normalize() of a zero vector, pow() of a negative number, or a "
                     "value so large it overflows)";
  } else if (r.worst) {
    r.explanation += "; worst: " + r.worst->scenarioId + " (" + r.worst->scenarioDescription + "), " +
                     (c.check == CriterionCheck::Position ? "relative error " : "colour off by ") +
                     number(r.worst->error) + " on the " + r.worst->object + ", " + percent(r.worst->shareWithin) +
                     " of " + pointsWord(scene) + " within tolerance";
  }
  applyDeductions(c, evidence, r);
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

Score scoreNotRun(const rubric::Rubric& rubric, const std::string& reason, Reached reached) {
  Score score;
  for (const rubric::Criterion& c : rubric.criteria) {
    if (c.check == CriterionCheck::Compiles && reached == Reached::Compiled) {
      score.criteria.push_back(passOrFail(c, true, "the shader compiles and links"));
      score.points += c.points;
    } else {
      score.criteria.push_back({c.id, c.title, c.check, 0.0, c.points, false, 0, 0, std::nullopt, reason, {}});
    }
    score.maxPoints += c.points;
  }
  return score;
}

}  // namespace grader::score
