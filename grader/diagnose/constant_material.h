#pragma once
/// A shader whose colours ignore the objects' materials (FaultId::MaterialsConstant: the material attributes
/// never reach the lighting, as when the fragment shader uses constants instead of the materials the vertex
/// shader should pass on) lights every object with one material of its own. This finds that material from the
/// outputs: for a shininess n the colour is linear in the ambient, diffuse and specular materials, so they
/// are fitted by least squares per channel, and n by a search over the lab's range. The fault matcher then
/// tries the fault with it; whether it explains the shader is the matcher's verdict, not this fit's.

#include <optional>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/vertex_outputs.h"
#include "grader/model/lighting_model.h"
#include "grader/scene/harness_scene.h"

namespace grader::diagnose {

/// The one material that best explains `student` (outputs per scenario of `scene`) under `correct`, or none
/// when no single material comes close (the residual's RMS over 0.05), an output is not finite, or what fits
/// is no material (a negative part, no diffuse colour: a black or flat colour).
std::optional<Material> estimateConstantMaterial(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                                 const std::vector<VertexOutputs>& student,
                                                 const model::ReferenceSettings& correct);

}  // namespace grader::diagnose
