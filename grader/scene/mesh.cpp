#include "grader/scene/mesh.h"

#include <glm/gtc/constants.hpp>

namespace grader::scene {

Mesh makeSphere(int slices, int stacks) {
  Mesh mesh;
  for (int j = 0; j <= stacks; ++j) {
    const double theta = glm::pi<double>() * j / stacks;  // 0 at the north pole
    for (int i = 0; i <= slices; ++i) {
      const double phi = 2.0 * glm::pi<double>() * i / slices;
      const glm::dvec3 p{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
      mesh.positions.push_back(p);
      mesh.normals.push_back(glm::normalize(p));
    }
  }
  const auto at = [slices](int i, int j) { return static_cast<std::uint32_t>(j * (slices + 1) + i); };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      mesh.triangles.insert(mesh.triangles.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.triangles.insert(mesh.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return mesh;
}

Mesh makeCube() {
  Mesh mesh;
  const glm::dvec3 faceNormals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::dvec3& n : faceNormals) {
    // Two axes spanning the face, with u x v = n so the winding is counter-clockwise from outside.
    const glm::dvec3 u = std::abs(n.y) > 0.5 ? glm::dvec3{n.y, 0, 0} * -1.0 : glm::dvec3{0, 1, 0};
    const glm::dvec3 v = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (const glm::dvec2 c : {glm::dvec2{-1, -1}, glm::dvec2{1, -1}, glm::dvec2{1, 1}, glm::dvec2{-1, 1}}) {
      mesh.positions.push_back(0.5 * (n + c.x * u + c.y * v));
      mesh.normals.push_back(n);
    }
    mesh.triangles.insert(mesh.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return mesh;
}

Mesh makeGrid(int cells) {
  Mesh mesh;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      mesh.positions.push_back({double(i) / cells - 0.5, 0.0, double(j) / cells - 0.5});
      mesh.normals.push_back({0, 1, 0});
    }
  }
  const auto at = [cells](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      // Counter-clockwise seen from +Y: (i,j) -> (i,j+1) -> (i+1,j+1).
      mesh.triangles.insert(mesh.triangles.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.triangles.insert(mesh.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return mesh;
}

}  // namespace grader::scene
