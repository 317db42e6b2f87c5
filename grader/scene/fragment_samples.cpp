#include "grader/scene/fragment_samples.h"

#include <algorithm>
#include <cmath>

namespace grader::scene {
namespace {

/// World-space area (in the base scene) that one sample stands for; a triangle gets at least 2 samples.
constexpr double kAreaPerSample = 0.05;
constexpr std::size_t kMinSamples = 2;

std::vector<SampleSlot> makeSlots() {
  std::vector<SampleSlot> slots{{2, 2}, {4, 2}, {2, 4}};  // (1/2, 1/4, 1/4) and its turns
  for (int a = 1; a < kSampleLeg; ++a)
    for (int b = 1; a + b < kSampleLeg; ++b)
      if (std::none_of(slots.begin(), slots.end(), [&](const SampleSlot& s) { return s.a == a && s.b == b; }))
        slots.push_back({a, b});
  return slots;
}

/// Triangle `t` of `mesh`: its corners, with no weights yet.
Interpolated cornersOf(const Mesh& mesh, std::uint32_t t) {
  Interpolated corners;
  corners.triangle = t;
  for (int c = 0; c < 3; ++c) {
    corners.positions[c] = mesh.positions[mesh.triangles[3 * t + c]];
    corners.normals[c] = mesh.normals[mesh.triangles[3 * t + c]];
  }
  return corners;
}

/// Adds the point of `corners`' triangle at `weights` to a mesh of samples: its position and normal the
/// weighted sums of the corners' (the normal not renormalised, as a GL interpolates it).
void addSample(Mesh& samples, const Interpolated& corners, const glm::dvec3& weights) {
  Interpolated sample = corners;
  sample.weights = weights;
  glm::dvec3 position(0.0), normal(0.0);
  for (int c = 0; c < 3; ++c) {
    position += weights[c] * corners.positions[c];
    normal += weights[c] * corners.normals[c];
  }
  samples.positions.push_back(position);
  samples.normals.push_back(normal);
  samples.interpolated.push_back(sample);
}

}  // namespace

glm::dvec3 SampleSlot::weights() const {
  const double leg = kSampleLeg;
  return {1.0 - (a + b) / leg, a / leg, b / leg};
}

const std::vector<SampleSlot>& sampleSlots() {
  static const std::vector<SampleSlot> slots = makeSlots();
  return slots;
}

std::vector<int> triangleSlots(std::uint32_t triangle, std::size_t count) {
  const std::size_t n = sampleSlots().size();
  count = std::min(count, n);
  std::vector<int> slots;
  if (count <= 3) {
    // Halfway to a corner, a different corner from one triangle to the next.
    for (std::size_t i = 0; i < count; ++i) slots.push_back(static_cast<int>((triangle + i) % 3));
    return slots;
  }
  // Spread over the slot list (every slot equally often over many triangles).
  for (std::size_t i = 0; i < count; ++i) slots.push_back(static_cast<int>((triangle + i * n / count) % n));
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  return slots;
}

HarnessScene fragmentSampleScene(const HarnessScene& scene) {
  HarnessScene samples;
  for (const HarnessObject& object : scene.objects) {
    HarnessObject sampled{object.name, {}, object.model, object.material};
    const Mesh& mesh = object.mesh;
    for (std::uint32_t t = 0; t * 3 < mesh.triangles.size(); ++t) {
      const Interpolated corners = cornersOf(mesh, t);
      std::array<glm::dvec3, 3> world{};
      for (int c = 0; c < 3; ++c) world[c] = glm::dvec3(object.model * glm::dvec4(corners.positions[c], 1.0));
      const double area = 0.5 * glm::length(glm::cross(world[1] - world[0], world[2] - world[0]));
      const auto count = std::max(kMinSamples, static_cast<std::size_t>(std::ceil(area / kAreaPerSample)));
      for (const int slot : triangleSlots(t, count))
        addSample(sampled.mesh, corners, sampleSlots()[static_cast<std::size_t>(slot)].weights());
    }
    samples.objects.push_back(std::move(sampled));
  }
  return samples;
}

HarnessScene samplesAt(const HarnessScene& scene, const std::vector<std::vector<SurfacePoint>>& points) {
  HarnessScene samples;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const HarnessObject& object = scene.objects[o];
    HarnessObject sampled{object.name, {}, object.model, object.material};
    if (o < points.size()) {
      for (const SurfacePoint& point : points[o])
        if (point.triangle < object.mesh.triangles.size() / 3)
          addSample(sampled.mesh, cornersOf(object.mesh, point.triangle), point.weights);
    }
    samples.objects.push_back(std::move(sampled));
  }
  return samples;
}

}  // namespace grader::scene
