#pragma once
/// The fixed harness scene every shader is run in: five objects, each with its own mesh, placement (TG)
/// and material, chosen so that every lighting term and every space shows:
///   sphere     smooth, shiny red plastic
///   ellipsoid  a sphere under a non-uniform scale (exposes a normal matrix without inverse-transpose)
///   cube       rotated, per-face normals, matte green (matspec 0)
///   floor      a 10x10 grid, matte grey (matspec 0, as in the lab)
///   wall       a 10x10 grid facing +Z, very shiny blue plastic

#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/scene/mesh.h"

namespace grader::scene {

struct HarnessObject {
  std::string name;
  Mesh mesh;
  glm::dmat4 model{1.0};  ///< object -> world (the lab's TG) in the base scenario
  Material material;
};

struct HarnessScene {
  std::vector<HarnessObject> objects;

  std::size_t vertexCount() const;
  /// Index of the first vertex of object i in scene order (VertexOutputs order).
  std::size_t firstVertex(std::size_t object) const;
};

/// The harness scene. Deterministic: every call builds the same scene, in every process.
HarnessScene makeHarnessScene();

}  // namespace grader::scene
