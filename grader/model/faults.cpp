#include "grader/model/faults.h"

#include <algorithm>
#include <array>
#include <utility>

namespace grader::model {
namespace {

struct Row {
  FaultId id;
  std::string_view key;
  FaultFamily family;
  MutationPoint point;
};

constexpr std::array<Row, kFaultCount> kRows{{
    {FaultId::NormalNotTransformed, "normal-not-transformed", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalMatrixNoInverseTranspose, "normal-matrix-no-inverse-transpose", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalMatrixFromModelOnly, "normal-matrix-from-tg-only", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalMatrixWrongOrder, "normal-matrix-wrong-order", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalNotNormalised, "normal-not-normalised", FaultFamily::NormalMatrix, MutationPoint::NormalNormalise},
    {FaultId::LightNotInEyeSpace, "light-not-in-eye-space", FaultFamily::Light, MutationPoint::LightTransform},
    {FaultId::LightTransformedTwice, "light-transformed-twice", FaultFamily::Light, MutationPoint::LightTransform},
    {FaultId::LightTimesModel, "light-times-tg", FaultFamily::Light, MutationPoint::LightTransform},
    {FaultId::LightAsDirection, "light-w-zero", FaultFamily::Light, MutationPoint::LightW},
    {FaultId::LightPositionAsL, "l-is-light-position", FaultFamily::Direction, MutationPoint::LFormula},
    {FaultId::LReversed, "l-reversed", FaultFamily::Direction, MutationPoint::LFormula},
    {FaultId::LNotNormalised, "l-not-normalised", FaultFamily::Direction, MutationPoint::LNormalise},
    {FaultId::VertexInObjectSpace, "vertex-in-object-space", FaultFamily::Vertex, MutationPoint::VertexSpace},
    {FaultId::VertexInWorldSpace, "vertex-in-world-space", FaultFamily::Vertex, MutationPoint::VertexSpace},
    {FaultId::VertexWithProjection, "vertex-with-projection", FaultFamily::Vertex, MutationPoint::VertexSpace},
    {FaultId::VertexAsDirection, "vertex-w-zero", FaultFamily::Vertex, MutationPoint::VertexW},
    {FaultId::NoAmbient, "no-ambient", FaultFamily::Combination, MutationPoint::AmbientTerm},
    {FaultId::LambertAndPhongSummed, "lambert-and-phong-summed", FaultFamily::Combination, MutationPoint::Combination},
    {FaultId::NoSpecular, "no-specular", FaultFamily::Combination, MutationPoint::SpecularTerm},
    {FaultId::NegativeDiffuse, "negative-diffuse", FaultFamily::Condition, MutationPoint::DiffuseCondition},
    {FaultId::NoShininessZeroCheck, "no-shininess-zero-check", FaultFamily::Condition, MutationPoint::SpecularShininessZero},
    {FaultId::NoRDotVCheck, "no-r-dot-v-check", FaultFamily::Condition, MutationPoint::SpecularRDotV},
    {FaultId::ReflectWrongSign, "reflect-wrong-sign", FaultFamily::Direction, MutationPoint::Reflect},
    {FaultId::VNotNormalised, "v-not-normalised", FaultFamily::Direction, MutationPoint::V},
    {FaultId::VConstant, "v-constant", FaultFamily::Direction, MutationPoint::V},
    {FaultId::SpecularUsesDiffuseColour, "specular-uses-diffuse-colour", FaultFamily::Material, MutationPoint::SpecularMaterial},
    {FaultId::BlinnPhong, "blinn-phong", FaultFamily::Direction, MutationPoint::HalfVector},
    {FaultId::LightColourIgnored, "light-colour-ignored", FaultFamily::LightColour, MutationPoint::LightSources},
    {FaultId::AmbientLightIgnored, "ambient-light-ignored", FaultFamily::LightColour, MutationPoint::LightSources},
    {FaultId::LightColourAndAmbientSwapped, "light-colour-and-ambient-swapped", FaultFamily::LightColour, MutationPoint::LightSources},
    {FaultId::PositionWithoutProjection, "position-without-proj", FaultFamily::Position, MutationPoint::Position},
    {FaultId::PositionWithoutView, "position-without-view", FaultFamily::Position, MutationPoint::Position},
    {FaultId::PositionWithoutModel, "position-without-tg", FaultFamily::Position, MutationPoint::Position},
    {FaultId::NormalNotRenormalised, "normal-not-renormalised", FaultFamily::Stage, MutationPoint::NormalNormalise},
    {FaultId::LInterpolated, "l-interpolated", FaultFamily::Stage, MutationPoint::LNormalise},
    {FaultId::LInterpolatedNotRenormalised, "l-interpolated-not-renormalised", FaultFamily::Stage, MutationPoint::LNormalise},
    {FaultId::VInterpolated, "v-interpolated", FaultFamily::Stage, MutationPoint::V},
    {FaultId::LightingPerVertex, "lighting-per-vertex", FaultFamily::Stage, MutationPoint::Stage},
    {FaultId::MaterialsConstant, "materials-constant", FaultFamily::Material, MutationPoint::Materials},
    {FaultId::NormalMatrixInverseOnly, "normal-matrix-inverse-only", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalMatrixTransposeOnly, "normal-matrix-transpose-only", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalMatrixFromViewOnly, "normal-matrix-from-view-only", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalMatrixFromModelNoInverseTranspose, "normal-matrix-mat3-tg", FaultFamily::NormalMatrix, MutationPoint::NormalMatrix},
    {FaultId::NormalRowVector, "normal-row-vector", FaultFamily::NormalMatrix, MutationPoint::NormalProduct},
    {FaultId::NormalReversed, "normal-reversed", FaultFamily::NormalMatrix, MutationPoint::NormalSign},
    {FaultId::LightRowVector, "light-row-vector", FaultFamily::Light, MutationPoint::LightTransform},
    {FaultId::LightTimesInverseView, "light-times-inverse-view", FaultFamily::Light, MutationPoint::LightTransform},
    {FaultId::LightTimesProjection, "light-times-proj", FaultFamily::Light, MutationPoint::LightTransform},
    {FaultId::VertexRowVector, "vertex-row-vector", FaultFamily::Vertex, MutationPoint::VertexSpace},
    {FaultId::VertexWrongOrder, "vertex-wrong-order", FaultFamily::Vertex, MutationPoint::VertexSpace},
    {FaultId::AmbientUsesDiffuseMaterial, "ambient-uses-matdiff", FaultFamily::Material, MutationPoint::AmbientMaterial},
    {FaultId::AmbientUsesSpecularMaterial, "ambient-uses-matspec", FaultFamily::Material, MutationPoint::AmbientMaterial},
    {FaultId::AmbientWithoutMaterial, "ambient-without-material", FaultFamily::Material, MutationPoint::AmbientMaterial},
    {FaultId::DiffuseUsesAmbientMaterial, "diffuse-uses-matamb", FaultFamily::Material, MutationPoint::DiffuseMaterial},
    {FaultId::DiffuseUsesSpecularMaterial, "diffuse-uses-matspec", FaultFamily::Material, MutationPoint::DiffuseMaterial},
    {FaultId::DiffuseWithoutMaterial, "diffuse-without-material", FaultFamily::Material, MutationPoint::DiffuseMaterial},
    {FaultId::SpecularUsesAmbientMaterial, "specular-uses-matamb", FaultFamily::Material, MutationPoint::SpecularMaterial},
    {FaultId::SpecularWithoutMaterial, "specular-without-material", FaultFamily::Material, MutationPoint::SpecularMaterial},
    {FaultId::AmbientUsesLightColour, "ambient-uses-light-colour", FaultFamily::LightColour, MutationPoint::AmbientLight},
    {FaultId::AmbientTimesLightColour, "ambient-times-light-colour", FaultFamily::LightColour, MutationPoint::AmbientLight},
    {FaultId::DiffuseWithoutLightColour, "diffuse-without-light-colour", FaultFamily::LightColour, MutationPoint::DiffuseLight},
    {FaultId::DiffuseUsesAmbientLight, "diffuse-uses-ambient-light", FaultFamily::LightColour, MutationPoint::DiffuseLight},
    {FaultId::SpecularWithoutLightColour, "specular-without-light-colour", FaultFamily::LightColour, MutationPoint::SpecularLight},
    {FaultId::SpecularUsesAmbientLight, "specular-uses-ambient-light", FaultFamily::LightColour, MutationPoint::SpecularLight},
    {FaultId::SpecularReplacesColour, "specular-replaces-colour", FaultFamily::Combination, MutationPoint::Combination},
    {FaultId::SpecularReplacesLitColour, "specular-replaces-lit-colour", FaultFamily::Combination, MutationPoint::Combination},
    {FaultId::DiffuseReplacesAmbient, "diffuse-replaces-ambient", FaultFamily::Combination, MutationPoint::AmbientTerm},
    {FaultId::OnlySpecularTerm, "only-specular-term", FaultFamily::Combination, MutationPoint::Combination},
    {FaultId::AmbientTwice, "ambient-twice", FaultFamily::Combination, MutationPoint::Combination},
    {FaultId::DiffuseAbs, "diffuse-abs", FaultFamily::Condition, MutationPoint::DiffuseCondition},
    {FaultId::DiffuseConditionInverted, "diffuse-condition-inverted", FaultFamily::Condition, MutationPoint::DiffuseCondition},
    {FaultId::SpecularAbs, "specular-abs", FaultFamily::Condition, MutationPoint::SpecularRDotV},
    {FaultId::SpecularWithoutNDotLCheck, "specular-without-n-dot-l-check", FaultFamily::Condition, MutationPoint::SpecularNDotL},
    {FaultId::SpecularTimesNDotL, "specular-times-n-dot-l", FaultFamily::Condition, MutationPoint::SpecularNDotL},
    {FaultId::BackFacesBlack, "back-faces-black", FaultFamily::Condition, MutationPoint::EarlyReturn},
    {FaultId::PowArgumentsSwapped, "pow-arguments-swapped", FaultFamily::Exponent, MutationPoint::Exponent},
    {FaultId::PowArgumentsSwappedClamped, "pow-arguments-swapped-clamped", FaultFamily::Exponent, MutationPoint::Exponent},
    {FaultId::ExponentDoubled, "exponent-doubled", FaultFamily::Exponent, MutationPoint::Exponent},
    {FaultId::ExponentHalved, "exponent-halved", FaultFamily::Exponent, MutationPoint::Exponent},
    {FaultId::ExponentIgnored, "exponent-ignored", FaultFamily::Exponent, MutationPoint::Exponent},
    {FaultId::VReversed, "v-reversed", FaultFamily::Direction, MutationPoint::V},
    {FaultId::PositionWrongOrder, "position-wrong-order", FaultFamily::Position, MutationPoint::Position},
    {FaultId::PositionViewModelSwapped, "position-proj-tg-view", FaultFamily::Position, MutationPoint::Position},
    {FaultId::PositionRowVector, "position-row-vector", FaultFamily::Position, MutationPoint::Position},
}};

constexpr bool rowsInIdOrder() {
  for (std::size_t i = 0; i < kRows.size(); ++i)
    if (static_cast<std::size_t>(kRows[i].id) != i) return false;
  return true;
}
static_assert(rowsInIdOrder(), "kRows must list every FaultId in declaration order");

/// Faults seen in real students' submissions of the lab (public repositories of the course).
constexpr std::array kObserved{
    FaultId::NormalNotTransformed, FaultId::NormalNotNormalised, FaultId::LightNotInEyeSpace,
    FaultId::LightTransformedTwice, FaultId::LightTimesModel, FaultId::LightAsDirection,
    FaultId::LightPositionAsL, FaultId::LNotNormalised, FaultId::VertexInObjectSpace,
    FaultId::LambertAndPhongSummed, FaultId::PositionWithoutProjection, FaultId::NormalNotRenormalised,
};

constexpr std::array<std::pair<FaultFamily, std::string_view>, 11> kFamilies{{
    {FaultFamily::NormalMatrix, "normal-matrix"},
    {FaultFamily::Light, "light"},
    {FaultFamily::Direction, "direction"},
    {FaultFamily::Vertex, "vertex"},
    {FaultFamily::Material, "material"},
    {FaultFamily::LightColour, "light-colour"},
    {FaultFamily::Combination, "combination"},
    {FaultFamily::Condition, "condition"},
    {FaultFamily::Exponent, "exponent"},
    {FaultFamily::Position, "position"},
    {FaultFamily::Stage, "stage"},
}};

}  // namespace

std::string_view faultKey(FaultId fault) { return kRows[static_cast<std::size_t>(fault)].key; }

std::optional<FaultId> parseFaultKey(std::string_view key) {
  for (const Row& row : kRows)
    if (row.key == key) return row.id;
  return std::nullopt;
}

std::vector<FaultId> allFaults() {
  std::vector<FaultId> faults;
  for (const Row& row : kRows) faults.push_back(row.id);
  return faults;
}

FaultInfo faultInfo(FaultId fault) {
  const Row& row = kRows[static_cast<std::size_t>(fault)];
  const bool observed = std::find(kObserved.begin(), kObserved.end(), fault) != kObserved.end();
  return {row.family, row.point, static_cast<std::size_t>(fault) >= kCatalogueFaultCount, observed};
}

std::string_view familyKey(FaultFamily family) {
  for (const auto& [f, key] : kFamilies)
    if (f == family) return key;
  return "";
}

std::vector<FaultFamily> allFamilies() {
  std::vector<FaultFamily> families;
  for (const auto& entry : kFamilies) families.push_back(entry.first);
  return families;
}

bool perFragmentOnly(FaultId fault) { return faultInfo(fault).family == FaultFamily::Stage; }

bool affectsPositionOnly(FaultId fault) { return faultInfo(fault).point == MutationPoint::Position; }

const FaultSet& perFragmentFaults() {
  static const FaultSet faults = [] {
    FaultSet set;
    for (const Row& row : kRows)
      if (row.family == FaultFamily::Stage) set.add(row.id);
    return set;
  }();
  return faults;
}

std::vector<FaultId> FaultSet::list() const {
  std::vector<FaultId> faults;
  for (std::size_t i = 0; i < kFaultCount; ++i)
    if (bits_.test(i)) faults.push_back(static_cast<FaultId>(i));
  return faults;
}

}  // namespace grader::model
