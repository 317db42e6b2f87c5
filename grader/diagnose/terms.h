#pragma once
/// The per-term split: whether the student's ambient, diffuse and specular terms are each right, read
/// from scenarios that isolate them in the base configuration (same camera, light and models):
///   ambient  = out(light-colour-black)                     (a black light leaves the ambient term only)
///   diffuse  = out(lambert-base) - out(light-colour-black) (matspec 0 leaves ambient + diffuse)
///   specular = out(base) - out(lambert-base)
/// each against the same difference of the reference, on raw (unclamped) colours.

#include <optional>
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

/// Each term's raw outputs, the student's and the reference's, isolated by the scenarios above (VertexOutputs
/// order). `specular` is empty for a Lambert rubric.
struct IsolatedTerms {
  struct Term {
    std::vector<glm::dvec3> student;
    std::vector<glm::dvec3> reference;
  };
  Term ambient, diffuse, specular;
};

/// nullopt when the scenarios that isolate the terms are missing or the shader holds the light colour as a
/// constant (a black light cannot be sent to it).
std::optional<IsolatedTerms> isolateTerms(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                          const std::vector<VertexOutputs>& student,
                                          const model::ReferenceSettings& correct);

/// The three terms, in that order. A term is NotChecked when its scenarios are missing, when the harness
/// cannot drive the light colour (a constant in the shader), or (specular) for a Lambert rubric.
std::vector<TermCheck> splitTerms(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                  const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                                  const Tolerances& tolerances);

}  // namespace grader::diagnose
