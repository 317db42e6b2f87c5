#pragma once
/// The fault catalogue's switches: each FaultId turns one classic mistake on in the CPU reference model.
/// Ids are stable (they name faults in reports, rubrics and goldens); texts for people live in
/// grader/diagnose/ (the catalogue), not here.

#include <bitset>
#include <optional>
#include <string_view>
#include <vector>

namespace grader::model {

enum class FaultId {
  // The normal.
  NormalNotTransformed,           ///< N = normal: left in model space
  NormalMatrixNoInverseTranspose, ///< N = mat3(view*TG) * normal
  NormalMatrixFromModelOnly,      ///< N = inverse(transpose(mat3(TG))) * normal: world space, mixed with eye-space L
  NormalMatrixWrongOrder,         ///< N = inverse(transpose(mat3(TG*view))) * normal
  NormalNotNormalised,            ///< N = NormalMatrix * normal, no normalize()
  // The light.
  LightNotInEyeSpace,             ///< a world-space light used as if in eye space: no view
  LightTransformedTwice,          ///< view applied once too often (an eye-space light multiplied by view)
  LightTimesModel,                ///< view * TG * posFocus: the light moved with the object
  LightAsDirection,               ///< view * vec4(posFocus, 0.0): w = 0 drops the camera's translation
  LightPositionAsL,               ///< L = normalize(focusSCO): the light's position, not light minus vertex
  LReversed,                      ///< L = vertex - light
  LNotNormalised,                 ///< L = focusSCO - vertexSCO, no normalize()
  // The vertex used for lighting.
  VertexInObjectSpace,            ///< vertexSCO = vec4(vertex, 1.0)
  VertexInWorldSpace,             ///< vertexSCO = TG * vec4(vertex, 1.0)
  VertexWithProjection,           ///< vertexSCO = proj * view * TG * vec4(vertex, 1.0)
  VertexAsDirection,              ///< vertexSCO = view * TG * vec4(vertex, 0.0)
  // The terms.
  NoAmbient,                      ///< the ambient term is missing
  LambertAndPhongSummed,          ///< fcolor = Lambert(...) + Phong(...): ambient and diffuse counted twice
  NoSpecular,                     ///< Lambert only: the specular term is missing
  NegativeDiffuse,                ///< no dot(N,L) > 0 check: faces turned away get negative diffuse
  NoShininessZeroCheck,           ///< pow(x, 0) = 1: full specular where matshin == 0
  NoRDotVCheck,                   ///< no dot(R,V) < 0 check: pow of a negative number, NaN in Mesa
  ReflectWrongSign,               ///< R = reflect(L, N) instead of reflect(-L, N)
  VNotNormalised,                 ///< V = -vertexSCO.xyz, no normalize()
  VConstant,                      ///< V = (0, 0, 1) everywhere
  SpecularUsesDiffuseColour,      ///< matdiff in the specular term instead of matspec
  BlinnPhong,                     ///< the half vector: pow(dot(N, normalize(L+V)), n). A model, not a bug
  // Light colour and ambient light.
  LightColourIgnored,             ///< the light colour stays at the lab's value whatever colFocus is
  AmbientLightIgnored,            ///< the ambient light stays at the lab's value whatever llumAmbient is
  LightColourAndAmbientSwapped,   ///< colFocus where llumAmbient belongs and the other way round
  // gl_Position.
  PositionWithoutProjection,      ///< gl_Position = view * TG * vertex
  PositionWithoutView,            ///< gl_Position = proj * TG * vertex
  PositionWithoutModel,           ///< gl_Position = proj * view * vertex
};
inline constexpr std::size_t kFaultCount = 33;

/// "normal-matrix-no-inverse-transpose": stable, kebab-case.
std::string_view faultKey(FaultId fault);
std::optional<FaultId> parseFaultKey(std::string_view key);
std::vector<FaultId> allFaults();

/// True for faults that change gl_Position only; the others change the colour only.
bool affectsPositionOnly(FaultId fault);

/// A set of faults switched on at once (none: the correct model).
class FaultSet {
 public:
  FaultSet() = default;
  FaultSet(std::initializer_list<FaultId> faults) {
    for (FaultId f : faults) add(f);
  }
  void add(FaultId f) { bits_.set(static_cast<std::size_t>(f)); }
  bool has(FaultId f) const { return bits_.test(static_cast<std::size_t>(f)); }
  bool empty() const { return bits_.none(); }
  std::size_t size() const { return bits_.count(); }
  std::vector<FaultId> list() const;
  bool operator==(const FaultSet& other) const = default;

 private:
  std::bitset<kFaultCount> bits_;
};

}  // namespace grader::model
