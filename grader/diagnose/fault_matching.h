#pragma once
/// Fault matching: the smallest set of catalogue faults (none, one or two) whose model predictions explain
/// the student's per-vertex outputs in every scenario, within the rubric's tolerances. Colour faults and
/// gl_Position faults change disjoint outputs, so they are matched separately and the diagnosis is the union.
///
/// The search tries every applicable single fault and every pair. It stays cheap because a candidate that
/// does not explain the student usually fails within a few vertices: vertices are visited in an order that
/// strides across all objects, and a scenario is abandoned as soon as more vertices disagree than the
/// tolerance's share allows.

#include <functional>
#include <optional>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/tolerances.h"
#include "grader/core/vertex_outputs.h"
#include "grader/diagnose/localise.h"
#include "grader/model/faults.h"
#include "grader/model/lighting_model.h"
#include "grader/scene/harness_scene.h"

namespace grader::diagnose {

/// One fault set that explains the student's outputs.
struct FaultMatch {
  model::FaultSet faults;
  double residual = 0.0;  ///< the largest per-vertex error left (clamped colour, or relative position)
};

/// The outcome for one kind of output (colour or gl_Position).
struct OutputDiagnosis {
  /// Every smallest fault set that explains the outputs in every scenario, best residual first. Empty when
  /// nothing of up to maxFaults faults explains them. Holds one empty set when the outputs are correct.
  std::vector<FaultMatch> matches;
  bool explained() const { return !matches.empty(); }
  bool correct() const { return explained() && matches.front().faults.empty(); }
  /// Several fault sets explain the outputs equally: the scenarios cannot tell them apart.
  bool ambiguous() const { return matches.size() > 1; }
  /// Colour only, when nothing explains it: which term is wrong and how (localise.h).
  std::optional<Localisation> localisation;
};

struct Diagnosis {
  OutputDiagnosis colour;
  OutputDiagnosis position;
  /// When the colour is explained with FaultId::MaterialsConstant: the material the shader uses for every object,
  /// as fitted to its outputs.
  std::optional<Material> constantMaterial;
  std::size_t candidatesTried = 0;  ///< fault sets evaluated (for benchmarks and reports)
};

struct MatchOptions {
  std::size_t maxFaults = 2;
  /// The correct model's outputs per scenario (model::evaluateScenario with `correct`), when the caller has
  /// them already: the empty fault set is then looked up instead of shaded again. Not owned; may be null.
  const std::vector<VertexOutputs>* reference = nullptr;
};

/// Among the explanations that fit as well as the best (faults with the same outputs, such as V reversed and
/// reflect(L, N)), those whose every fault the source shows (`pointed`: a line was found for it) come first.
void preferEvidence(OutputDiagnosis& diagnosis, const std::function<bool(model::FaultId)>& pointed);

/// The faults worth trying under `settings`: those that change something for this rubric (no specular
/// faults for a Lambert rubric, no "light not in eye space" for a light given in eye space, no "light
/// colour ignored" when the shader holds the colour as a constant).
std::vector<model::FaultId> applicableFaults(const model::ReferenceSettings& settings);

/// Matches the student's outputs (one VertexOutputs per scenario) against the model under `correct`
/// (the rubric's reference for this submission) with every candidate fault set switched on. When nothing
/// explains the colours, the faults are tried again with one constant material for every object, fitted to the
/// outputs (constant_material.h).
Diagnosis matchFaults(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                      const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                      const Tolerances& tolerances, const MatchOptions& options = {});

}  // namespace grader::diagnose
