#pragma once
/// Procedural triangle meshes in object space, with smooth (or per-face) unit normals.

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace grader::scene {

/// A point inside a triangle of another mesh: the fragment path's sample (scene/fragment_samples.h).
struct Interpolated {
  std::uint32_t triangle = 0;              ///< index of the triangle in the source mesh (its first index / 3)
  std::array<glm::dvec3, 3> positions{};   ///< the triangle's corners, object space
  std::array<glm::dvec3, 3> normals{};     ///< their normals, unit length
  glm::dvec3 weights{1.0 / 3.0};           ///< barycentric weights of the corners, summing to 1
};

struct Mesh {
  std::vector<glm::dvec3> positions;     ///< object space
  std::vector<glm::dvec3> normals;       ///< object space, unit length, one per position
  std::vector<std::uint32_t> triangles;  ///< index triples, counter-clockwise seen from outside
  /// Empty for a mesh of vertices. For a mesh of fragment samples, one per position: the triangle the sample is
  /// in. positions[v] and normals[v] are then the weighted sums of its corners' (a normal not renormalised),
  /// which is what a GL interpolates from a vertex shader that outputs them.
  std::vector<Interpolated> interpolated;
};

/// Unit sphere centred at the origin: (slices + 1) * (stacks + 1) vertices, smooth normals.
Mesh makeSphere(int slices, int stacks);
/// Cube of side 1 centred at the origin: 24 vertices, one normal per face.
Mesh makeCube();
/// Square of side 1 in the XZ plane (y = 0) facing +Y, divided into cells x cells quads.
Mesh makeGrid(int cells);

}  // namespace grader::scene
