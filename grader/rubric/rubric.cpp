#include "grader/rubric/rubric.h"

#include "grader/scene/fragment_samples.h"

#include <algorithm>

#include "grader/scene/scenarios.h"

namespace grader::rubric {
namespace {

struct RoleInfo {
  Role role;
  const char* key;
  const char* description;
};

constexpr std::array<RoleInfo, kRoleCount> kRoles{{
    {Role::Position, "position", "vertex position input"},
    {Role::Normal, "normal", "vertex normal input"},
    {Role::MaterialAmbient, "material_ambient", "ambient material colour input"},
    {Role::MaterialDiffuse, "material_diffuse", "diffuse material colour input"},
    {Role::MaterialSpecular, "material_specular", "specular material colour input"},
    {Role::MaterialShininess, "material_shininess", "shininess input"},
    {Role::Projection, "projection", "projection matrix uniform"},
    {Role::View, "view", "view matrix uniform"},
    {Role::Model, "model", "model transform (TG) uniform"},
    {Role::LightPosition, "light_position", "light position"},
    {Role::LightColour, "light_colour", "light colour"},
    {Role::AmbientLight, "ambient_light", "ambient light colour"},
    {Role::OutputColour, "output_colour", "output colour"},
    {Role::CameraPosition, "camera_position", "camera position uniform"},
    {Role::NormalMatrix, "normal_matrix", "normal matrix uniform (NormalMatrix)"},
    {Role::ModelView, "model_view", "model-view matrix uniform (view * TG)"},
    {Role::ModelViewProjection, "model_view_projection", "model-view-projection matrix uniform (proj * view * TG)"},
    {Role::LightPositionEye, "light_position_eye", "light position in eye space"},
}};

}  // namespace

const char* roleKey(Role role) { return kRoles[static_cast<std::size_t>(role)].key; }
const char* roleDescription(Role role) { return kRoles[static_cast<std::size_t>(role)].description; }

bool isDerivedRole(Role role) {
  return role == Role::NormalMatrix || role == Role::ModelView || role == Role::ModelViewProjection ||
         role == Role::LightPositionEye;
}

std::optional<Role> parseRoleKey(std::string_view key) {
  for (const RoleInfo& info : kRoles)
    if (key == info.key) return info.role;
  return std::nullopt;
}

std::array<Role, kRoleCount> allRoles() {
  std::array<Role, kRoleCount> roles{};
  for (std::size_t i = 0; i < kRoleCount; ++i) roles[i] = kRoles[i].role;
  return roles;
}

const char* criterionCheckName(CriterionCheck check) {
  switch (check) {
    case CriterionCheck::Compiles: return "compiles";
    case CriterionCheck::Interface: return "interface";
    case CriterionCheck::Position: return "position";
    case CriterionCheck::Colour: return "colour";
    case CriterionCheck::CameraInvariance: return "camera-invariance";
    case CriterionCheck::Term: return "term";
    case CriterionCheck::FaultAbsent: return "fault-absent";
    case CriterionCheck::LightUniforms: return "light-uniforms";
    case CriterionCheck::Program: return "program";
  }
  return "compiles";
}

std::vector<Scenario> rubricScenarios(const Rubric& rubric, const scene::HarnessScene& scene) {
  const auto named = [](const Scenario& s, const std::vector<std::string>& names) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n == s.id || s.hasTag(n); });
  };
  const Rubric::FixedLight& fixed = rubric.fixedLight;
  std::vector<Scenario> all = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  for (const scene::ScenarioChange& change : rubric.extraScenarios) {
    // The loader checked that `from` names a scenario of the set.
    const std::optional<std::size_t> from = findScenario(all, change.from);
    all.push_back(scene::changedScenario(all[from.value_or(0)], change));
  }
  return scene::selectScenarios(all, [&](const Scenario& s) {
    if ((fixed.position && s.hasTag("light-position")) || (fixed.colour && s.hasTag("light-colour")) ||
        (fixed.ambient && s.hasTag("ambient")))
      return false;
    if (!rubric.scenariosOnly.empty() && !named(s, rubric.scenariosOnly)) return false;
    return !named(s, rubric.scenariosExclude);
  });
}

scene::HarnessScene gradingScene(const Rubric& rubric, const scene::HarnessScene& harness) {
  return rubric.perFragment() ? scene::fragmentSampleScene(harness) : harness;
}

model::ReferenceSettings referenceSettings(const Rubric& rubric, const model::LightConstants& constants) {
  model::ReferenceSettings settings;
  settings.model = rubric.lightingModel;
  settings.lightSpace = rubric.lightSpace;
  settings.constants = constants;
  if (rubric.fixedLight.position) settings.constants.position.reset();
  if (rubric.fixedLight.colour) settings.constants.colour.reset();
  if (rubric.fixedLight.ambient) settings.constants.ambient.reset();
  settings.rubricLight = rubric.light;
  settings.perFragment = rubric.perFragment();
  return settings;
}

}  // namespace grader::rubric
