#include "grader/model/lighting_model.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace grader::model {
namespace {

/// A scenario with the camera at the origin looking down -Z (view = identity) unless a test moves it.
Scenario simpleScenario() {
  Scenario s;
  s.id = "test";
  s.view = glm::dmat4(1.0);
  s.projection = glm::perspective(glm::radians(60.0), 1.0, 0.1, 100.0);
  s.light = {{0.0, 0.0, 0.0}, {1.0, 0.5, 0.25}, {0.2, 0.2, 0.2}};
  return s;
}

ReferenceSettings withModel(LightingModel model) {
  ReferenceSettings settings;
  settings.model = model;
  return settings;
}

ReferenceSettings eyeLight() {
  ReferenceSettings settings;
  settings.lightSpace = LightSpace::Eye;
  return settings;
}

ObjectPose poseAt(glm::dvec3 position) {
  return {glm::translate(glm::dmat4(1.0), position),
          Material{{0.5, 0.5, 0.5}, {0.8, 0.6, 0.4}, {1.0, 1.0, 1.0}, 10.0}};
}

TEST(LightingModel, LightStraightAlongTheNormalGivesFullDiffuseAndSpecular) {
  // Vertex at (0,0,-5) facing the camera (normal +Z); light and eye both at the origin: N = L = R = V.
  const Scenario s = simpleScenario();
  const ObjectPose pose = poseAt({0, 0, -5});
  const ShadedVertex v = shadeVertex({0, 0, 0}, {0, 0, 1}, pose, s, {});
  EXPECT_NEAR(v.ambient.x, 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(v.diffuse.x, 1.0 * 0.8, 1e-12);
  EXPECT_NEAR(v.diffuse.y, 0.5 * 0.6, 1e-12);
  EXPECT_NEAR(v.specular.z, 0.25 * 1.0, 1e-12);
  const glm::dvec4 expectedClip = s.projection * glm::dvec4(0, 0, -5, 1);
  EXPECT_EQ(v.clipPosition, expectedClip);
}

TEST(LightingModel, AFaceTurnedAwayFromTheLightHasOnlyAmbient) {
  const Scenario s = simpleScenario();
  const ShadedVertex v = shadeVertex({0, 0, 0}, {0, 0, -1}, poseAt({0, 0, -5}), s, {});
  EXPECT_EQ(v.diffuse, glm::dvec3(0.0));
  EXPECT_EQ(v.specular, glm::dvec3(0.0));
  EXPECT_NEAR(v.colour().x, 0.1, 1e-12);
}

TEST(LightingModel, ShininessZeroMeansNoSpecular) {
  const Scenario s = simpleScenario();
  ObjectPose pose = poseAt({0, 0, -5});
  pose.material.shininess = 0.0;
  EXPECT_EQ(shadeVertex({0, 0, 0}, {0, 0, 1}, pose, s, {}).specular, glm::dvec3(0.0));
}

TEST(LightingModel, LambertHasNoSpecular) {
  const Scenario s = simpleScenario();
  const ShadedVertex v = shadeVertex({0, 0, 0}, {0, 0, 1}, poseAt({0, 0, -5}), s,
                                     withModel(LightingModel::Lambert));
  EXPECT_EQ(v.specular, glm::dvec3(0.0));
  EXPECT_GT(v.diffuse.x, 0.0);
}

TEST(LightingModel, DiffuseIsTheCosineOfTheAngleBetweenNAndL) {
  // Light 45 degrees off the normal: diffuse = kd * If * cos(45).
  Scenario s = simpleScenario();
  s.light.position = {5, 0, -5};
  const ShadedVertex v = shadeVertex({0, 0, 0}, {glm::sqrt(0.5), 0, glm::sqrt(0.5)}, poseAt({0, 0, -5}), s, {});
  EXPECT_NEAR(v.diffuse.x, 0.8 * std::cos(glm::radians(45.0)), 1e-12);
  const ShadedVertex up = shadeVertex({0, 0, 0}, {0, 0, 1}, poseAt({0, 0, -5}), s, {});
  EXPECT_NEAR(up.diffuse.x, 0.8 * std::cos(glm::radians(90.0)), 1e-12);
}

TEST(LightingModel, AWorldLightMovesWithTheSceneAndAnEyeLightWithTheCamera) {
  Scenario s = simpleScenario();
  s.view = glm::translate(glm::dmat4(1.0), {0, 0, -10});  // camera moved back by 10
  s.light.position = {0, 0, 5};
  const ObjectPose pose = poseAt({0, 0, 0});
  // World light at z = 5, in front of the vertex (z = 0) facing +Z: lit head-on.
  const ShadedVertex world = shadeVertex({0, 0, 0}, {0, 0, 1}, pose, s, {});
  EXPECT_NEAR(world.diffuse.x, 0.8, 1e-12);
  // Eye light at eye z = 5: behind the camera (eye z = 0), vertex at eye z = -10: still in front, head-on.
  const ShadedVertex eye =
      shadeVertex({0, 0, 0}, {0, 0, 1}, pose, s, eyeLight());
  EXPECT_NEAR(eye.diffuse.x, 0.8, 1e-12);
  // Move the eye light sideways: the world light would not have moved.
  s.light.position = {15, 0, -10};  // eye space: level with the vertex, to its right: grazing
  EXPECT_NEAR(shadeVertex({0, 0, 0}, {0, 0, 1}, pose, s, eyeLight()).diffuse.x,
              0.0, 1e-12);
}

TEST(LightingModel, NormalMatrixIsTheInverseTransposeUnderNonUniformScale) {
  // A plane x + y = 0 with normal (1,1,0)/sqrt2, squashed by scale(1, 2, 1): the true normal becomes
  // proportional to (1, 0.5, 0). Light far along that true normal: full diffuse.
  Scenario s = simpleScenario();
  s.view = glm::dmat4(1.0);
  ObjectPose pose{glm::translate(glm::dmat4(1.0), {0, 0, -5}) * glm::scale(glm::dmat4(1.0), {1, 2, 1}),
                  Material{{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 0}};
  const glm::dvec3 trueNormal = glm::normalize(glm::dvec3(1, 0.5, 0));
  s.light.position = glm::dvec3(0, 0, -5) + 1e6 * trueNormal;
  const ShadedVertex v = shadeVertex({0, 0, 0}, glm::normalize(glm::dvec3(1, 1, 0)), pose, s, {});
  EXPECT_NEAR(v.diffuse.x, 1.0, 1e-9);
}

TEST(LightingModel, ConstantsInTheShaderReplaceTheScenarioLight) {
  Scenario s = simpleScenario();
  LightConstants constants;
  constants.ambient = glm::dvec3(0.5);
  const Light light = effectiveLight(s, constants);
  EXPECT_EQ(light.ambient, glm::dvec3(0.5));
  EXPECT_EQ(light.colour, s.light.colour);
  EXPECT_EQ(light.position, s.light.position);
}

TEST(LightingModel, EvaluatesEveryVertexOfTheSceneInOrder) {
  const scene::HarnessScene scene = scene::makeHarnessScene();
  Scenario s = simpleScenario();
  for (const scene::HarnessObject& o : scene.objects) s.objects.push_back({o.model, o.material});
  const VertexOutputs out = evaluateScenario(scene, s, {});
  ASSERT_EQ(out.size(), scene.vertexCount());
  const std::size_t wallFirst = scene.firstVertex(4);
  const ShadedVertex wall0 = shadeVertex(scene.objects[4].mesh.positions[0], scene.objects[4].mesh.normals[0],
                                         s.objects[4], s, {});
  EXPECT_EQ(out.colour[wallFirst], wall0.colour());
}

}  // namespace
}  // namespace grader::model
