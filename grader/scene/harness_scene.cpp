#include "grader/scene/harness_scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace grader::scene {
namespace {

glm::dmat4 placed(glm::dvec3 translation, glm::dvec3 rotationDegrees, glm::dvec3 scale) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translation);
  m = glm::rotate(m, glm::radians(rotationDegrees.y), {0, 1, 0});
  m = glm::rotate(m, glm::radians(rotationDegrees.x), {1, 0, 0});
  m = glm::rotate(m, glm::radians(rotationDegrees.z), {0, 0, 1});
  return glm::scale(m, scale);
}

}  // namespace

std::size_t HarnessScene::vertexCount() const { return firstVertex(objects.size()); }

std::size_t HarnessScene::firstVertex(std::size_t object) const {
  std::size_t first = 0;
  for (std::size_t i = 0; i < object && i < objects.size(); ++i) first += objects[i].mesh.positions.size();
  return first;
}

HarnessScene makeHarnessScene() {
  HarnessScene scene;
  scene.objects.push_back({"sphere", makeSphere(32, 24), placed({-2.2, 1.0, 0.5}, {0, 0, 0}, {1, 1, 1}),
                           Material{{0.3, 0.05, 0.05}, {0.8, 0.12, 0.1}, {0.5, 0.5, 0.5}, 32.0}});
  scene.objects.push_back({"ellipsoid", makeSphere(24, 16),
                           placed({2.0, 1.0, 0.0}, {0, 0, 25}, {1.6, 0.7, 0.9}),
                           Material{{0.25, 0.2, 0.05}, {0.7, 0.55, 0.15}, {0.6, 0.5, 0.3}, 20.0}});
  scene.objects.push_back({"cube", makeCube(), placed({0.3, 0.6, 2.2}, {20, 35, 0}, {1.2, 1.2, 1.2}),
                           Material{{0.05, 0.2, 0.05}, {0.2, 0.7, 0.2}, {0.0, 0.0, 0.0}, 0.0}});
  scene.objects.push_back({"floor", makeGrid(10), placed({0, 0, 0}, {0, 0, 0}, {12, 1, 12}),
                           Material{{0.2, 0.2, 0.2}, {0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}, 0.0}});
  scene.objects.push_back({"wall", makeGrid(10), placed({0, 3, -4}, {90, 0, 0}, {12, 1, 6}),
                           Material{{0.05, 0.05, 0.25}, {0.2, 0.2, 0.8}, {0.9, 0.9, 0.9}, 100.0}});
  return scene;
}

}  // namespace grader::scene
