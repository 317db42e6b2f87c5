#include "grader/score/power.h"

#include <chrono>

#include "grader/compare/compare.h"
#include "grader/score/score.h"

namespace grader::score {
namespace {

FaultPower analyse(const model::FaultSet& truth, const rubric::Rubric& rubric, const scene::HarnessScene& scene,
                   const std::vector<Scenario>& scenarios, const model::ReferenceSettings& correct,
                   const std::vector<VertexOutputs>& reference) {
  model::ReferenceSettings settings = correct;
  settings.faults = truth;
  const std::vector<VertexOutputs> student = model::simulateShader(scene, scenarios, settings);
  std::vector<compare::ScenarioComparison> comparisons;
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    comparisons.push_back(compare::compareOutputs(student[s], reference[s], rubric.tolerances));

  FaultPower power;
  power.faults = truth;
  const auto start = std::chrono::steady_clock::now();
  const diagnose::Diagnosis d = diagnose::matchFaults(scene, scenarios, student, correct, rubric.tolerances);
  power.searchSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  power.detected = !d.colour.correct() || !d.position.correct();
  model::FaultSet found;
  bool unique = true, explained = true;
  for (const diagnose::OutputDiagnosis* o : {&d.colour, &d.position}) {
    if (!o->explained()) {
      explained = false;
      continue;
    }
    for (model::FaultId f : o->matches.front().faults.list()) found.add(f);
    unique = unique && !o->ambiguous();
    // Every other set that explains it as well: the truth may not come first (a fault students make more often,
    // with the same outputs, is named first).
    if (o->ambiguous())
      for (const diagnose::FaultMatch& m : o->matches)
        if (m.faults != truth) power.alternatives.push_back(m.faults);
  }
  power.recognised = explained && unique && found == truth;
  power.explainedBySmaller = explained && found.size() < truth.size();

  const std::vector<diagnose::TermCheck> terms =
      diagnose::splitTerms(scene, scenarios, student, correct, rubric.tolerances);
  const Score score = scoreRun(rubric, scene, {scenarios, student, comparisons, &d, &terms, true});
  for (const CriterionResult& c : score.criteria)
    if (!c.passed) power.failedCriteria.push_back(c.id);
  power.pointsLost = score.maxPoints - score.points;
  return power;
}

}  // namespace

PowerAnalysis analysePower(const rubric::Rubric& rubric, const scene::HarnessScene& scene,
                           const std::vector<Scenario>& scenarios, bool includePairs) {
  const model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
  std::vector<VertexOutputs> reference;
  for (const Scenario& s : scenarios) reference.push_back(model::evaluateScenario(scene, s, correct));
  const std::vector<model::FaultId> faults = diagnose::applicableFaults(correct);

  PowerAnalysis analysis;
  for (model::FaultId f : faults) analysis.singles.push_back(analyse({f}, rubric, scene, scenarios, correct, reference));
  // Tried by the matcher with a material fitted to the outputs, alone (simulated with the model's default one).
  analysis.singles.push_back(analyse({model::FaultId::MaterialsConstant}, rubric, scene, scenarios, correct, reference));
  if (includePairs) {
    for (std::size_t a = 0; a < faults.size(); ++a)
      for (std::size_t b = a + 1; b < faults.size(); ++b) {
        // One point of the equation holds one variant: such a pair is no shader.
        if (model::faultInfo(faults[a]).point == model::faultInfo(faults[b]).point) continue;
        analysis.pairs.push_back(analyse({faults[a], faults[b]}, rubric, scene, scenarios, correct, reference));
      }
  }
  return analysis;
}

}  // namespace grader::score
