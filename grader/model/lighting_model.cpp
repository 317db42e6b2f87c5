#include "grader/model/lighting_model.h"

#include <cmath>
#include <limits>

namespace grader::model {
namespace {

glm::dmat3 inverseTranspose(const glm::dmat3& m) { return glm::inverse(glm::transpose(m)); }

/// A float shader's view of a double: beyond FLT_MAX it is infinite.
double asFloatRange(double v) {
  constexpr double kFloatMax = static_cast<double>(std::numeric_limits<float>::max());
  if (v > kFloatMax) return std::numeric_limits<double>::infinity();
  if (v < -kFloatMax) return -std::numeric_limits<double>::infinity();
  return v;
}

glm::dvec3 asFloatRange(const glm::dvec3& v) { return {asFloatRange(v.x), asFloatRange(v.y), asFloatRange(v.z)}; }

}  // namespace

const char* lightingModelName(LightingModel model) {
  switch (model) {
    case LightingModel::Lambert: return "lambert";
    case LightingModel::Phong: return "phong";
    case LightingModel::BlinnPhong: return "blinn-phong";
  }
  return "phong";
}

glm::dvec3 greyOf(const glm::dvec3& colour) { return glm::dvec3((colour.x + colour.y + colour.z) / 3.0); }

Light effectiveLight(const Scenario& scenario, const LightConstants& constants) {
  Light light = scenario.light;
  if (constants.position) light.position = *constants.position;
  if (constants.colour) light.colour = *constants.colour;
  else if (constants.greyColour) light.colour = greyOf(light.colour);
  if (constants.ambient) light.ambient = *constants.ambient;
  else if (constants.greyAmbient) light.ambient = greyOf(light.ambient);
  return light;
}

ObjectShader::ObjectShader(const ObjectPose& object, const Scenario& scenario, const ReferenceSettings& settings)
    : material_(object.material), settings_(settings) {
  const FaultSet& f = settings.faults;
  const glm::dmat4& view = scenario.view;
  const glm::dmat4& model = object.model;
  const glm::dmat4 modelView = view * model;

  positionMatrix_ = f.has(FaultId::PositionWithoutProjection) ? modelView
                    : f.has(FaultId::PositionWithoutView)     ? scenario.projection * model
                    : f.has(FaultId::PositionWithoutModel)    ? scenario.projection * view
                                                              : scenario.projection * modelView;

  lightingMatrix_ = f.has(FaultId::VertexInObjectSpace)    ? glm::dmat4(1.0)
                    : f.has(FaultId::VertexInWorldSpace)   ? model
                    : f.has(FaultId::VertexWithProjection) ? scenario.projection * modelView
                                                           : modelView;
  vertexW_ = f.has(FaultId::VertexAsDirection) ? 0.0 : 1.0;

  normalMatrix_ = f.has(FaultId::NormalNotTransformed)             ? glm::dmat3(1.0)
                  : f.has(FaultId::NormalMatrixNoInverseTranspose) ? glm::dmat3(modelView)
                  : f.has(FaultId::NormalMatrixFromModelOnly)      ? inverseTranspose(glm::dmat3(model))
                  : f.has(FaultId::NormalMatrixWrongOrder)         ? inverseTranspose(glm::dmat3(model * view))
                                                                   : inverseTranspose(glm::dmat3(modelView));

  Light light = effectiveLight(scenario, settings.constants);
  if (f.has(FaultId::LightColourIgnored)) light.colour = settings.rubricLight.colour;
  if (f.has(FaultId::AmbientLightIgnored)) light.ambient = settings.rubricLight.ambient;
  lightColour_ = f.has(FaultId::LightColourAndAmbientSwapped) ? light.ambient : light.colour;
  ambientLight_ = f.has(FaultId::LightColourAndAmbientSwapped) ? light.colour : light.ambient;

  const glm::dvec4 lightPoint(light.position, f.has(FaultId::LightAsDirection) ? 0.0 : 1.0);
  // The correct eye-space light: view * p for a scene light, p itself for a camera light.
  glm::dmat4 toEye = settings.lightSpace == LightSpace::World ? view : glm::dmat4(1.0);
  if (f.has(FaultId::LightNotInEyeSpace)) toEye = glm::dmat4(1.0);
  if (f.has(FaultId::LightTransformedTwice)) toEye = view * toEye;
  if (f.has(FaultId::LightTimesModel)) toEye = view * model;
  lightEye_ = glm::dvec3(toEye * lightPoint);
}

ShadedVertex ObjectShader::shade(glm::dvec3 position, glm::dvec3 normal) const {
  const FaultSet& f = settings_.faults;
  const Material& m = material_;
  ShadedVertex out;
  out.clipPosition = positionMatrix_ * glm::dvec4(position, 1.0);

  glm::dvec3 n = normalMatrix_ * normal;
  if (!f.has(FaultId::NormalNotNormalised)) n = glm::normalize(n);
  const glm::dvec3 vertex = glm::dvec3(lightingMatrix_ * glm::dvec4(position, vertexW_));
  glm::dvec3 l = f.has(FaultId::LightPositionAsL) ? lightEye_
                 : f.has(FaultId::LReversed)      ? vertex - lightEye_
                                                  : lightEye_ - vertex;
  if (!f.has(FaultId::LNotNormalised)) l = glm::normalize(l);

  if (!f.has(FaultId::NoAmbient)) out.ambient = ambientLight_ * m.ambient;
  const double nDotL = asFloatRange(glm::dot(l, n));
  if (nDotL > 0.0 || f.has(FaultId::NegativeDiffuse)) out.diffuse = asFloatRange(lightColour_ * m.diffuse * nDotL);

  const bool specular = settings_.model != LightingModel::Lambert && !f.has(FaultId::NoSpecular);
  // The fault "blinn-phong" is the half vector where Phong is asked; a Blinn-Phong reference has it already.
  const bool halfVector = (settings_.model == LightingModel::BlinnPhong) != f.has(FaultId::BlinnPhong);
  if (specular && nDotL >= 0.0) {
    const glm::dvec3 v = f.has(FaultId::VConstant)         ? glm::dvec3(0.0, 0.0, 1.0)
                         : f.has(FaultId::VNotNormalised) ? -vertex
                                                          : glm::normalize(-vertex);
    double s = 0.0;
    if (halfVector) {
      s = glm::dot(n, glm::normalize(l + v));
    } else {
      s = glm::dot(glm::reflect(f.has(FaultId::ReflectWrongSign) ? l : -l, n), v);
    }
    s = asFloatRange(s);
    const bool facing = s >= 0.0 || f.has(FaultId::NoRDotVCheck);
    if (facing && (m.shininess != 0.0 || f.has(FaultId::NoShininessZeroCheck))) {
      const glm::dvec3& colour = f.has(FaultId::SpecularUsesDiffuseColour) ? m.diffuse : m.specular;
      // GLSL's pow(x, y) is exp2(y * log2(x)) in Mesa: NaN for x < 0, as std::pow gives for a non-integer y.
      const double shine = s < 0.0 ? std::numeric_limits<double>::quiet_NaN() : std::pow(s, m.shininess);
      out.specular = asFloatRange(colour * lightColour_ * asFloatRange(shine));
    }
  }
  if (f.has(FaultId::LambertAndPhongSummed)) {
    out.ambient *= 2.0;
    out.diffuse *= 2.0;
  }
  return out;
}

ShadedVertex shadeVertex(glm::dvec3 position, glm::dvec3 normal, const ObjectPose& object,
                         const Scenario& scenario, const ReferenceSettings& settings) {
  return ObjectShader(object, scenario, settings).shade(position, normal);
}

std::vector<ShadedVertex> shadeScenario(const scene::HarnessScene& scene, const Scenario& scenario,
                                        const ReferenceSettings& settings) {
  std::vector<ShadedVertex> out;
  out.reserve(scene.vertexCount());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const scene::Mesh& mesh = scene.objects[o].mesh;
    const ObjectShader shader(scenario.objects[o], scenario, settings);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) out.push_back(shader.shade(mesh.positions[v], mesh.normals[v]));
  }
  return out;
}

VertexOutputs evaluateScenario(const scene::HarnessScene& scene, const Scenario& scenario,
                               const ReferenceSettings& settings) {
  VertexOutputs out;
  out.colour.reserve(scene.vertexCount());
  out.clipPosition.reserve(scene.vertexCount());
  for (const ShadedVertex& shaded : shadeScenario(scene, scenario, settings)) {
    out.colour.push_back(shaded.colour());
    out.clipPosition.push_back(shaded.clipPosition);
  }
  return out;
}

std::vector<VertexOutputs> simulateShader(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                          const ReferenceSettings& settings) {
  std::vector<VertexOutputs> outputs;
  for (const Scenario& s : scenarios) {
    VertexOutputs o = evaluateScenario(scene, s, settings);
    for (glm::dvec3& c : o.colour) c = glm::dvec3(glm::vec3(c));
    for (glm::dvec4& p : o.clipPosition) p = glm::dvec4(glm::vec4(p));
    outputs.push_back(std::move(o));
  }
  return outputs;
}

}  // namespace grader::model
