#pragma once
/// The CPU reference model: the lab's Lambert and Phong equations, per vertex, in eye space (SCO), in
/// double precision, with every catalogue fault (faults.h) as a switch. With no fault it mirrors
/// reference/phong.vert line for line:
///   N = normalize(inverse(transpose(mat3(view*TG))) * normal)   vertexSCO = view*TG*vec4(vertex,1)
///   focusSCO = view*vec4(posFocus,1) for a world light, posFocus for an eye light
///   L = normalize(focusSCO - vertexSCO)   R = reflect(-L, N)   V = normalize(-vertexSCO)
///   colour = llumAmbient*matamb + [dot(L,N) > 0] colFocus*matdiff*dot(L,N)
///          + [dot(N,L) >= 0 and dot(R,V) >= 0 and matshin != 0] matspec*colFocus*dot(R,V)^matshin
///   gl_Position = proj*view*TG*vec4(vertex,1)
/// Values that overflow a float become infinite, as they do in the student's float shader (so that an
/// unnormalised L raised to a high shininess gives the same inf, and 0 * inf the same NaN).

#include <glm/glm.hpp>
#include <optional>

#include "grader/core/scenario.h"
#include "grader/core/vertex_outputs.h"
#include "grader/model/faults.h"
#include "grader/scene/harness_scene.h"

namespace grader::model {

/// Lambert: ambient + diffuse. Phong: + specular with R = reflect(-L, N) and dot(R, V). Blinn-Phong: + specular
/// with the half vector, dot(N, normalize(L + V)).
enum class LightingModel { Lambert, Phong, BlinnPhong };

const char* lightingModelName(LightingModel model);

/// Light values a submission holds as constants in its shader (`vec3 llumAmbient = vec3(0.2);`): the
/// harness cannot drive them, so the reference uses them instead of the scenario's.
struct LightConstants {
  std::optional<glm::dvec3> position;  ///< in the rubric's light space
  std::optional<glm::dvec3> colour;
  std::optional<glm::dvec3> ambient;
  /// The shader takes the light colour (the ambient light) as one float: the harness sends the grey of the
  /// scenario's colour (its mean), and the reference sees that grey, since no program can send such a shader
  /// a coloured light.
  bool greyColour = false;
  bool greyAmbient = false;
};

/// The grey a float colour uniform gets for `colour`: the mean of its components.
glm::dvec3 greyOf(const glm::dvec3& colour);

struct ReferenceSettings {
  LightingModel model = LightingModel::Phong;
  LightSpace lightSpace = LightSpace::World;
  LightConstants constants;
  FaultSet faults;          ///< none: the correct reference
  Light rubricLight;        ///< the rubric's light: what LightColourIgnored / AmbientLightIgnored keep
  /// The lighting is asked per fragment (the fragment path): the faults of what is computed in which stage
  /// apply (faultInfo(f).point == MutationPoint::Stage, and the interpolated vectors).
  bool perFragment = false;
  /// On the fragment path, the vertex shader normalises N too (`normalSCO = normalize(NormalMatrix * normal)`)
  /// and the fragment shader normalises the interpolated one again: as correct as leaving the first normalize()
  /// out, and a little different between the vertices under a non-uniform scale. A variant of the correct
  /// reference (correctVariants()), not a fault.
  bool normalNormalisedPerVertex = false;
  /// The one material of every object under FaultId::MaterialsConstant: the fault matcher estimates it from the
  /// student's outputs (diagnose/constant_material.h); this default is what a simulated student uses.
  Material constantMaterial{{0.2, 0.2, 0.2}, {0.8, 0.6, 0.4}, {0.9, 0.9, 0.9}, 40.0};
};

/// The references a correct shader may match under `settings`: `settings` itself and, on the fragment path, the
/// same with the normal normalised per vertex as well.
std::vector<ReferenceSettings> correctVariants(const ReferenceSettings& settings);

/// The light the reference sees in `scenario`: the scenario's, with the shader's constants in their place.
Light effectiveLight(const Scenario& scenario, const LightConstants& constants);

/// One vertex's colour split by term (unclamped), and its clip-space position.
struct ShadedVertex {
  glm::dvec3 ambient{0.0};
  glm::dvec3 diffuse{0.0};
  glm::dvec3 specular{0.0};
  glm::dvec4 clipPosition{0.0};
  /// The cosine between N and L as the model computed them. Where it is about 0 a float shader may land on either
  /// side of a condition on dot(N, L), so the fault matcher does not hold a disagreement there against a model.
  double cosNL = 0.0;  ///< NaN when N or L has no direction

  glm::dvec3 colour() const { return ambient + diffuse + specular; }
};

/// Everything the shading of one object's vertices in one scenario needs, computed once: the matrices
/// (with the faults' variants applied) and the light in eye space.
class ObjectShader {
 public:
  ObjectShader(const ObjectPose& object, const Scenario& scenario, const ReferenceSettings& settings);

  /// Shades one vertex (object-space position and normal).
  ShadedVertex shade(glm::dvec3 position, glm::dvec3 normal) const;
  /// Shades point v of `mesh`: a vertex, or for a mesh of fragment samples (Mesh::interpolated) the fragment a
  /// per-fragment shader computes there, with the faults of what its vertex shader computed instead.
  ShadedVertex shade(const scene::Mesh& mesh, std::size_t v) const;

 private:
  /// What the lighting is computed from at one point, every fault of the geometry applied: gl_Position, N, L
  /// and V in the space the point is lit in.
  struct Surface {
    glm::dvec4 clipPosition{0.0};
    glm::dvec3 n{0.0}, l{0.0}, v{0.0};
  };
  Surface surface(glm::dvec3 position, glm::dvec3 normal) const;
  ShadedVertex light(const Surface& at) const;

  bool perFragmentFault_ = false;  ///< a fault of what the vertex stage computes for the fragment stage is on
  const Material& material_;
  const ReferenceSettings& settings_;
  glm::dmat4 positionMatrix_;  ///< object -> clip, for gl_Position
  glm::dmat4 lightingMatrix_;  ///< object -> the space the vertex is lit in (eye space when correct)
  double vertexW_ = 1.0;
  glm::dmat3 normalMatrix_;
  glm::dvec3 lightEye_;
  /// Each term's light times its material, with the faults at their points applied (the same for every vertex
  /// of the object): ambient = ambientTerm_, diffuse = diffuseColour_ * N.L, specular = specularColour_ * shine.
  glm::dvec3 ambientTerm_;
  glm::dvec3 diffuseColour_;
  glm::dvec3 specularColour_;
};

/// Shades one vertex of an object with pose `object` (a convenience for tests; loops use ObjectShader).
ShadedVertex shadeVertex(glm::dvec3 position, glm::dvec3 normal, const ObjectPose& object,
                         const Scenario& scenario, const ReferenceSettings& settings);

/// Every vertex of the scene in one scenario, split by term (VertexOutputs order).
std::vector<ShadedVertex> shadeScenario(const scene::HarnessScene& scene, const Scenario& scenario,
                                        const ReferenceSettings& settings);

/// The model's outputs for every vertex of the scene in one scenario (VertexOutputs order).
VertexOutputs evaluateScenario(const scene::HarnessScene& scene, const Scenario& scenario,
                               const ReferenceSettings& settings);

/// The outputs a GL would capture from a shader that is this model (faults included): every scenario, each
/// value rounded to float as a shader computes it. What fault matching and power analysis hand over as a
/// simulated student.
std::vector<VertexOutputs> simulateShader(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                          const ReferenceSettings& settings);

}  // namespace grader::model
