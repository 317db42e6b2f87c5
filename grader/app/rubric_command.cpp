#include "grader/app/rubric_command.h"

#include <fmt/format.h>

#include <iostream>
#include <map>

#include "grader/app/common.h"
#include "grader/app/exit_codes.h"
#include "grader/scene/scenarios.h"
#include "grader/score/power.h"

namespace grader::app {
namespace {

std::string vec3Text(const glm::dvec3& v) { return fmt::format("({:g}, {:g}, {:g})", v.x, v.y, v.z); }

std::string faultsText(const model::FaultSet& faults) {
  std::string out;
  for (model::FaultId f : faults.list()) out += (out.empty() ? "" : " + ") + std::string(model::faultKey(f));
  return out;
}

std::string describe(const rubric::Rubric& r, const std::vector<Scenario>& scenarios) {
  std::string out = fmt::format("rubric: {} [{}] from {}\n", r.title, r.id, r.origin);
  out += fmt::format("model: {}; feedback language: {}; total: {:g} points\n", model::lightingModelName(r.lightingModel),
                     r.language, r.totalPoints);
  out += fmt::format("light: {} at {}, colour {}, ambient {}\n",
                     r.lightSpace == LightSpace::World ? "a scene light in world space (SCA)"
                                                       : "a camera light in eye space (SCO)",
                     vec3Text(r.light.position), vec3Text(r.light.colour), vec3Text(r.light.ambient));
  std::string globs;
  for (const std::string& g : r.vertexShaderGlobs) globs += (globs.empty() ? "" : ", ") + g;
  out += "vertex shader: " + globs + "\n\nroles (the names a shader may give them):\n";
  for (const rubric::RoleSpec& spec : r.roles) {
    std::string names;
    for (const std::string& n : spec.names) names += (names.empty() ? "" : ", ") + n;
    out += fmt::format("  {:<20} {:<9} {}\n", rubric::roleKey(spec.role), spec.required ? "required" : "optional",
                       names);
  }
  std::map<std::string, int> tags;
  for (const Scenario& s : scenarios)
    for (const std::string& t : s.tags) ++tags[t];
  std::string tagText;
  for (const auto& [tag, count] : tags) tagText += (tagText.empty() ? "" : ", ") + fmt::format("{} {}", tag, count);
  out += fmt::format("\nscenarios: {} ({} set): {}\n\ncriteria:\n", scenarios.size(), r.scenarioSet, tagText);
  double sum = 0.0;
  for (const rubric::Criterion& c : r.criteria) {
    std::size_t selected = 0;
    for (const Scenario& s : scenarios) {
      if (c.check == rubric::CriterionCheck::CameraInvariance ? s.cameraInvariantTo.has_value() : score::selects(c, s))
        ++selected;
    }
    const std::string where = c.check == rubric::CriterionCheck::Compiles ? "" : fmt::format(", {} scenarios", selected);
    out += fmt::format("  {:<18} {:>5g}  {} ({}{}{})\n", c.id, c.points, c.title, rubric::criterionCheckName(c.check),
                       where, c.credit == rubric::Credit::Proportional ? ", proportional" : "");
    sum += c.points;
  }
  out += fmt::format("  {:<18} {:>5g}  (assignment.total = {:g})\n", "sum", sum, r.totalPoints);
  return out;
}

std::string powerTable(const score::PowerAnalysis& analysis) {
  std::string out =
      "\npower analysis: each fault of the error model switched on in the reference model and graded as a student's\n";
  out += fmt::format("  {:<36} {:<9} {:<7} {}\n", "fault", "detected", "named", "costs");
  std::size_t undetected = 0, unnamed = 0, twins = 0;
  for (const score::FaultPower& p : analysis.singles) {
    std::string costs;
    for (const std::string& c : p.failedCriteria) costs += (costs.empty() ? "" : ", ") + c;
    costs = costs.empty() ? "nothing" : costs + fmt::format(" (-{:g})", p.pointsLost);
    std::string named = p.recognised ? "yes" : "no";
    if (!p.alternatives.empty()) named = "ambiguous";
    out += fmt::format("  {:<36} {:<9} {:<7} {}\n", faultsText(p.faults), p.detected ? "yes" : "NO", named, costs);
    undetected += p.detected ? 0 : 1;
    unnamed += p.recognised ? 0 : 1;
    twins += !p.recognised && !p.alternatives.empty() ? 1 : 0;
    for (const model::FaultSet& alternative : p.alternatives)
      out += fmt::format("      cannot be told apart from: {}\n", faultsText(alternative));
  }
  out += fmt::format("  {} of {} faults detected, {} named exactly, {} named together with a fault that gives the same "
                     "outputs\n",
                     analysis.singles.size() - undetected, analysis.singles.size(), analysis.singles.size() - unnamed,
                     twins);
  if (!analysis.pairs.empty()) {
    std::size_t exact = 0, smaller = 0, ambiguous = 0, hidden = 0;
    std::string ambiguousList;
    for (const score::FaultPower& p : analysis.pairs) {
      if (!p.detected) ++hidden;
      else if (p.recognised) ++exact;
      else if (p.explainedBySmaller) ++smaller;
      else if (!p.alternatives.empty()) {
        ++ambiguous;
        ambiguousList += "      " + faultsText(p.faults) + "\n";
      }
    }
    out += fmt::format("  pairs: {} of {} named exactly, {} act as one of their faults, {} cannot be told apart, "
                       "{} cancel out\n",
                       exact, analysis.pairs.size(), smaller, ambiguous, hidden);
    out += ambiguousList;
  }
  return out;
}

}  // namespace

CLI::App* addRubricCommand(CLI::App& app, RubricCheckOptions& options) {
  CLI::App* rubric = app.add_subcommand("rubric", "Work with rubric files");
  rubric->require_subcommand(1);
  CLI::App* check = rubric->add_subcommand("check", "Validate a rubric and show what it grades and what it catches");
  check->add_option("file", options.rubric, "the rubric TOML file, or builtin:ID")->required();
  check->add_flag("--pairs", options.pairs, "also analyse every pair of faults (a few seconds)");
  return check;
}

int runRubricCheck(const RubricCheckOptions& options) {
  Result<rubric::Rubric> rubric = chooseRubric({options.rubric, std::nullopt, std::nullopt});
  if (!rubric) {
    printDiagnostics(std::cerr, rubric.diagnostics());
    return toInt(ExitCode::UsageError);
  }
  const scene::HarnessScene harness = scene::makeHarnessScene();
  const std::vector<Scenario> scenarios = rubric::rubricScenarios(*rubric, harness);
  const scene::HarnessScene scene = rubric::gradingScene(*rubric, harness);
  if (scenarios.empty()) {
    std::cerr << rubric->origin << ": error: the rubric's [scenarios] leave no scenario to grade with\n";
    return toInt(ExitCode::UsageError);
  }
  std::cout << describe(*rubric, scenarios);
  std::cout << powerTable(score::analysePower(*rubric, scene, scenarios, options.pairs));
  return toInt(ExitCode::Passed);
}

}  // namespace grader::app
