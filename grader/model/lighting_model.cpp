#include "grader/model/lighting_model.h"

#include <cmath>

namespace grader::model {

const char* lightingModelName(LightingModel model) { return model == LightingModel::Lambert ? "lambert" : "phong"; }

Light effectiveLight(const Scenario& scenario, const LightConstants& constants) {
  Light light = scenario.light;
  if (constants.position) light.position = *constants.position;
  if (constants.colour) light.colour = *constants.colour;
  if (constants.ambient) light.ambient = *constants.ambient;
  return light;
}

ShadedVertex shadeVertex(glm::dvec3 position, glm::dvec3 normal, const ObjectPose& object,
                         const Scenario& scenario, const Light& light, const ReferenceSettings& settings) {
  const glm::dmat4 modelView = scenario.view * object.model;
  const glm::dmat3 normalMatrix = glm::inverse(glm::transpose(glm::dmat3(modelView)));
  const glm::dvec3 n = glm::normalize(normalMatrix * normal);
  const glm::dvec4 vertexEye = modelView * glm::dvec4(position, 1.0);
  const glm::dvec4 lightEye = settings.lightSpace == LightSpace::World
                                  ? scenario.view * glm::dvec4(light.position, 1.0)
                                  : glm::dvec4(light.position, 1.0);
  const glm::dvec3 l = glm::normalize(glm::dvec3(lightEye) - glm::dvec3(vertexEye));
  const Material& m = object.material;

  ShadedVertex out;
  out.clipPosition = scenario.projection * vertexEye;
  out.ambient = light.ambient * m.ambient;
  const double nDotL = glm::dot(l, n);
  if (nDotL > 0.0) out.diffuse = light.colour * m.diffuse * nDotL;
  if (settings.model == LightingModel::Lambert || nDotL < 0.0) return out;

  const glm::dvec3 r = glm::reflect(-l, n);
  const glm::dvec3 v = glm::normalize(-glm::dvec3(vertexEye));
  const double rDotV = glm::dot(r, v);
  if (rDotV < 0.0 || m.shininess == 0.0) return out;
  out.specular = m.specular * light.colour * std::pow(rDotV, m.shininess);
  return out;
}

VertexOutputs evaluateScenario(const scene::HarnessScene& scene, const Scenario& scenario,
                               const ReferenceSettings& settings) {
  const Light light = effectiveLight(scenario, settings.constants);
  VertexOutputs out;
  out.colour.reserve(scene.vertexCount());
  out.clipPosition.reserve(scene.vertexCount());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const scene::Mesh& mesh = scene.objects[o].mesh;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const ShadedVertex shaded =
          shadeVertex(mesh.positions[v], mesh.normals[v], scenario.objects[o], scenario, light, settings);
      out.colour.push_back(shaded.colour());
      out.clipPosition.push_back(shaded.clipPosition);
    }
  }
  return out;
}

}  // namespace grader::model
