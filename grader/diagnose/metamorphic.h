#pragma once
/// Metamorphic checks: relations between the student's own outputs in related scenarios, which hold for
/// any correct shader whatever its style. They explain deviations no catalogue fault names, in sentences a
/// student understands. Each needs particular scenarios of the default set; a check whose scenarios are
/// missing, or whose light value the harness cannot drive (a constant in the shader), is not applicable.

#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/tolerances.h"
#include "grader/core/vertex_outputs.h"
#include "grader/model/lighting_model.h"
#include "grader/scene/harness_scene.h"

namespace grader::diagnose {

struct MetamorphicCheck {
  std::string id;          ///< "scene-light-ignores-camera", "black-light-leaves-ambient", ...
  std::string relation;    ///< what must hold, for reports: "moving only the camera leaves ambient + diffuse unchanged"
  bool applicable = true;
  bool holds = true;
  std::string scenario;    ///< where it fails worst
  std::string explanation; ///< when it fails: the sentence for the student
};

/// Runs every check on the student's outputs (one per scenario). `correct` is the reference for this
/// submission (for the ambient term, and to know which light values the harness drives).
std::vector<MetamorphicCheck> metamorphicChecks(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                                const std::vector<VertexOutputs>& student,
                                                const model::ReferenceSettings& correct, const Tolerances& tolerances);

}  // namespace grader::diagnose
