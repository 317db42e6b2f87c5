#include "grader/model/lighting_model.h"

#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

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
    : material_(settings.faults.has(FaultId::MaterialsConstant) ? settings.constantMaterial : object.material),
      settings_(settings) {
  const FaultSet& f = settings.faults;
  perFragmentFault_ = f.intersects(perFragmentFaults());
  const glm::dmat4& view = scenario.view;
  const glm::dmat4& proj = scenario.projection;
  const glm::dmat4& model = object.model;
  const glm::dmat4 modelView = view * model;

  positionMatrix_ = f.has(FaultId::PositionWithoutProjection)  ? modelView
                    : f.has(FaultId::PositionWithoutView)      ? proj * model
                    : f.has(FaultId::PositionWithoutModel)     ? proj * view
                    : f.has(FaultId::PositionWrongOrder)       ? model * view * proj
                    : f.has(FaultId::PositionViewModelSwapped) ? proj * model * view
                    : f.has(FaultId::PositionRowVector)        ? glm::transpose(proj * modelView)
                                                               : proj * modelView;

  lightingMatrix_ = f.has(FaultId::VertexInObjectSpace)    ? glm::dmat4(1.0)
                    : f.has(FaultId::VertexInWorldSpace)   ? model
                    : f.has(FaultId::VertexWithProjection) ? proj * modelView
                    : f.has(FaultId::VertexRowVector)      ? glm::transpose(modelView)
                    : f.has(FaultId::VertexWrongOrder)     ? model * view
                                                           : modelView;
  vertexW_ = f.has(FaultId::VertexAsDirection) ? 0.0 : 1.0;

  const glm::dmat3 mv3(modelView);
  normalMatrix_ = f.has(FaultId::NormalNotTransformed)                      ? glm::dmat3(1.0)
                  : f.has(FaultId::NormalMatrixNoInverseTranspose)          ? mv3
                  : f.has(FaultId::NormalMatrixFromModelOnly)               ? inverseTranspose(glm::dmat3(model))
                  : f.has(FaultId::NormalMatrixWrongOrder)                  ? inverseTranspose(glm::dmat3(model * view))
                  : f.has(FaultId::NormalMatrixInverseOnly)                 ? glm::inverse(mv3)
                  : f.has(FaultId::NormalMatrixTransposeOnly)               ? glm::transpose(mv3)
                  : f.has(FaultId::NormalMatrixFromViewOnly)                ? inverseTranspose(glm::dmat3(view))
                  : f.has(FaultId::NormalMatrixFromModelNoInverseTranspose) ? glm::dmat3(model)
                                                                            : inverseTranspose(mv3);
  if (f.has(FaultId::NormalRowVector)) normalMatrix_ = glm::transpose(normalMatrix_);
  if (f.has(FaultId::NormalReversed)) normalMatrix_ = -normalMatrix_;

  Light light = effectiveLight(scenario, settings.constants);
  if (f.has(FaultId::LightColourIgnored)) light.colour = settings.rubricLight.colour;
  if (f.has(FaultId::AmbientLightIgnored)) light.ambient = settings.rubricLight.ambient;
  const glm::dvec3 lightColour = f.has(FaultId::LightColourAndAmbientSwapped) ? light.ambient : light.colour;
  const glm::dvec3 ambientLight = f.has(FaultId::LightColourAndAmbientSwapped) ? light.colour : light.ambient;

  // Each term's light and material: the right one, or the variant a fault at that point puts there.
  const auto variant = [&f](const glm::dvec3& right, std::initializer_list<std::pair<FaultId, glm::dvec3>> variants) {
    for (const auto& [fault, value] : variants)
      if (f.has(fault)) return value;
    return right;
  };
  const Material& m = material_;
  const glm::dvec3 none(1.0);
  ambientTerm_ = variant(ambientLight, {{FaultId::AmbientUsesLightColour, lightColour},
                                        {FaultId::AmbientTimesLightColour, ambientLight * lightColour}}) *
                 variant(m.ambient, {{FaultId::AmbientUsesDiffuseMaterial, m.diffuse},
                                     {FaultId::AmbientUsesSpecularMaterial, m.specular},
                                     {FaultId::AmbientWithoutMaterial, none}});
  diffuseColour_ = variant(lightColour, {{FaultId::DiffuseWithoutLightColour, none},
                                         {FaultId::DiffuseUsesAmbientLight, ambientLight}}) *
                   variant(m.diffuse, {{FaultId::DiffuseUsesAmbientMaterial, m.ambient},
                                       {FaultId::DiffuseUsesSpecularMaterial, m.specular},
                                       {FaultId::DiffuseWithoutMaterial, none}});
  specularColour_ = variant(lightColour, {{FaultId::SpecularWithoutLightColour, none},
                                          {FaultId::SpecularUsesAmbientLight, ambientLight}}) *
                    variant(m.specular, {{FaultId::SpecularUsesAmbientMaterial, m.ambient},
                                         {FaultId::SpecularUsesDiffuseColour, m.diffuse},
                                         {FaultId::SpecularWithoutMaterial, none}});

  const glm::dvec4 lightPoint(light.position, f.has(FaultId::LightAsDirection) ? 0.0 : 1.0);
  // The correct eye-space light: view * p for a scene light, p itself for a camera light.
  glm::dmat4 toEye = settings.lightSpace == LightSpace::World ? view : glm::dmat4(1.0);
  if (f.has(FaultId::LightNotInEyeSpace)) toEye = glm::dmat4(1.0);
  if (f.has(FaultId::LightTransformedTwice)) toEye = view * toEye;
  if (f.has(FaultId::LightTimesModel)) toEye = view * model;
  if (f.has(FaultId::LightRowVector)) toEye = glm::transpose(toEye);
  if (f.has(FaultId::LightTimesInverseView)) toEye = glm::inverse(view);
  if (f.has(FaultId::LightTimesProjection)) toEye = proj * toEye;
  lightEye_ = glm::dvec3(toEye * lightPoint);
}

namespace {

/// GLSL's pow(x, y) is exp2(y * log2(x)) in Mesa: NaN for x < 0, as std::pow gives for a non-integer y.
double glslPow(double x, double y) { return x < 0.0 ? std::numeric_limits<double>::quiet_NaN() : std::pow(x, y); }

}  // namespace

ObjectShader::Surface ObjectShader::surface(glm::dvec3 position, glm::dvec3 normal) const {
  const FaultSet& f = settings_.faults;
  Surface out;
  out.clipPosition = positionMatrix_ * glm::dvec4(position, 1.0);
  out.n = normalMatrix_ * normal;
  if (!f.has(FaultId::NormalNotNormalised)) out.n = glm::normalize(out.n);
  const glm::dvec3 vertex = glm::dvec3(lightingMatrix_ * glm::dvec4(position, vertexW_));
  out.l = f.has(FaultId::LightPositionAsL) ? lightEye_
          : f.has(FaultId::LReversed)      ? vertex - lightEye_
                                           : lightEye_ - vertex;
  if (!f.has(FaultId::LNotNormalised)) out.l = glm::normalize(out.l);
  out.v = f.has(FaultId::VConstant)        ? glm::dvec3(0.0, 0.0, 1.0)
          : f.has(FaultId::VNotNormalised) ? -vertex
          : f.has(FaultId::VReversed)      ? glm::normalize(vertex)
                                           : glm::normalize(-vertex);
  return out;
}

ShadedVertex ObjectShader::shade(glm::dvec3 position, glm::dvec3 normal) const {
  return light(surface(position, normal));
}

ShadedVertex ObjectShader::shade(const scene::Mesh& mesh, std::size_t v) const {
  const FaultSet& f = settings_.faults;
  if (mesh.interpolated.empty() || !(perFragmentFault_ || settings_.normalNormalisedPerVertex))
    return shade(mesh.positions[v], mesh.normals[v]);
  const scene::Interpolated& sample = mesh.interpolated[v];
  const glm::dvec3& w = sample.weights;
  if (f.has(FaultId::LightingPerVertex)) {
    // Gouraud shading: the vertex shader lights its corners and the GL interpolates the colours.
    ShadedVertex out;
    out.cosNL = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 3; ++c) {
      const ShadedVertex corner = shade(sample.positions[c], sample.normals[c]);
      out.ambient += w[c] * corner.ambient;
      out.diffuse += w[c] * corner.diffuse;
      out.specular += w[c] * corner.specular;
      out.clipPosition += w[c] * corner.clipPosition;
      // The corner nearest an edge of a condition decides whether a float shader may land elsewhere.
      if (!(std::abs(corner.cosNL) >= std::abs(out.cosNL))) out.cosNL = corner.cosNL;
    }
    return out;
  }
  // A vector the vertex shader normalised and the GL interpolated: the fragment shader sees the weighted sum of
  // unit vectors, shorter than 1 and (when not normalised again) pointing a little elsewhere.
  Surface at = surface(mesh.positions[v], mesh.normals[v]);
  std::array<Surface, 3> corners;
  for (int c = 0; c < 3; ++c) corners[c] = surface(sample.positions[c], sample.normals[c]);
  const auto interpolated = [&](glm::dvec3 Surface::*member) {
    glm::dvec3 sum(0.0);
    for (int c = 0; c < 3; ++c) sum += w[c] * (corners[c].*member);
    return sum;
  };
  if (f.has(FaultId::NormalNotRenormalised)) at.n = interpolated(&Surface::n);
  else if (settings_.normalNormalisedPerVertex && !f.has(FaultId::NormalNotNormalised))
    at.n = glm::normalize(interpolated(&Surface::n));
  if (f.has(FaultId::LInterpolated)) at.l = glm::normalize(interpolated(&Surface::l));
  if (f.has(FaultId::LInterpolatedNotRenormalised)) at.l = interpolated(&Surface::l);
  if (f.has(FaultId::VInterpolated)) at.v = glm::normalize(interpolated(&Surface::v));
  return light(at);
}

ShadedVertex ObjectShader::light(const Surface& at) const {
  const FaultSet& f = settings_.faults;
  const Material& m = material_;
  ShadedVertex out;
  out.clipPosition = at.clipPosition;
  const glm::dvec3& n = at.n;
  const glm::dvec3& l = at.l;

  if (!f.has(FaultId::NoAmbient)) out.ambient = ambientTerm_;
  const double nDotL = asFloatRange(glm::dot(l, n));
  const bool diffuseBranch = f.has(FaultId::NegativeDiffuse) || f.has(FaultId::DiffuseAbs) ? true
                             : f.has(FaultId::DiffuseConditionInverted)                    ? nDotL < 0.0
                                                                                           : nDotL > 0.0;
  if (diffuseBranch) out.diffuse = asFloatRange(diffuseColour_ * (f.has(FaultId::DiffuseAbs) ? std::abs(nDotL) : nDotL));

  const bool specular = settings_.model != LightingModel::Lambert && !f.has(FaultId::NoSpecular);
  // The fault "blinn-phong" is the half vector where Phong is asked; a Blinn-Phong reference has it already.
  const bool halfVector = (settings_.model == LightingModel::BlinnPhong) != f.has(FaultId::BlinnPhong);
  const double lengths = glm::length(n) * glm::length(l);
  // NaN where N or L has no direction (a light at the vertex, normalize(0)): such a vertex is on no edge.
  out.cosNL = lengths > 0.0 ? glm::dot(n, l) / lengths : std::numeric_limits<double>::quiet_NaN();
  bool specularBranch = false;   // the highlight is added: every condition holds
  bool specularReached = false;  // the specular is computed: the conditions on N.L and the shininess hold
  if (specular && (nDotL >= 0.0 || f.has(FaultId::SpecularWithoutNDotLCheck))) {
    specularReached = m.shininess != 0.0 || f.has(FaultId::NoShininessZeroCheck);
    const glm::dvec3& v = at.v;
    double s = 0.0;
    if (halfVector) {
      s = glm::dot(n, glm::normalize(l + v));
    } else {
      s = glm::dot(glm::reflect(f.has(FaultId::ReflectWrongSign) ? l : -l, n), v);
    }
    s = asFloatRange(s);
    if (f.has(FaultId::SpecularAbs)) s = std::abs(s);
    // max(dot(R, V), 0.0) instead of the check: the same for pow(x, matshin), not for pow(matshin, x).
    const bool facing = s >= 0.0 || f.has(FaultId::NoRDotVCheck) || f.has(FaultId::PowArgumentsSwappedClamped);
    if (facing && (m.shininess != 0.0 || f.has(FaultId::NoShininessZeroCheck))) {
      specularBranch = true;
      const double shine = f.has(FaultId::PowArgumentsSwapped)          ? glslPow(m.shininess, s)
                           : f.has(FaultId::PowArgumentsSwappedClamped) ? glslPow(m.shininess, std::max(s, 0.0))
                           : f.has(FaultId::ExponentDoubled)   ? glslPow(s, 2.0 * m.shininess)
                           : f.has(FaultId::ExponentHalved)    ? glslPow(s, 0.5 * m.shininess)
                           : f.has(FaultId::ExponentIgnored)   ? s
                                                               : glslPow(s, m.shininess);
      out.specular = asFloatRange(specularColour_ * asFloatRange(shine));
      if (f.has(FaultId::SpecularTimesNDotL)) out.specular = asFloatRange(out.specular * nDotL);
    }
  }
  if (f.has(FaultId::LambertAndPhongSummed)) {
    out.ambient *= 2.0;
    out.diffuse *= 2.0;
  }
  if (f.has(FaultId::AmbientTwice)) out.ambient *= 2.0;
  // `=` where `+=` was meant: the assigned term replaces what was there before it.
  if ((f.has(FaultId::OnlySpecularTerm) && diffuseBranch) || (f.has(FaultId::SpecularReplacesColour) && specularBranch) ||
      (f.has(FaultId::SpecularReplacesLitColour) && specularReached)) {
    out.ambient = glm::dvec3(0.0);
    out.diffuse = glm::dvec3(0.0);
  }
  if (f.has(FaultId::DiffuseReplacesAmbient) && diffuseBranch) out.ambient = glm::dvec3(0.0);
  // An early return before any colour where the face is turned away: black, not the ambient.
  if (f.has(FaultId::BackFacesBlack) && nDotL < 0.0) out = ShadedVertex{{}, {}, {}, out.clipPosition, out.cosNL};
  return out;
}

std::vector<ReferenceSettings> correctVariants(const ReferenceSettings& settings) {
  std::vector<ReferenceSettings> variants{settings};
  if (settings.perFragment) {
    variants.push_back(settings);
    variants.back().normalNormalisedPerVertex = !settings.normalNormalisedPerVertex;
  }
  return variants;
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
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) out.push_back(shader.shade(mesh, v));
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
