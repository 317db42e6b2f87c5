#include "grader/model/faults.h"

#include <array>
#include <utility>

namespace grader::model {
namespace {

constexpr std::array<std::pair<FaultId, std::string_view>, kFaultCount> kKeys{{
    {FaultId::NormalNotTransformed, "normal-not-transformed"},
    {FaultId::NormalMatrixNoInverseTranspose, "normal-matrix-no-inverse-transpose"},
    {FaultId::NormalMatrixFromModelOnly, "normal-matrix-from-tg-only"},
    {FaultId::NormalMatrixWrongOrder, "normal-matrix-wrong-order"},
    {FaultId::NormalNotNormalised, "normal-not-normalised"},
    {FaultId::LightNotInEyeSpace, "light-not-in-eye-space"},
    {FaultId::LightTransformedTwice, "light-transformed-twice"},
    {FaultId::LightTimesModel, "light-times-tg"},
    {FaultId::LightAsDirection, "light-w-zero"},
    {FaultId::LightPositionAsL, "l-is-light-position"},
    {FaultId::LReversed, "l-reversed"},
    {FaultId::LNotNormalised, "l-not-normalised"},
    {FaultId::VertexInObjectSpace, "vertex-in-object-space"},
    {FaultId::VertexInWorldSpace, "vertex-in-world-space"},
    {FaultId::VertexWithProjection, "vertex-with-projection"},
    {FaultId::VertexAsDirection, "vertex-w-zero"},
    {FaultId::NoAmbient, "no-ambient"},
    {FaultId::LambertAndPhongSummed, "lambert-and-phong-summed"},
    {FaultId::NoSpecular, "no-specular"},
    {FaultId::NegativeDiffuse, "negative-diffuse"},
    {FaultId::NoShininessZeroCheck, "no-shininess-zero-check"},
    {FaultId::NoRDotVCheck, "no-r-dot-v-check"},
    {FaultId::ReflectWrongSign, "reflect-wrong-sign"},
    {FaultId::VNotNormalised, "v-not-normalised"},
    {FaultId::VConstant, "v-constant"},
    {FaultId::SpecularUsesDiffuseColour, "specular-uses-diffuse-colour"},
    {FaultId::BlinnPhong, "blinn-phong"},
    {FaultId::LightColourIgnored, "light-colour-ignored"},
    {FaultId::AmbientLightIgnored, "ambient-light-ignored"},
    {FaultId::LightColourAndAmbientSwapped, "light-colour-and-ambient-swapped"},
    {FaultId::PositionWithoutProjection, "position-without-proj"},
    {FaultId::PositionWithoutView, "position-without-view"},
    {FaultId::PositionWithoutModel, "position-without-tg"},
}};

}  // namespace

std::string_view faultKey(FaultId fault) { return kKeys[static_cast<std::size_t>(fault)].second; }

std::optional<FaultId> parseFaultKey(std::string_view key) {
  for (const auto& [fault, k] : kKeys)
    if (k == key) return fault;
  return std::nullopt;
}

std::vector<FaultId> allFaults() {
  std::vector<FaultId> faults;
  for (const auto& entry : kKeys) faults.push_back(entry.first);
  return faults;
}

bool affectsPositionOnly(FaultId fault) {
  return fault == FaultId::PositionWithoutProjection || fault == FaultId::PositionWithoutView ||
         fault == FaultId::PositionWithoutModel;
}

std::vector<FaultId> FaultSet::list() const {
  std::vector<FaultId> faults;
  for (std::size_t i = 0; i < kFaultCount; ++i)
    if (bits_.test(i)) faults.push_back(static_cast<FaultId>(i));
  return faults;
}

}  // namespace grader::model
