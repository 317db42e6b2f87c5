#include "grader/diagnose/metamorphic.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "grader/compare/compare.h"

namespace grader::diagnose {
namespace {

MetamorphicCheck notApplicable(std::string id, std::string relation) {
  return {std::move(id), std::move(relation), false, true, "", ""};
}

/// Ambient + diffuse must not change when only the camera moves (a scene light, world space).
MetamorphicCheck cameraInvariance(const std::vector<Scenario>& scenarios, const std::vector<VertexOutputs>& student,
                                  const Tolerances& tolerances) {
  MetamorphicCheck check{"scene-light-ignores-camera",
                         "moving only the camera leaves the ambient and diffuse shading unchanged", true, true, "", ""};
  bool any = false;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (!scenarios[s].cameraInvariantTo) continue;
    any = true;
    const compare::ColourComparison same =
        compare::compareColours(student[s].colour, student[*scenarios[s].cameraInvariantTo].colour, tolerances,
                                compare::NonFinite::Skip);
    if (!same.matches && check.holds) {
      check.holds = false;
      check.scenario = scenarios[s].id;
    }
  }
  if (!any) return notApplicable(check.id, check.relation);
  if (!check.holds)
    check.explanation = "your diffuse shading changes when only the camera moves: your light or your normals are "
                        "not in eye space (SCO)";
  return check;
}

/// With a black light only the ambient term remains: llumAmbient * matamb.
MetamorphicCheck blackLight(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                            const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                            const Tolerances& tolerances) {
  const std::string id = "black-light-leaves-ambient";
  const std::string relation = "with a black light colour only the ambient term llumAmbient * matamb remains";
  const std::optional<std::size_t> black = findScenario(scenarios, "light-colour-black");
  if (!black || correct.constants.colour) return notApplicable(id, relation);
  std::vector<glm::dvec3> ambient;
  for (const model::ShadedVertex& v : model::shadeScenario(scene, scenarios[*black], correct)) ambient.push_back(v.ambient);
  MetamorphicCheck check{id, relation, true, true, "", ""};
  // NaNs here come from the specular term (pow overflowing, times the black colour): the diagnosis names them.
  if (compare::compareColours(student[*black].colour, ambient, tolerances, compare::NonFinite::Skip).matches) return check;
  check.holds = false;
  check.scenario = scenarios[*black].id;
  const bool allBlack = std::all_of(student[*black].colour.begin(), student[*black].colour.end(),
                                    [&](const glm::dvec3& c) { return glm::length(c) <= tolerances.colour; });
  check.explanation = allBlack ? "with a black light your shader gives black everywhere: the ambient term "
                                 "(llumAmbient * matamb) is missing"
                               : "with a black light your shader does not give the ambient term alone: the "
                                 "ambient term is wrong, or the diffuse or specular term does not use the light "
                                 "colour";
  return check;
}

/// Diffuse + specular scale with the light colour: out(c) - out(black) = c / c_base * (out(base) - out(black)).
MetamorphicCheck linearInLightColour(const std::vector<Scenario>& scenarios, const std::vector<VertexOutputs>& student,
                                     const model::ReferenceSettings& correct, const Tolerances& tolerances) {
  const std::string id = "linear-in-light-colour";
  const std::string relation = "the diffuse and specular terms scale with the light colour";
  const std::optional<std::size_t> base = findScenario(scenarios, "base");
  const std::optional<std::size_t> black = findScenario(scenarios, "light-colour-black");
  if (!base || !black || correct.constants.colour) return notApplicable(id, relation);
  MetamorphicCheck check{id, relation, false, true, "", ""};
  for (const char* coloured : {"light-colour-warm", "light-colour-blue"}) {
    const std::optional<std::size_t> s = findScenario(scenarios, coloured);
    if (!s) continue;
    const glm::dvec3 baseColour = scenarios[*base].light.colour;
    if (baseColour.x <= 0.0 || baseColour.y <= 0.0 || baseColour.z <= 0.0) continue;  // no ratio to scale by
    check.applicable = true;
    const glm::dvec3 ratio = scenarios[*s].light.colour / baseColour;
    std::size_t off = 0, counted = 0;
    for (std::size_t v = 0; v < student[*s].size(); ++v) {
      const glm::dvec3 lit = student[*s].colour[v] - student[*black].colour[v];
      const glm::dvec3 expected = ratio * (student[*base].colour[v] - student[*black].colour[v]);
      bool finite = true;
      for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(lit[c]) && std::isfinite(expected[c]);
      if (!finite) continue;
      ++counted;
      for (int c = 0; c < 3; ++c) {
        if (std::abs(lit[c] - expected[c]) > tolerances.colour * std::max(1.0, std::abs(expected[c]))) {
          ++off;
          break;
        }
      }
    }
    if (counted > 0 && static_cast<double>(counted - off) / static_cast<double>(counted) < tolerances.vertexShare) {
      check.holds = false;
      check.scenario = coloured;
    }
  }
  if (!check.applicable) return notApplicable(id, relation);
  if (!check.holds)
    check.explanation = "your diffuse and specular terms do not scale with the light colour: the light colour is "
                        "hard-coded, or added instead of multiplied";
  return check;
}

/// Moving the light changes the shading somewhere.
MetamorphicCheck lightMatters(const std::vector<Scenario>& scenarios, const std::vector<VertexOutputs>& student,
                              const model::ReferenceSettings& correct, const Tolerances& tolerances) {
  const std::string id = "light-position-matters";
  const std::string relation = "moving the light changes the shading";
  const std::optional<std::size_t> base = findScenario(scenarios, "base");
  if (!base || correct.constants.position) return notApplicable(id, relation);
  bool any = false;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (!scenarios[s].hasTag("light-position") || scenarios[s].hasTag("lambert")) continue;
    any = true;
    if (compare::compareColours(student[s].colour, student[*base].colour, tolerances).maxError > tolerances.colour)
      return {id, relation, true, true, "", ""};
  }
  if (!any) return notApplicable(id, relation);
  return {id, relation, true, false, "light-left",
          "your shading does not change when the light moves: the light position is hard-coded or not used"};
}

}  // namespace

std::vector<MetamorphicCheck> metamorphicChecks(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                                const std::vector<VertexOutputs>& student,
                                                const model::ReferenceSettings& correct, const Tolerances& tolerances) {
  std::vector<MetamorphicCheck> checks;
  if (correct.lightSpace == LightSpace::World) checks.push_back(cameraInvariance(scenarios, student, tolerances));
  checks.push_back(blackLight(scene, scenarios, student, correct, tolerances));
  checks.push_back(linearInLightColour(scenarios, student, correct, tolerances));
  checks.push_back(lightMatters(scenarios, student, correct, tolerances));
  return checks;
}

}  // namespace grader::diagnose
