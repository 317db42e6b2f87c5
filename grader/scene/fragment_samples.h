#pragma once
/// The fragment path's sample points. A fragment shader is graded at fixed points inside every triangle of the
/// harness scene, the same in every scenario: each sample is a triangle and barycentric weights of its corners,
/// and the run stage (grader/raster/) draws each triangle where the GL interpolates the student's varyings at
/// exactly those weights. The samples form a scene of their own (the same objects, poses and materials; a
/// mesh of samples, Mesh::interpolated), so that every stage after the run compares, diagnoses and scores
/// them as it does the vertex path's vertices.
///
/// A triangle gets samples in proportion to its area in the base scene (at least 2): the floor's, the wall's
/// and the cube's large triangles, where lighting per fragment and per vertex differ most, get many.

#include <array>
#include <cstdint>
#include <vector>

#include "grader/scene/harness_scene.h"

namespace grader::scene {

/// The points a triangle can be sampled at: the pixel centres strictly inside a right triangle whose legs are
/// kSampleLeg pixels, as (a, b) pixel offsets along the legs; the weights of the corners are
/// (1 - (a + b) / leg, a / leg, b / leg). The first three are halfway to one corner each.
inline constexpr int kSampleLeg = 8;
struct SampleSlot {
  int a = 0, b = 0;
  glm::dvec3 weights() const;
};
const std::vector<SampleSlot>& sampleSlots();

/// The slots of triangle `triangle` (its index within its object's mesh) when it gets `count` samples.
std::vector<int> triangleSlots(std::uint32_t triangle, std::size_t count);

/// The sample scene of `scene`: each object with a mesh of samples, triangle by triangle (the samples of
/// triangle 0, then 1, ...). Deterministic.
HarnessScene fragmentSampleScene(const HarnessScene& scene);

/// A point of a triangle: its index in its object's mesh, and the barycentric weights of its corners.
struct SurfacePoint {
  std::uint32_t triangle = 0;
  glm::dvec3 weights{1.0 / 3.0};
};
/// A scene of samples of `scene` at given points: points[o] are object o's (a picture's pixels), in order.
/// Points of a triangle the mesh does not have are left out (so a caller that maps points to samples by their
/// order passes valid triangles only).
HarnessScene samplesAt(const HarnessScene& scene, const std::vector<std::vector<SurfacePoint>>& points);

}  // namespace grader::scene
