#include "grader/scene/scenarios.h"

#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

namespace grader::scene {
namespace {

constexpr glm::dvec3 kTarget{0.0, 1.0, 0.0};
constexpr double kDistance = 11.0;
constexpr double kAzimuth = 30.0;
constexpr double kElevation = 25.0;

glm::dmat4 defaultProjection() { return glm::perspective(glm::radians(60.0), 1.0, 0.5, 40.0); }

/// Builds scenarios by copying base and applying one change.
class ScenarioSetBuilder {
 public:
  explicit ScenarioSetBuilder(Scenario base) : base_(std::move(base)) { scenarios_.push_back(base_); }

  std::size_t add(std::string id, std::string description, std::vector<std::string> tags,
                  const std::function<void(Scenario&)>& change) {
    Scenario s = base_;
    s.id = std::move(id);
    s.description = std::move(description);
    s.tags = std::move(tags);
    change(s);
    scenarios_.push_back(std::move(s));
    return scenarios_.size() - 1;
  }

  std::vector<Scenario> take() { return std::move(scenarios_); }

 private:
  Scenario base_;
  std::vector<Scenario> scenarios_;
};

void withoutSpecular(Scenario& s) {
  for (ObjectPose& object : s.objects) object.material.specular = glm::dvec3(0.0);
}

void setCamera(Scenario& s, double azimuth, double elevation, double roll = 0.0, double distance = kDistance) {
  s.view = orbitCamera(kTarget, distance, azimuth, elevation, roll);
}

/// Post-multiplies each object's model matrix by m, about the object's own centre.
void transformObjects(Scenario& s, const glm::dmat4& m) {
  for (ObjectPose& object : s.objects) object.model = object.model * m;
}

}  // namespace

glm::dmat4 orbitCamera(glm::dvec3 target, double distance, double azimuthDegrees, double elevationDegrees,
                       double rollDegrees) {
  glm::dmat4 view = glm::translate(glm::dmat4(1.0), {0.0, 0.0, -distance});
  view = glm::rotate(view, glm::radians(rollDegrees), {0, 0, 1});
  view = glm::rotate(view, glm::radians(elevationDegrees), {1, 0, 0});
  view = glm::rotate(view, glm::radians(-azimuthDegrees), {0, 1, 0});
  return glm::translate(view, -target);
}

std::vector<Scenario> defaultScenarios(const HarnessScene& scene, const Light& baseLight, LightSpace lightSpace) {
  Scenario base;
  base.id = "base";
  base.description = "the harness scene as set up";
  base.tags = {"base"};
  base.view = orbitCamera(kTarget, kDistance, kAzimuth, kElevation);
  base.projection = defaultProjection();
  base.light = baseLight;
  for (const HarnessObject& object : scene.objects) base.objects.push_back({object.model, object.material});

  ScenarioSetBuilder set(base);
  using glm::dvec3;

  for (double azimuth : {90.0, 160.0, 235.0, 300.0}) {
    set.add("camera-orbit-" + std::to_string(int(azimuth)),
            "camera orbited to " + std::to_string(int(azimuth)) + " degrees around the scene", {"camera"},
            [=](Scenario& s) { setCamera(s, azimuth, kElevation); });
  }
  set.add("camera-rotate-x-60", "camera rotated 60 degrees around X (looking down)", {"camera"},
          [](Scenario& s) { setCamera(s, kAzimuth, 60.0); });
  set.add("camera-roll-30", "camera rolled 30 degrees around its view direction", {"camera"},
          [](Scenario& s) { setCamera(s, kAzimuth, kElevation, 30.0); });
  set.add("camera-close", "camera close to the scene (distance 5)", {"camera"},
          [](Scenario& s) { setCamera(s, kAzimuth, kElevation, 0.0, 5.0); });

  for (const auto& [id, position] : {std::pair{"light-left", dvec3{-6, 3, 2}},
                                     std::pair{"light-lab-1-0-1", dvec3{1, 0, 1}},
                                     std::pair{"light-above", dvec3{0, 7, 0}},
                                     std::pair{"light-behind-camera", dvec3{8, 6, 12}}}) {
    set.add(id,
            "light moved to (" + std::to_string(int(position.x)) + ", " + std::to_string(int(position.y)) +
                ", " + std::to_string(int(position.z)) + ")",
            {"light-position"}, [p = position](Scenario& s) { s.light.position = p; });
  }

  set.add("model-non-uniform-scale", "every object scaled by (1.8, 0.5, 1.2) about its centre", {"model"},
          [](Scenario& s) { transformObjects(s, glm::scale(glm::dmat4(1.0), {1.8, 0.5, 1.2})); });
  set.add("model-isotropic-scale", "every object scaled by 1.5 about its centre", {"model"},
          [](Scenario& s) { transformObjects(s, glm::scale(glm::dmat4(1.0), dvec3(1.5))); });
  set.add("model-rotated", "every object rotated 40 degrees around (1, 1, 0)", {"model"}, [](Scenario& s) {
    transformObjects(s, glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::normalize(dvec3{1, 1, 0})));
  });

  set.add("light-colour-warm", "light colour (1.0, 0.6, 0.2)", {"light-colour"},
          [](Scenario& s) { s.light.colour = {1.0, 0.6, 0.2}; });
  set.add("light-colour-blue", "light colour (0.2, 0.4, 1.0)", {"light-colour"},
          [](Scenario& s) { s.light.colour = {0.2, 0.4, 1.0}; });
  set.add("light-colour-black", "light colour (0, 0, 0): only the ambient term remains", {"light-colour"},
          [](Scenario& s) { s.light.colour = dvec3(0.0); });
  set.add("ambient-bright", "ambient light (0.6, 0.6, 0.6)", {"ambient"},
          [](Scenario& s) { s.light.ambient = dvec3(0.6); });
  set.add("ambient-coloured", "ambient light (0.5, 0.1, 0.3)", {"ambient"},
          [](Scenario& s) { s.light.ambient = {0.5, 0.1, 0.3}; });

  set.add("shininess-0", "every material has shininess 0", {"shininess"}, [](Scenario& s) {
    for (ObjectPose& object : s.objects) {
      object.material.shininess = 0.0;
      object.material.specular = dvec3(0.7);
    }
  });
  set.add("shininess-128", "every material has shininess 128", {"shininess"}, [](Scenario& s) {
    for (ObjectPose& object : s.objects) {
      object.material.shininess = 128.0;
      object.material.specular = dvec3(0.7);
    }
  });

  set.add("projection-narrow", "perspective with a 30 degree field of view", {"projection"},
          [](Scenario& s) { s.projection = glm::perspective(glm::radians(30.0), 1.0, 1.0, 60.0); });
  set.add("projection-ortho", "orthographic projection", {"projection"},
          [](Scenario& s) { s.projection = glm::ortho(-8.0, 8.0, -8.0, 8.0, 0.5, 40.0); });

  const std::size_t lambertBase =
      set.add("lambert-base", "no specular anywhere (matspec 0): ambient + diffuse only", {"lambert"},
              [](Scenario& s) { withoutSpecular(s); });
  for (const auto& [id, azimuth, elevation, roll] :
       {std::tuple{"lambert-camera-orbit-120", 120.0, kElevation, 0.0},
        std::tuple{"lambert-camera-rotate-x-55", kAzimuth, 55.0, 0.0},
        std::tuple{"lambert-camera-roll-45", 250.0, 10.0, 45.0}}) {
    set.add(id, "no specular, only the camera moved (a scene light must light the scene the same way)",
            {"lambert", "camera"}, [=, a = azimuth, e = elevation, r = roll](Scenario& s) {
              withoutSpecular(s);
              setCamera(s, a, e, r);
              if (lightSpace == LightSpace::World) s.cameraInvariantTo = lambertBase;
            });
  }
  set.add("lambert-light-moved", "no specular, light moved to (-4, 5, 4)", {"lambert", "light-position"},
          [](Scenario& s) {
            withoutSpecular(s);
            s.light.position = {-4, 5, 4};
          });
  set.add("lambert-non-uniform-scale", "no specular, objects scaled by (0.6, 1.7, 1.0)", {"lambert", "model"},
          [](Scenario& s) {
            withoutSpecular(s);
            transformObjects(s, glm::scale(glm::dmat4(1.0), {0.6, 1.7, 1.0}));
          });
  return set.take();
}

Scenario changedScenario(const Scenario& from, const ScenarioChange& change) {
  Scenario s = from;
  s.id = change.id;
  s.description = change.description;
  s.tags = change.tags;
  s.cameraInvariantTo.reset();
  if (change.camera) {
    setCamera(s, change.camera->azimuthDegrees, change.camera->elevationDegrees, change.camera->rollDegrees,
              change.camera->distance);
  }
  if (change.lightPosition) s.light.position = *change.lightPosition;
  if (change.lightColour) s.light.colour = *change.lightColour;
  if (change.ambient) s.light.ambient = *change.ambient;
  if (change.scale) transformObjects(s, glm::scale(glm::dmat4(1.0), *change.scale));
  for (ObjectPose& object : s.objects) {
    if (change.shininess) object.material.shininess = *change.shininess;
    if (change.noSpecular) object.material.specular = glm::dvec3(0.0);
  }
  for (const UniformOverride& u : change.uniforms) {
    const auto same = [&](const UniformOverride& o) { return o.name == u.name; };
    std::erase_if(s.uniforms, same);
    s.uniforms.push_back(u);
  }
  return s;
}

std::vector<Scenario> selectScenarios(const std::vector<Scenario>& scenarios,
                                      const std::function<bool(const Scenario&)>& keep) {
  std::vector<std::optional<std::size_t>> newIndex(scenarios.size());
  std::vector<Scenario> kept;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (!keep(scenarios[s])) continue;
    newIndex[s] = kept.size();
    kept.push_back(scenarios[s]);
  }
  for (Scenario& s : kept)
    if (s.cameraInvariantTo) s.cameraInvariantTo = newIndex[*s.cameraInvariantTo];
  return kept;
}

}  // namespace grader::scene
