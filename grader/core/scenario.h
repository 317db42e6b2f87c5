#pragma once
/// One configuration of the harness scene: camera, projection, light and the pose and material of each
/// object. Everything is resolved: a scenario holds the exact values the harness feeds the shader.
/// Spaces: "world" is the lab's SCA (application space); "eye" is SCO (observer space).

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

/// Per-vertex material, as the lab's attributes matamb, matdiff, matspec, matshin.
struct Material {
  glm::dvec3 ambient{0.0};   ///< ka
  glm::dvec3 diffuse{0.0};   ///< kd
  glm::dvec3 specular{0.0};  ///< ks
  double shininess = 0.0;    ///< n, the lab's 0..128
};

/// One harness object in one scenario: its model matrix (the lab's TG, object -> world) and material.
struct ObjectPose {
  glm::dmat4 model{1.0};
  Material material;
};

/// Where the light position is given. World: a scene light the shader must bring to eye space with view.
/// Eye: a camera light given directly in eye space.
enum class LightSpace { World, Eye };

const char* lightSpaceName(LightSpace space);

struct Light {
  glm::dvec3 position{0.0};  ///< in the rubric's LightSpace
  glm::dvec3 colour{0.0};    ///< the lab's colFocus, linear [0,1] per channel
  glm::dvec3 ambient{0.0};   ///< the lab's llumAmbient
};

/// A value the harness gives one of the shader's own uniforms in a scenario, by its name (an exam's toggle, such
/// as `llumGroga = true`): numbers as the rubric writes them (true = 1).
struct UniformOverride {
  std::string name;
  std::vector<double> value;
};

struct Scenario {
  std::string id;           ///< stable, kebab-case: "camera-orbit-60"
  std::string description;  ///< one line for reports: "camera orbited 60 degrees around the scene"
  std::vector<std::string> tags;  ///< groups criteria select by: "camera", "light", "model", "lambert", ...
  glm::dmat4 view{1.0};           ///< world -> eye
  glm::dmat4 projection{1.0};     ///< eye -> clip
  Light light;
  std::vector<ObjectPose> objects;  ///< one per harness object, in scene order
  /// When set: index of a scenario whose ambient+diffuse colours must equal this one's at every vertex
  /// (only the camera differs and the light is a scene light). Used by the "light follows the scene" check.
  std::optional<std::size_t> cameraInvariantTo;
  /// Values of the shader's own uniforms in this scenario, over the rubric's [interface.uniforms].
  std::vector<UniformOverride> uniforms;

  bool hasTag(const std::string& tag) const;
};

/// The index of the scenario with `id`, or nullopt.
std::optional<std::size_t> findScenario(const std::vector<Scenario>& scenarios, std::string_view id);

}  // namespace grader
