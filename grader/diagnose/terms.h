#pragma once
/// The per-term split: whether the student's ambient, diffuse and specular terms are each right, read
/// from scenarios that isolate them in the base configuration (same camera, light and models):
///   ambient  = out(light-colour-black)                     (a black light leaves the ambient term only)
///   diffuse  = out(lambert-base) - out(light-colour-black) (matspec 0 leaves ambient + diffuse)
///   specular = out(base) - out(lambert-base)
/// each against the same difference of the reference, on raw (unclamped) colours.

#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/tolerances.h"
#include "grader/core/vertex_outputs.h"
#include "grader/model/lighting_model.h"
#include "grader/scene/harness_scene.h"

namespace grader::diagnose {

enum class TermVerdict { Right, Wrong, NotChecked };
const char* termVerdictName(TermVerdict verdict);

struct TermCheck {
  std::string term;  ///< "ambient", "diffuse", "specular"
  TermVerdict verdict = TermVerdict::NotChecked;
  double shareWithin = 0.0;  ///< of the vertices
};

/// The three terms, in that order. A term is NotChecked when its scenarios are missing, when the harness
/// cannot drive the light colour (a constant in the shader), or (specular) for a Lambert rubric.
std::vector<TermCheck> splitTerms(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                  const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                                  const Tolerances& tolerances);

}  // namespace grader::diagnose
