#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "grader/scene/harness_scene.h"
#include "grader/scene/mesh.h"
#include "grader/scene/scenarios.h"

namespace grader::scene {
namespace {

/// Every triangle's geometric normal points the same way as its vertices' normals (outward winding).
void expectOutwardWinding(const Mesh& mesh) {
  ASSERT_EQ(mesh.triangles.size() % 3, 0u);
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 3) {
    const glm::dvec3 a = mesh.positions[mesh.triangles[t]];
    const glm::dvec3 b = mesh.positions[mesh.triangles[t + 1]];
    const glm::dvec3 c = mesh.positions[mesh.triangles[t + 2]];
    const glm::dvec3 faceNormal = glm::cross(b - a, c - a);
    if (glm::length(faceNormal) < 1e-12) continue;  // degenerate triangles at the sphere's poles
    const glm::dvec3 vertexNormal =
        mesh.normals[mesh.triangles[t]] + mesh.normals[mesh.triangles[t + 1]] + mesh.normals[mesh.triangles[t + 2]];
    EXPECT_GT(glm::dot(faceNormal, vertexNormal), 0.0) << "triangle " << t / 3;
  }
}

void expectUnitNormals(const Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (const glm::dvec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
}

TEST(Mesh, SphereHasUnitRadiusSmoothNormalsAndOutwardWinding) {
  const Mesh sphere = makeSphere(16, 8);
  EXPECT_EQ(sphere.positions.size(), 17u * 9u);
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(sphere.positions[i]), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(sphere.positions[i], sphere.normals[i]), 1.0, 1e-12);
  }
  expectUnitNormals(sphere);
  expectOutwardWinding(sphere);
}

TEST(Mesh, CubeHasPerFaceNormalsAndOutwardWinding) {
  const Mesh cube = makeCube();
  EXPECT_EQ(cube.positions.size(), 24u);
  EXPECT_EQ(cube.triangles.size(), 36u);
  for (std::size_t i = 0; i < cube.positions.size(); ++i)
    EXPECT_NEAR(glm::dot(cube.positions[i], cube.normals[i]), 0.5, 1e-12) << "vertex " << i;
  expectUnitNormals(cube);
  expectOutwardWinding(cube);
}

TEST(Mesh, GridFacesUp) {
  const Mesh grid = makeGrid(4);
  EXPECT_EQ(grid.positions.size(), 25u);
  for (const glm::dvec3& p : grid.positions) EXPECT_EQ(p.y, 0.0);
  expectOutwardWinding(grid);
}

TEST(HarnessScene, HasTheFiveObjectsWithTheirMaterials) {
  const HarnessScene scene = makeHarnessScene();
  std::vector<std::string> names;
  for (const HarnessObject& o : scene.objects) names.push_back(o.name);
  EXPECT_THAT(names, testing::ElementsAre("sphere", "ellipsoid", "cube", "floor", "wall"));
  // A shiny material and matte ones with matspec 0.
  EXPECT_GT(scene.objects[0].material.specular.x, 0.0);
  EXPECT_EQ(scene.objects[2].material.specular, glm::dvec3(0.0));
  EXPECT_EQ(scene.objects[3].material.specular, glm::dvec3(0.0));
  // The ellipsoid's model transform scales non-uniformly: its columns have different lengths.
  const glm::dmat4& m = scene.objects[1].model;
  EXPECT_GT(std::abs(glm::length(glm::dvec3(m[0])) - glm::length(glm::dvec3(m[1]))), 0.5);
  EXPECT_EQ(scene.firstVertex(1), scene.objects[0].mesh.positions.size());
  EXPECT_GT(scene.vertexCount(), 1000u);
}

class ScenarioSet : public testing::Test {
 protected:
  HarnessScene scene = makeHarnessScene();
  Light light{{3, 6, 6}, {0.8, 0.8, 0.8}, {0.2, 0.2, 0.2}};
  std::vector<Scenario> scenarios = defaultScenarios(scene, light, LightSpace::World);
};

TEST_F(ScenarioSet, HasAtLeast24UniqueScenariosStartingWithBase) {
  ASSERT_GE(scenarios.size(), 24u);
  EXPECT_EQ(scenarios[0].id, "base");
  std::set<std::string> ids;
  for (const Scenario& s : scenarios) {
    EXPECT_TRUE(ids.insert(s.id).second) << s.id;
    EXPECT_EQ(s.objects.size(), scene.objects.size()) << s.id;
    EXPECT_FALSE(s.description.empty()) << s.id;
  }
}

TEST_F(ScenarioSet, CoversEveryKindOfPerturbation) {
  for (const char* tag : {"camera", "light-position", "model", "light-colour", "ambient", "shininess", "projection",
                          "lambert"}) {
    EXPECT_TRUE(std::any_of(scenarios.begin(), scenarios.end(), [&](const Scenario& s) { return s.hasTag(tag); }))
        << tag;
  }
}

TEST_F(ScenarioSet, IsDeterministic) {
  const std::vector<Scenario> again = defaultScenarios(makeHarnessScene(), light, LightSpace::World);
  ASSERT_EQ(again.size(), scenarios.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].id, scenarios[i].id);
    EXPECT_EQ(again[i].view, scenarios[i].view);
    EXPECT_EQ(again[i].objects[1].model, scenarios[i].objects[1].model);
  }
}

TEST_F(ScenarioSet, CameraInvariantScenariosDifferFromTheirBaseOnlyByTheCamera) {
  std::size_t count = 0;
  for (const Scenario& s : scenarios) {
    if (!s.cameraInvariantTo) continue;
    ++count;
    const Scenario& base = scenarios[*s.cameraInvariantTo];
    EXPECT_NE(s.view, base.view) << s.id;
    EXPECT_EQ(s.light.position, base.light.position) << s.id;
    for (std::size_t o = 0; o < s.objects.size(); ++o) {
      EXPECT_EQ(s.objects[o].model, base.objects[o].model) << s.id;
      EXPECT_EQ(s.objects[o].material.specular, glm::dvec3(0.0)) << s.id;
    }
  }
  EXPECT_GE(count, 3u);
}

TEST_F(ScenarioSet, AnEyeSpaceLightHasNoCameraInvariance) {
  for (const Scenario& s : defaultScenarios(scene, light, LightSpace::Eye)) EXPECT_FALSE(s.cameraInvariantTo) << s.id;
}

TEST_F(ScenarioSet, OneCameraRotatesAroundX) {
  const auto it = std::find_if(scenarios.begin(), scenarios.end(),
                               [](const Scenario& s) { return s.id == "camera-rotate-x-60"; });
  ASSERT_NE(it, scenarios.end());
  // The view direction (third row of the view's rotation) points further down than in base.
  const double baseDown = scenarios[0].view[1][2];
  EXPECT_GT(it->view[1][2], baseDown);
}

TEST(OrbitCamera, PutsTheTargetOnTheNegativeZAxisAtTheDistance) {
  const glm::dmat4 view = orbitCamera({1, 2, 3}, 7.0, 40.0, 20.0, 10.0);
  const glm::dvec4 target = view * glm::dvec4(1, 2, 3, 1);
  EXPECT_NEAR(target.x, 0.0, 1e-12);
  EXPECT_NEAR(target.y, 0.0, 1e-12);
  EXPECT_NEAR(target.z, -7.0, 1e-12);
}

}  // namespace
}  // namespace grader::scene
