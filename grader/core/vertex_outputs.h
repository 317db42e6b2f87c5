#pragma once
/// What a vertex shader produced for every vertex of the harness scene in one scenario: the output colour
/// (unclamped, as the shader wrote it) and gl_Position (clip space). Vertices are in scene order: the
/// vertices of object 0, then object 1, ...

#include <glm/glm.hpp>
#include <vector>

namespace grader {

struct VertexOutputs {
  std::vector<glm::dvec3> colour;
  std::vector<glm::dvec4> clipPosition;

  std::size_t size() const { return colour.size(); }
};

}  // namespace grader
