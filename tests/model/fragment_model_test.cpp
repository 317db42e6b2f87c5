// The CPU model on the fragment path's sample scene: with no fault it is what a correct per-fragment pair
// computes, whichever of the two correct ways it normalises the normal; each fault of what the vertex stage
// hands the fragment stage changes it where the interpolated vectors differ from the exact ones.

#include <gtest/gtest.h>

#include <cmath>

#include "grader/model/lighting_model.h"
#include "grader/scene/fragment_samples.h"
#include "grader/scene/scenarios.h"

namespace grader::model {
namespace {

struct FragmentModel : ::testing::Test {
  scene::HarnessScene harness = scene::makeHarnessScene();
  scene::HarnessScene samples = scene::fragmentSampleScene(harness);
  Light light{{-3.0, 6.0, 5.0}, {0.8, 0.8, 0.8}, {0.2, 0.2, 0.2}};
  std::vector<Scenario> scenarios = scene::defaultScenarios(harness, light, LightSpace::World);
  ReferenceSettings correct = [] {
    ReferenceSettings s;
    s.perFragment = true;
    return s;
  }();

  /// The largest colour difference (clamped to [0, 1]) between two settings over every scenario, and the
  /// share of samples where it is over 0.002.
  std::pair<double, double> difference(const ReferenceSettings& a, const ReferenceSettings& b) const {
    double largest = 0.0;
    std::size_t over = 0, total = 0;
    for (const Scenario& s : scenarios) {
      const VertexOutputs x = evaluateScenario(samples, s, a), y = evaluateScenario(samples, s, b);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const glm::dvec3 d = glm::abs(glm::clamp(x.colour[i], 0.0, 1.0) - glm::clamp(y.colour[i], 0.0, 1.0));
        const double m = std::max({d.x, d.y, d.z});
        if (!(m <= 0.002)) ++over;
        if (std::isfinite(m)) largest = std::max(largest, m);
        ++total;
      }
    }
    return {largest, static_cast<double>(over) / static_cast<double>(total)};
  }
};

TEST_F(FragmentModel, EverySampleIsInsideItsTriangleWithWeightsSummingToOne) {
  std::size_t count = 0;
  for (std::size_t o = 0; o < samples.objects.size(); ++o) {
    const scene::Mesh& mesh = samples.objects[o].mesh;
    ASSERT_EQ(mesh.interpolated.size(), mesh.positions.size());
    for (const scene::Interpolated& s : mesh.interpolated) {
      EXPECT_NEAR(s.weights.x + s.weights.y + s.weights.z, 1.0, 1e-12);
      EXPECT_GT(std::min({s.weights.x, s.weights.y, s.weights.z}), 0.0);
    }
    // Every triangle of the harness object has its samples.
    EXPECT_GE(mesh.positions.size(), 2 * harness.objects[o].mesh.triangles.size() / 3) << samples.objects[o].name;
    count += mesh.positions.size();
  }
  EXPECT_EQ(count, samples.vertexCount());
}

TEST_F(FragmentModel, WithoutPerFragmentFaultsTheSamplesAreTheInterpolatedInputsLitExactly) {
  // A vertex-path shading of the sample mesh's positions and normals: the reference of a pair whose vertex
  // shader passes NormalMatrix * normal and whose fragment shader normalises it.
  ReferenceSettings vertexPath;
  for (const Scenario& s : {scenarios.front(), scenarios.back()}) {
    const VertexOutputs a = evaluateScenario(samples, s, correct);
    for (std::size_t o = 0, i = 0; o < samples.objects.size(); ++o) {
      const ObjectShader shader(s.objects[o], s, vertexPath);
      for (std::size_t v = 0; v < samples.objects[o].mesh.positions.size(); ++v, ++i) {
        const ShadedVertex b = shader.shade(samples.objects[o].mesh.positions[v], samples.objects[o].mesh.normals[v]);
        EXPECT_EQ(a.colour[i], b.colour());
      }
    }
  }
}

TEST_F(FragmentModel, TheTwoCorrectWaysOfNormalisingTheNormalDifferUnderANonUniformScale) {
  ReferenceSettings twice = correct;
  twice.normalNormalisedPerVertex = true;
  const auto [largest, share] = difference(correct, twice);
  EXPECT_GT(largest, 0.002);  // why the grade takes the better of the two (model::correctVariants)
  EXPECT_EQ(correctVariants(correct).size(), 2u);
  ReferenceSettings vertexPath;
  EXPECT_EQ(correctVariants(vertexPath).size(), 1u);
}

TEST_F(FragmentModel, EachStageFaultChangesTheColours) {
  for (const FaultId fault : {FaultId::NormalNotRenormalised, FaultId::LInterpolated, FaultId::LInterpolatedNotRenormalised,
                              FaultId::VInterpolated, FaultId::LightingPerVertex}) {
    ReferenceSettings faulty = correct;
    faulty.faults.add(fault);
    const auto [largest, share] = difference(correct, faulty);
    EXPECT_GT(largest, 0.002) << faultKey(fault);
  }
}

}  // namespace
}  // namespace grader::model
