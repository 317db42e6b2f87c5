#include "grader/diagnose/terms.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "grader/compare/compare.h"

namespace grader::diagnose {
namespace {

std::vector<glm::dvec3> difference(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
  std::vector<glm::dvec3> out(a.size());
  for (std::size_t v = 0; v < a.size(); ++v) out[v] = a[v] - b[v];
  return out;
}

/// Share of vertices where the two raw colours agree within the tolerance. With skipNonFinite, a vertex
/// where the student's value is not finite is left out: for the ambient and diffuse terms such a NaN comes
/// from the specular term (pow overflowing, times a zero colour), says nothing about them, and the diagnosis
/// names its cause; the specular term owns its NaNs. With fewer than half the vertices left, the share is 0.
double shareAgreeing(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected, double tolerance,
                     bool skipNonFinite) {
  if (expected.empty()) return 1.0;
  std::size_t within = 0, judged = 0;
  for (std::size_t v = 0; v < expected.size(); ++v) {
    const bool finite = std::isfinite(actual[v].x) && std::isfinite(actual[v].y) && std::isfinite(actual[v].z);
    if (skipNonFinite && !finite) continue;
    ++judged;
    bool agrees = true;
    for (int c = 0; c < 3; ++c) {
      const double a = actual[v][c], e = expected[v][c];
      agrees = agrees && std::abs(a - e) <= tolerance * std::max(1.0, std::abs(e));
    }
    within += agrees ? 1 : 0;
  }
  if (2 * judged < expected.size()) return 0.0;
  return static_cast<double>(within) / static_cast<double>(judged);
}

}  // namespace

const char* termVerdictName(TermVerdict verdict) {
  switch (verdict) {
    case TermVerdict::Right: return "right";
    case TermVerdict::Wrong: return "wrong";
    case TermVerdict::NotChecked: return "not-checked";
  }
  return "not-checked";
}

std::optional<IsolatedTerms> isolateTerms(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                          const std::vector<VertexOutputs>& student,
                                          const model::ReferenceSettings& correct) {
  const std::optional<std::size_t> base = findScenario(scenarios, "base");
  const std::optional<std::size_t> black = findScenario(scenarios, "light-colour-black");
  const std::optional<std::size_t> lambert = findScenario(scenarios, "lambert-base");
  if (!base || !black || !lambert || correct.constants.colour) return std::nullopt;

  // The reference's terms, shaded in the same scenarios.
  std::vector<glm::dvec3> ambient;
  for (const model::ShadedVertex& v : model::shadeScenario(scene, scenarios[*black], correct)) ambient.push_back(v.ambient);
  const VertexOutputs referenceLambert = model::evaluateScenario(scene, scenarios[*lambert], correct);
  const VertexOutputs referenceBase = model::evaluateScenario(scene, scenarios[*base], correct);

  IsolatedTerms terms;
  terms.ambient = {student[*black].colour, ambient};
  terms.diffuse = {difference(student[*lambert].colour, student[*black].colour), difference(referenceLambert.colour, ambient)};
  if (correct.model != model::LightingModel::Lambert)
    terms.specular = {difference(student[*base].colour, student[*lambert].colour),
                      difference(referenceBase.colour, referenceLambert.colour)};
  return terms;
}

std::vector<TermCheck> splitTerms(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                  const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                                  const Tolerances& tolerances) {
  std::vector<TermCheck> terms{{"ambient"}, {"diffuse"}, {"specular"}};
  const std::optional<IsolatedTerms> isolated = isolateTerms(scene, scenarios, student, correct);
  if (!isolated) return terms;
  const auto judge = [&](TermCheck& term, const IsolatedTerms::Term& outputs) {
    term.shareWithin = shareAgreeing(outputs.student, outputs.reference, tolerances.colour, term.term != "specular");
    term.verdict = term.shareWithin >= tolerances.vertexShare ? TermVerdict::Right : TermVerdict::Wrong;
  };
  judge(terms[0], isolated->ambient);
  judge(terms[1], isolated->diffuse);
  if (correct.model != model::LightingModel::Lambert) judge(terms[2], isolated->specular);
  return terms;
}

}  // namespace grader::diagnose
