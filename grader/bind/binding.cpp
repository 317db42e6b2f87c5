#include "grader/bind/binding.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace grader::bind {
namespace {

using rubric::Role;

enum class Place { Input, InputOrUniform, Uniform, UniformOrConstant, Output };

struct RoleRule {
  Place place;
  std::vector<GlslType> types;  ///< types the harness can drive for this role
};

RoleRule ruleFor(Role role) {
  switch (role) {
    case Role::Position:
    case Role::Normal: return {Place::Input, {GlslType::Vec3, GlslType::Vec4}};
    case Role::MaterialAmbient:
    case Role::MaterialDiffuse:
    case Role::MaterialSpecular: return {Place::InputOrUniform, {GlslType::Vec3, GlslType::Vec4}};
    case Role::MaterialShininess: return {Place::InputOrUniform, {GlslType::Float}};
    case Role::CameraPosition: return {Place::Uniform, {GlslType::Vec3, GlslType::Vec4}};
    case Role::Projection:
    case Role::View:
    case Role::Model: return {Place::Uniform, {GlslType::Mat4}};
    case Role::LightPosition: return {Place::UniformOrConstant, {GlslType::Vec3, GlslType::Vec4}};
    case Role::LightColour:
    case Role::AmbientLight: return {Place::UniformOrConstant, {GlslType::Vec3}};
    case Role::OutputColour: return {Place::Output, {GlslType::Vec3, GlslType::Vec4}};
  }
  return {Place::Input, {}};
}

bool equalsIgnoringCase(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string typesText(const std::vector<GlslType>& types) {
  std::string out;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0) out += i + 1 == types.size() ? " or " : ", ";
    out += glslTypeName(types[i]);
  }
  return out;
}

std::string namesText(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += "'" + names[i] + "'";
  }
  return out;
}

const char* placeText(Place place) {
  switch (place) {
    case Place::Input: return "an input (in)";
    case Place::InputOrUniform: return "an input (in) or a uniform";
    case Place::Uniform: return "a uniform";
    case Place::UniformOrConstant: return "a uniform or a global constant";
    case Place::Output: return "an output (out)";
  }
  return "";
}

/// Finds the first accepted name among `candidates`: exact match over all names first, then ignoring case.
template <class T>
const T* findByNames(const std::vector<T>& candidates, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    for (const T& c : candidates)
      if (c.name == name) return &c;
  for (const std::string& name : names)
    for (const T& c : candidates)
      if (equalsIgnoringCase(c.name, name)) return &c;
  return nullptr;
}

}  // namespace

const char* bindingKindName(BindingKind kind) {
  switch (kind) {
    case BindingKind::Attribute: return "attribute";
    case BindingKind::Uniform: return "uniform";
    case BindingKind::Output: return "output";
    case BindingKind::Constant: return "constant";
    case BindingKind::Absent: return "absent";
  }
  return "absent";
}

model::LightConstants Binding::lightConstants() const {
  model::LightConstants constants;
  const auto read = [this](Role role) -> std::optional<glm::dvec3> {
    const RoleBinding& b = of(role);
    if (b.kind != BindingKind::Constant || b.constant.size() < 3) return std::nullopt;
    return glm::dvec3(b.constant[0], b.constant[1], b.constant[2]);
  };
  constants.position = read(Role::LightPosition);
  constants.colour = read(Role::LightColour);
  constants.ambient = read(Role::AmbientLight);
  return constants;
}

Result<Binding> bindInterface(const ShaderInterface& shader, const std::vector<rubric::RoleSpec>& roles,
                              const std::string& file, const std::vector<rubric::UniformSetting>& uniforms) {
  Binding binding;
  Diagnostics errors;
  std::set<std::string> boundUniforms;
  std::set<std::string> boundInputs;

  for (const rubric::RoleSpec& spec : roles) {
    const RoleRule rule = ruleFor(spec.role);
    RoleBinding b;
    b.role = spec.role;
    const InterfaceVariable* variable = nullptr;
    const ConstantGlobal* constant = nullptr;
    bool isUniform = rule.place == Place::Uniform || rule.place == Place::UniformOrConstant;
    switch (rule.place) {
      case Place::Input: variable = findByNames(shader.inputs, spec.names); break;
      case Place::InputOrUniform:
        variable = findByNames(shader.inputs, spec.names);
        if (variable == nullptr) {
          variable = findByNames(shader.uniforms, spec.names);
          if (variable != nullptr) isUniform = true;
        }
        break;
      case Place::Output: variable = findByNames(shader.outputs, spec.names); break;
      case Place::Uniform: variable = findByNames(shader.uniforms, spec.names); break;
      case Place::UniformOrConstant:
        variable = findByNames(shader.uniforms, spec.names);
        if (variable == nullptr) constant = findByNames(shader.constants, spec.names);
        break;
    }
    const std::string what = std::string("the ") + rubric::roleDescription(spec.role);
    if (variable != nullptr) {
      b.kind = rule.place == Place::Output ? BindingKind::Output
               : isUniform                 ? BindingKind::Uniform
                                           : BindingKind::Attribute;
      b.name = variable->name;
      b.type = variable->type;
      b.live = variable->live;
      b.line = variable->line;
      (b.kind == BindingKind::Uniform ? boundUniforms : boundInputs).insert(variable->name);
    } else if (constant != nullptr) {
      b.kind = BindingKind::Constant;
      b.name = constant->name;
      b.type = constant->type;
      b.constant = constant->value;
      b.line = constant->line;
      binding.notes.push_back({Severity::Note, {file, constant->line, 0},
                               what + " is the constant '" + constant->name +
                                   "' in your shader: the harness cannot change it, so it is graded with your value",
                               ""});
    }

    if (b.kind == BindingKind::Absent) {
      if (spec.required && spec.names.empty()) {
        // Only a rubric built in code can ask for this: the loader makes a role without names optional.
        errors.push_back({Severity::Error, {},
                          "the rubric requires the " + std::string(rubric::roleDescription(spec.role)) +
                              " but accepts no name for it",
                          "list its names under [interface] in the rubric, or make it optional"});
      } else if (spec.required) {
        errors.push_back({Severity::Error, {file, 0, 0},
                          "your shader has no " + std::string(rubric::roleDescription(spec.role)) +
                              ": the harness looks for " + placeText(rule.place) + " named " +
                              namesText(spec.names),
                          "declare it with the lab's name, e.g. " +
                              std::string(rule.place == Place::Input || rule.place == Place::InputOrUniform ? "in "
                                          : rule.place == Place::Output                                   ? "out "
                                                                                                          : "uniform ") +
                              glslTypeName(rule.types.front()) + " " + spec.names.front() + ";"});
      }
    } else if (std::find(rule.types.begin(), rule.types.end(), b.type) == rule.types.end()) {
      errors.push_back({Severity::Error, {file, b.line, 0},
                        "'" + b.name + "' (" + what + ") is a " + glslTypeName(b.type) +
                            ", but the harness needs a " + typesText(rule.types),
                        "declare '" + b.name + "' as " + glslTypeName(rule.types.front())});
    } else if (!b.live && b.kind != BindingKind::Constant) {
      binding.notes.push_back({Severity::Warning, {file, b.line, 0},
                               "'" + b.name + "' (" + what + ") is declared but never used", ""});
    }
    binding.roles.push_back(std::move(b));
  }

  for (const InterfaceVariable& u : shader.uniforms) {
    if (boundUniforms.count(u.name) > 0) continue;
    const auto setting = std::find_if(uniforms.begin(), uniforms.end(),
                                      [&](const rubric::UniformSetting& s) { return s.name == u.name; });
    if (setting == uniforms.end()) {
      binding.extraUniforms.push_back({u.name, u.type, u.line, {}});
      binding.notes.push_back({Severity::Note, {file, u.line, 0},
                               "uniform '" + u.name + "' is not part of the lab's interface: the harness sets it to 0",
                               ""});
      continue;
    }
    const int needed = u.type == GlslType::Bool || u.type == GlslType::Int ? 1 : componentCount(u.type);
    if (needed != static_cast<int>(setting->value.size())) {
      errors.push_back({Severity::Error, {file, u.line, 0},
                        "uniform '" + u.name + "' is a " + glslTypeName(u.type) + ", but the rubric gives it " +
                            std::to_string(setting->value.size()) + " number(s)",
                        "the rubric's [interface.uniforms] must match the shader's declaration"});
      continue;
    }
    binding.extraUniforms.push_back({u.name, u.type, u.line, setting->value});
  }
  for (const InterfaceVariable& in : shader.inputs) {
    if (boundInputs.count(in.name) > 0) continue;
    binding.notes.push_back({Severity::Note, {file, in.line, 0},
                             "input '" + in.name + "' is not part of the lab's interface: it reads as 0", ""});
  }

  if (!errors.empty()) return Failure{std::move(errors)};
  return binding;
}

}  // namespace grader::bind
