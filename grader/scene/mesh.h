#pragma once
/// Procedural triangle meshes in object space, with smooth (or per-face) unit normals.

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace grader::scene {

struct Mesh {
  std::vector<glm::dvec3> positions;     ///< object space
  std::vector<glm::dvec3> normals;       ///< object space, unit length, one per position
  std::vector<std::uint32_t> triangles;  ///< index triples, counter-clockwise seen from outside
};

/// Unit sphere centred at the origin: (slices + 1) * (stacks + 1) vertices, smooth normals.
Mesh makeSphere(int slices, int stacks);
/// Cube of side 1 centred at the origin: 24 vertices, one normal per face.
Mesh makeCube();
/// Square of side 1 in the XZ plane (y = 0) facing +Y, divided into cells x cells quads.
Mesh makeGrid(int cells);

}  // namespace grader::scene
