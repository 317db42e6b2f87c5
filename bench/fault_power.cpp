// Power of the default scenarios over the fault catalogue (score::analysePower): every single fault and every
// pair is switched on in the model and handed to the fault matcher as a student's outputs. Prints how many are
// recognised exactly, how many the scenarios cannot tell apart from another set, and how many are explained by
// a smaller set (a pair that acts as one fault), with the search's median and worst cost.
// Usage: fault_power [built-in rubric id]

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"
#include "grader/score/power.h"

int main(int argc, char** argv) {
  using namespace grader;
  const std::string id = argc > 1 ? argv[1] : std::string(rubric::kDefaultRubricId);
  Result<rubric::Rubric> rubric = rubric::builtInRubric(id);
  if (!rubric) {
    std::fprintf(stderr, "%s\n", formatDiagnostic(rubric.diagnostics().front()).c_str());
    return 1;
  }
  const scene::HarnessScene scene = scene::makeHarnessScene();
  const std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric->light, rubric->lightSpace);
  const score::PowerAnalysis analysis = score::analysePower(*rubric, scene, scenarios, /*includePairs=*/true);

  std::vector<double> seconds;
  std::printf("fault_power (%s): %zu applicable faults, %zu scenarios\n", id.c_str(), analysis.singles.size(),
              scenarios.size());
  for (const auto& [name, cases] : {std::pair{"singles", &analysis.singles}, std::pair{"pairs", &analysis.pairs}}) {
    std::size_t exact = 0, ambiguous = 0, smaller = 0, undetected = 0, other = 0;
    for (const score::FaultPower& p : *cases) {
      seconds.push_back(p.searchSeconds);
      if (!p.detected) ++undetected;
      else if (p.recognised) ++exact;
      else if (p.explainedBySmaller) ++smaller;
      else if (!p.alternatives.empty()) ++ambiguous;
      else ++other;
    }
    std::printf("  %-8s %4zu: %4zu recognised exactly, %3zu indistinguishable from another set, %3zu explained by "
                "fewer faults, %3zu undetected, %3zu otherwise misdiagnosed\n",
                name, cases->size(), exact, ambiguous, smaller, undetected, other);
  }
  for (const score::FaultPower& p : analysis.pairs) {
    const bool ambiguous = p.detected && !p.recognised && !p.explainedBySmaller && !p.alternatives.empty();
    if (!ambiguous && p.detected) continue;
    std::string faults;
    for (model::FaultId f : p.faults.list()) faults += (faults.empty() ? "" : " + ") + std::string(model::faultKey(f));
    std::printf("    %s: %s\n", ambiguous ? "indistinguishable" : "cancel out", faults.c_str());
  }
  std::sort(seconds.begin(), seconds.end());
  std::printf("  search: median %.2f ms, max %.2f ms per diagnosis\n", seconds[seconds.size() / 2] * 1e3,
              seconds.back() * 1e3);
  return 0;
}
