#pragma once
/// The CPU reference model: the lab's Lambert and Phong equations, per vertex, in eye space (SCO), in
/// double precision. It mirrors reference/phong.vert line for line:
///   N = normalize(inverse(transpose(mat3(view*TG))) * normal)   vertexSCO = view*TG*vec4(vertex,1)
///   focusSCO = view*vec4(posFocus,1) for a world light, posFocus for an eye light
///   L = normalize(focusSCO - vertexSCO)   R = reflect(-L, N)   V = normalize(-vertexSCO)
///   colour = llumAmbient*matamb + [dot(L,N) > 0] colFocus*matdiff*dot(L,N)
///          + [dot(N,L) >= 0 and dot(R,V) >= 0 and matshin != 0] matspec*colFocus*dot(R,V)^matshin
///   gl_Position = proj*view*TG*vec4(vertex,1)

#include <glm/glm.hpp>
#include <optional>

#include "grader/core/scenario.h"
#include "grader/core/vertex_outputs.h"
#include "grader/scene/harness_scene.h"

namespace grader::model {

enum class LightingModel { Lambert, Phong };

const char* lightingModelName(LightingModel model);

/// Light values a submission holds as constants in its shader (`vec3 llumAmbient = vec3(0.2);`): the
/// harness cannot drive them, so the reference uses them instead of the scenario's.
struct LightConstants {
  std::optional<glm::dvec3> position;  ///< in the rubric's light space
  std::optional<glm::dvec3> colour;
  std::optional<glm::dvec3> ambient;
};

struct ReferenceSettings {
  LightingModel model = LightingModel::Phong;
  LightSpace lightSpace = LightSpace::World;
  LightConstants constants;
};

/// The light the reference sees in `scenario`: the scenario's, with the shader's constants in their place.
Light effectiveLight(const Scenario& scenario, const LightConstants& constants);

/// One vertex's colour split by term (unclamped), and its clip-space position.
struct ShadedVertex {
  glm::dvec3 ambient{0.0};
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
  glm::dvec4 clipPosition{0.0};

  glm::dvec3 colour() const { return ambient + diffuse + specular; }
};

/// Shades one vertex (object-space position and normal) of an object with pose `object`.
ShadedVertex shadeVertex(glm::dvec3 position, glm::dvec3 normal, const ObjectPose& object,
                         const Scenario& scenario, const Light& light, const ReferenceSettings& settings);

/// The reference outputs for every vertex of the scene in one scenario (VertexOutputs order).
VertexOutputs evaluateScenario(const scene::HarnessScene& scene, const Scenario& scenario,
                               const ReferenceSettings& settings);

}  // namespace grader::model
