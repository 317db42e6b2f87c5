#pragma once
/// The deterministic scenario set: the harness scene under camera, light, model, colour, shininess and
/// projection perturbations. Each perturbation is chosen to expose one kind of mistake (see the tags).
///
/// Tags (criteria in rubrics select scenarios by these):
///   base            the unperturbed scene
///   camera          only the camera differs from base (orbits, a rotation around X, a roll, a close-up)
///   light-position  the light moved (in the rubric's light space)
///   model           model transforms differ (non-uniform and isotropic scale, rotations)
///   light-colour    the light colour differs (incl. black: only ambient remains)
///   ambient         the ambient light differs
///   shininess       every material's shininess is 0 or 128
///   projection      another projection (narrow perspective, orthographic)
///   lambert         every material has matspec = 0: the output is ambient + diffuse only

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/scene/harness_scene.h"

namespace grader::scene {

/// A camera placed the way the lab's skeleton does it: looking at `target` from `distance`, turned by
/// `azimuthDegrees` around the world Y axis, `elevationDegrees` around X, and `rollDegrees` around the
/// view direction. Returns the view matrix (world -> eye).
glm::dmat4 orbitCamera(glm::dvec3 target, double distance, double azimuthDegrees, double elevationDegrees,
                       double rollDegrees = 0.0);

/// The default scenario set (30 scenarios) for `baseLight` (the rubric's light; its position is given in
/// `lightSpace`). Scenario ids are unique; scenario 0 is "base". Camera-only scenarios get
/// cameraInvariantTo only for a world-space (scene) light: a camera light moves with the camera.
std::vector<Scenario> defaultScenarios(const HarnessScene& scene, const Light& baseLight, LightSpace lightSpace);

/// A scenario a rubric adds: a copy of an existing scenario with some things changed. Unset fields keep
/// the copied scenario's values.
struct ScenarioChange {
  std::string id;
  std::string description;
  std::string from = "base";  ///< the id of the scenario to start from
  std::vector<std::string> tags;
  struct Camera {
    double azimuthDegrees = 30.0, elevationDegrees = 25.0, rollDegrees = 0.0, distance = 11.0;
  };
  std::optional<Camera> camera;
  std::optional<glm::dvec3> lightPosition, lightColour, ambient;
  std::optional<glm::dvec3> scale;  ///< every object scaled about its own centre
  std::optional<double> shininess;  ///< every material's shininess
  bool noSpecular = false;          ///< every material's matspec = 0
  std::vector<UniformOverride> uniforms;  ///< the shader's own uniforms set in this scenario (toggles)
};

/// The scenario `change` describes, from `from`. The camera orbits the harness scene's target.
Scenario changedScenario(const Scenario& from, const ScenarioChange& change);

/// The scenarios `keep` accepts, in order, with cameraInvariantTo re-pointed at the kept base (and dropped
/// when its base is not kept).
std::vector<Scenario> selectScenarios(const std::vector<Scenario>& scenarios,
                                      const std::function<bool(const Scenario&)>& keep);

}  // namespace grader::scene
