#pragma once
/// The score stage: the rubric's criteria turn per-scenario comparisons into points.

#include <optional>
#include <string>
#include <vector>

#include "grader/compare/compare.h"
#include "grader/diagnose/fault_matching.h"
#include "grader/diagnose/terms.h"
#include "grader/core/scenario.h"
#include "grader/core/vertex_outputs.h"
#include "grader/rubric/rubric.h"
#include "grader/scene/harness_scene.h"

namespace grader::score {

/// The scenario where a criterion fails worst, for a student to look at.
struct WorstCase {
  std::string scenarioId;
  std::string scenarioDescription;
  std::string object;     ///< harness object holding the worst vertex ("ellipsoid")
  double error = 0.0;     ///< the comparison's max error there (colour: [0,1]; position: relative)
  double shareWithin = 0.0;
  std::size_t nonFiniteVertices = 0;  ///< vertices where the student's output is NaN or infinite there
  std::size_t vertices = 0;           ///< vertices of the scenario
};

struct CriterionResult {
  std::string id;
  std::string title;
  rubric::CriterionCheck check = rubric::CriterionCheck::Compiles;
  double points = 0.0;
  double maxPoints = 0.0;
  bool passed = false;
  std::size_t scenariosMatched = 0;
  std::size_t scenariosChecked = 0;
  std::optional<WorstCase> worst;  ///< set when a scenario failed
  std::string explanation;         ///< one sentence for the student
  /// The rubric's deductions that gave this criterion its points ("-1: l-not-normalised"), when they did.
  std::vector<std::pair<model::FaultId, double>> deductions;
};

struct Score {
  std::vector<CriterionResult> criteria;
  double points = 0.0;
  double maxPoints = 0.0;
  bool passedAll() const;
};

/// What the student's shader produced, beside the reference, for every scenario, and what the diagnose
/// stage made of it.
struct Evidence {
  const std::vector<Scenario>& scenarios;
  const std::vector<VertexOutputs>& student;
  const std::vector<compare::ScenarioComparison>& comparisons;  ///< student vs reference, per scenario
  const diagnose::Diagnosis* diagnosis = nullptr;               ///< for fault-absent criteria and deductions
  const std::vector<diagnose::TermCheck>* terms = nullptr;      ///< for term criteria
  bool lightFromUniforms = true;  ///< the light position and colour are uniforms (not constants in the shader)
};

/// True when `scenario` is selected by `criterion`'s tags.
bool selects(const rubric::Criterion& criterion, const Scenario& scenario);

/// Scores a shader that compiled, bound and ran in every scenario.
Score scoreRun(const rubric::Rubric& rubric, const scene::HarnessScene& scene, const Evidence& evidence);

/// How far a shader that could not be run got.
enum class Reached { Nothing, Compiled };

/// Scores a shader that could not be run (it did not compile, bind, or finish): every criterion gets 0
/// with `reason` as its explanation, except `compiles` when the shader compiled (it lacked an interface).
Score scoreNotRun(const rubric::Rubric& rubric, const std::string& reason, Reached reached = Reached::Nothing);

}  // namespace grader::score
