// Power of the default scenarios over the fault catalogue: for every single fault and every pair, the model's
// outputs with those faults are handed to the fault matcher as a student's, and the diagnosis is compared
// with the truth. Prints how many are recognised exactly, how many the scenarios cannot tell apart from
// another set, and how many are explained by a smaller set (a pair that acts as one fault), with the search's
// median cost. Usage: fault_power [builtin rubric id]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "grader/diagnose/fault_matching.h"
#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

int main(int argc, char** argv) {
  using namespace grader;
  const std::string id = argc > 1 ? argv[1] : std::string(rubric::kDefaultRubricId);
  const rubric::Rubric rubric = *rubric::builtInRubric(id);
  const scene::HarnessScene scene = scene::makeHarnessScene();
  const std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  const model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
  const std::vector<model::FaultId> faults = diagnose::applicableFaults(correct);

  struct Tally {
    std::size_t total = 0, exact = 0, ambiguous = 0, smaller = 0, wrong = 0;
  } singles, pairs;
  std::vector<double> seconds;
  std::vector<std::string> ambiguousPairs;
  const auto evaluate = [&](const model::FaultSet& truth, Tally& tally) {
    model::ReferenceSettings settings = correct;
    settings.faults = truth;
    std::vector<VertexOutputs> student;
    for (const Scenario& s : scenarios) {
      VertexOutputs o = model::evaluateScenario(scene, s, settings);
      for (glm::dvec3& c : o.colour) c = glm::dvec3(glm::vec3(c));  // a GL's float precision
      for (glm::dvec4& p : o.clipPosition) p = glm::dvec4(glm::vec4(p));
      student.push_back(std::move(o));
    }
    const auto start = std::chrono::steady_clock::now();
    const diagnose::Diagnosis d = diagnose::matchFaults(scene, scenarios, student, correct, rubric.tolerances);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    model::FaultSet found;
    std::size_t alternatives = 1;
    for (const diagnose::OutputDiagnosis* o : {&d.colour, &d.position}) {
      if (!o->explained()) {
        ++tally.total;
        ++tally.wrong;
        return;
      }
      for (model::FaultId f : o->matches.front().faults.list()) found.add(f);
      alternatives *= o->matches.size();
    }
    ++tally.total;
    const bool containsTruth = [&] {
      for (const diagnose::OutputDiagnosis* o : {&d.colour, &d.position})
        for (const diagnose::FaultMatch& m : o->matches) {
          bool all = true;
          for (model::FaultId f : m.faults.list()) all = all && truth.has(f);
          if (all && !m.faults.empty()) return true;
        }
      return false;
    }();
    if (found == truth && alternatives == 1) {
      ++tally.exact;
    } else if (found.size() < truth.size()) {
      ++tally.smaller;
    } else if (alternatives > 1 && (found == truth || containsTruth)) {
      ++tally.ambiguous;
      if (&tally == &pairs) {
        std::string name;
        for (model::FaultId f : truth.list()) name += (name.empty() ? "" : "+") + std::string(model::faultKey(f));
        ambiguousPairs.push_back(name);
      }
    } else {
      ++tally.wrong;
    }
  };
  for (model::FaultId f : faults) evaluate({f}, singles);
  for (std::size_t a = 0; a < faults.size(); ++a)
    for (std::size_t b = a + 1; b < faults.size(); ++b) evaluate({faults[a], faults[b]}, pairs);

  std::sort(seconds.begin(), seconds.end());
  std::printf("fault_power (%s): %zu applicable faults, %zu scenarios\n", id.c_str(), faults.size(), scenarios.size());
  for (const auto& [name, t] : {std::pair{"singles", singles}, std::pair{"pairs", pairs}}) {
    std::printf("  %-8s %4zu: %4zu recognised exactly, %3zu indistinguishable from another set, %3zu explained by "
                "fewer faults, %3zu misdiagnosed\n",
                name, t.total, t.exact, t.ambiguous, t.smaller, t.wrong);
  }
  std::printf("  search: median %.2f ms, max %.2f ms per diagnosis\n", seconds[seconds.size() / 2] * 1e3,
              seconds.back() * 1e3);
  for (std::size_t i = 0; i < ambiguousPairs.size() && i < 12; ++i) std::printf("    ambiguous: %s\n", ambiguousPairs[i].c_str());
  return 0;
}
