#include "grader/bind/binding.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iterator>
#include <optional>
#include <set>

namespace grader::bind {
namespace {

using rubric::Role;

bool equalsIgnoringCase(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string lower(const std::string& text) {
  std::string out = text;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The name a role is looked for under: a uniform array's first element ('posFocus[0]') by its array's.
std::string arrayName(const std::string& name) {
  return name.ends_with("[0]") ? name.substr(0, name.size() - 3) : name;
}

bool fits(Role role, GlslType type) {
  const std::vector<GlslType>& types = typesFor(role);
  return std::find(types.begin(), types.end(), type) != types.end();
}

/// Finds the first variable with an accepted name that is free and of a type the role takes: exact match over
/// all names first, then ignoring case.
const InterfaceVariable* findByNames(const std::vector<InterfaceVariable>& candidates,
                                     const std::vector<std::string>& names, Role role,
                                     const std::set<std::string>& taken) {
  for (const bool exact : {true, false})
    for (const std::string& name : names)
      for (const InterfaceVariable& c : candidates) {
        if (taken.count(c.name) > 0 || !fits(role, c.type)) continue;
        if (exact ? arrayName(c.name) == name : equalsIgnoringCase(arrayName(c.name), name)) return &c;
      }
  return nullptr;
}

const ConstantGlobal* findConstantByNames(const std::vector<ConstantGlobal>& constants,
                                          const std::vector<std::string>& names, Role role) {
  for (const bool exact : {true, false})
    for (const std::string& name : names)
      for (const ConstantGlobal& c : constants) {
        if (c.value.empty() || !fits(role, c.type)) continue;
        if (exact ? c.name == name : equalsIgnoringCase(c.name, name)) return &c;
      }
  return nullptr;
}

/// A named variable of the wrong type: what the student meant, which the harness cannot drive.
const InterfaceVariable* wronglyTyped(const std::vector<InterfaceVariable>& candidates,
                                      const std::vector<std::string>& names, Role role) {
  for (const std::string& name : names)
    for (const InterfaceVariable& c : candidates)
      if (arrayName(c.name) == name && !fits(role, c.type)) return &c;
  return nullptr;
}

std::string typesText(const std::vector<GlslType>& types) {
  std::string out;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0) out += i + 1 == types.size() ? " or " : ", ";
    out += glslTypeName(types[i]);
  }
  return out;
}

/// "in vec3 vertex, in vec3 normal" or "none": what the shader declares of a kind, for messages.
std::string declared(const std::vector<InterfaceVariable>& variables, const char* qualifier) {
  std::string out;
  for (const InterfaceVariable& v : variables) {
    if (!out.empty()) out += ", ";
    out += std::string(qualifier) + " " + v.typeName + " " + v.name + (v.live ? "" : " (never used)");
  }
  return out.empty() ? std::string("none") : out;
}

std::string numberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

/// What a scenario changes that the harness cannot change in a constant role.
const char* scenariosOf(Role role) {
  switch (role) {
    case Role::LightPosition: return "move the light";
    case Role::LightColour: return "change the light's colour";
    case Role::AmbientLight: return "change the ambient light";
    default: return "change it";
  }
}

bool containsAny(const std::string& text, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* w) { return text.find(w) != std::string::npos; });
}

bool isOneOf(const std::string& text, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* w) { return text == w; });
}

bool lightWord(const std::string& n) {
  return containsAny(n, {"focus", "foco", "focu", "light", "llum", "luz", "lamp", "font"}) ||
         isOneOf(n, {"l", "lp", "lpos", "lightpos"});
}

bool eyeSpaceWord(const std::string& n) {
  return containsAny(n, {"sco", "eye", "obs", "view", "cam", "vista"});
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

std::string constantText(GlslType type, const std::vector<double>& value) {
  if (value.empty()) return "?";
  const bool same = std::all_of(value.begin(), value.end(), [&](double v) { return v == value[0]; });
  if (type == GlslType::Float) return numberText(value[0]);
  std::string out = std::string(glslTypeName(type)) + "(";
  for (std::size_t i = 0; i < (same ? 1 : value.size()); ++i) out += (i > 0 ? ", " : "") + numberText(value[i]);
  return out + ")";
}

const char* evidenceName(Evidence evidence) {
  switch (evidence) {
    case Evidence::None: return "none";
    case Evidence::Name: return "name";
    case Evidence::Experiment: return "experiment";
    case Evidence::Hint: return "hint";
  }
  return "none";
}

const std::vector<GlslType>& typesFor(Role role) {
  static const std::vector<GlslType> vec34{GlslType::Vec3, GlslType::Vec4};
  static const std::vector<GlslType> scalar{GlslType::Float};
  static const std::vector<GlslType> mat4{GlslType::Mat4};
  static const std::vector<GlslType> mat34{GlslType::Mat3, GlslType::Mat4};
  // A colour may be one float the program sets (uniform float llumAmbient = 0.2): a grey light.
  static const std::vector<GlslType> colour{GlslType::Vec3, GlslType::Vec4, GlslType::Float};
  switch (role) {
    case Role::MaterialShininess: return scalar;
    case Role::Projection:
    case Role::View:
    case Role::Model:
    case Role::ModelView:
    case Role::ModelViewProjection: return mat4;
    case Role::NormalMatrix: return mat34;
    case Role::LightColour:
    case Role::AmbientLight: return colour;
    default: return vec34;
  }
}

bool isAttributeRole(Role role) {
  switch (role) {
    case Role::Position:
    case Role::Normal:
    case Role::MaterialAmbient:
    case Role::MaterialDiffuse:
    case Role::MaterialSpecular:
    case Role::MaterialShininess: return true;
    default: return false;
  }
}

bool mayBeUniform(Role role) {
  return role != Role::Position && role != Role::Normal && role != Role::OutputColour;
}

bool mayBeConstant(Role role) {
  return role == Role::LightPosition || role == Role::LightColour || role == Role::AmbientLight;
}

double nameHint(Role role, const std::string& name) {
  const std::string n = lower(arrayName(name));
  switch (role) {
    case Role::Position:
      if (isOneOf(n, {"vertex", "vertice", "vertex_", "apos", "vpos", "inpos", "pos", "position", "p", "v"})) return 1.0;
      return !lightWord(n) && containsAny(n, {"vert", "pos", "vtx"}) ? 0.7 : 0.0;
    case Role::Normal:
      if (isOneOf(n, {"normal", "n", "norm", "anormal", "vnormal", "innormal", "nor"})) return 1.0;
      return containsAny(n, {"norm"}) && !containsAny(n, {"mat"}) ? 0.7 : 0.0;
    case Role::MaterialAmbient:
      if (isOneOf(n, {"ka", "matamb", "mat_amb", "ambientmaterial"})) return 1.0;
      return containsAny(n, {"amb"}) && containsAny(n, {"mat", "k"}) ? 0.7 : 0.0;
    case Role::MaterialDiffuse:
      if (isOneOf(n, {"kd", "matdiff", "matdif", "mat_diff"})) return 1.0;
      return containsAny(n, {"dif"}) ? 0.7 : 0.0;
    case Role::MaterialSpecular:
      if (isOneOf(n, {"ks", "matspec", "matesp", "mat_spec"})) return 1.0;
      return containsAny(n, {"spec", "esp"}) && !lightWord(n) ? 0.7 : 0.0;
    case Role::MaterialShininess:
      if (isOneOf(n, {"n", "matshin", "shininess", "shin", "brillo", "brillantor", "exponent"})) return 1.0;
      return containsAny(n, {"shin", "brill", "exp"}) ? 0.7 : 0.0;
    case Role::Projection:
      if (isOneOf(n, {"proj", "p", "pm", "projection", "projmatrix", "projectionmatrix", "matproj"})) return 1.0;
      return containsAny(n, {"proj", "persp"}) ? 0.7 : 0.0;
    case Role::View:
      if (isOneOf(n, {"view", "v", "vm", "viewmatrix", "matview", "camera", "lookat"})) return 1.0;
      return containsAny(n, {"view", "cam", "look"}) && !containsAny(n, {"pos", "proj"}) ? 0.6 : 0.0;
    case Role::Model:
      if (isOneOf(n, {"tg", "m", "mm", "model", "modelmatrix", "world", "transform", "matmodel"})) return 1.0;
      return containsAny(n, {"model", "tg", "transf", "world"}) && !containsAny(n, {"view", "normal"}) ? 0.6 : 0.0;
    case Role::LightPosition:
      if (isOneOf(n, {"posfocus", "posfoco", "lightpos", "lightposition", "lpos"})) return 1.0;
      return lightWord(n) && containsAny(n, {"pos"}) && !eyeSpaceWord(n) ? 0.8 : lightWord(n) ? 0.3 : 0.0;
    case Role::LightPositionEye:
      return lightWord(n) && containsAny(n, {"pos", "focus", "foco"}) && eyeSpaceWord(n) ? 0.9 : 0.0;
    case Role::LightColour:
      if (isOneOf(n, {"if", "id", "colfocus", "colorfocus", "lightcolor", "lightcolour", "colfoco", "colorfoco"}))
        return 1.0;
      return lightWord(n) && containsAny(n, {"col", "int", "color"}) ? 0.8 : 0.0;
    case Role::AmbientLight:
      if (isOneOf(n, {"ia", "llumambient", "ambientlight", "luzambiente", "ambient", "amb"})) return 1.0;
      return containsAny(n, {"amb"}) && !containsAny(n, {"mat"}) ? 0.7 : 0.0;
    case Role::CameraPosition:
      if (isOneOf(n, {"viewpos", "campos", "eyepos", "cameraposition", "posobs", "obs", "posobservador"})) return 1.0;
      return containsAny(n, {"cam", "eye", "obs", "view"}) && containsAny(n, {"pos"}) ? 0.7 : 0.0;
    case Role::NormalMatrix:
      if (isOneOf(n, {"nm", "normalmatrix", "matnormal"})) return 1.0;
      return containsAny(n, {"normal", "norm"}) && containsAny(n, {"mat", "nm"}) ? 0.8 : 0.0;
    case Role::ModelView:
      if (isOneOf(n, {"mv", "modelview", "modelviewmatrix", "viewmodel"})) return 1.0;
      return containsAny(n, {"modelview", "viewmodel"}) ? 0.8 : 0.0;
    case Role::ModelViewProjection:
      if (isOneOf(n, {"mvp", "pvm", "modelviewprojection"})) return 1.0;
      return containsAny(n, {"mvp", "pvm"}) ? 0.8 : 0.0;
    case Role::OutputColour:
      if (isOneOf(n, {"fcolor", "color", "colour", "vcolor", "vcolour", "outcolor", "fragcolor", "col"})) return 1.0;
      return containsAny(n, {"col"}) ? 0.6 : 0.0;
  }
  return 0.0;
}

model::LightConstants Binding::lightConstants() const {
  model::LightConstants held;
  const auto read = [this](Role role) -> std::optional<glm::dvec3> {
    const RoleBinding& b = of(role);
    if (b.kind != BindingKind::Constant || b.constant.empty()) return std::nullopt;
    if (b.constant.size() == 1) return glm::dvec3(b.constant[0]);
    return glm::dvec3(b.constant[0], b.constant[1], b.constant[2]);
  };
  held.position = read(Role::LightPosition);
  held.colour = read(Role::LightColour);
  held.ambient = read(Role::AmbientLight);
  held.greyColour = of(Role::LightColour).kind == BindingKind::Uniform && of(Role::LightColour).type == GlslType::Float;
  held.greyAmbient = of(Role::AmbientLight).kind == BindingKind::Uniform && of(Role::AmbientLight).type == GlslType::Float;
  return held;
}

bool Binding::lightFromUniforms() const {
  const bool position = of(Role::LightPosition).kind == BindingKind::Uniform ||
                        of(Role::LightPositionEye).kind == BindingKind::Uniform;
  return position && of(Role::LightColour).kind == BindingKind::Uniform;
}

namespace {

/// The file a declaration's line is in: its own (the fragment shader's, on the fragment path), else `file`.
const std::string& inFile(const std::string& own, const std::string& file) { return own.empty() ? file : own; }

void bindFrom(RoleBinding& b, const InterfaceVariable& v, BindingKind kind, Evidence evidence) {
  b.kind = kind;
  b.name = v.name;
  b.type = v.type;
  b.live = v.live;
  b.line = v.line;
  b.file = v.file;
  b.constant.clear();
  b.evidence = evidence;
}

template <class T>
void eraseValue(std::vector<T>& values, const T& value) {
  values.erase(std::remove(values.begin(), values.end(), value), values.end());
}

}  // namespace

ShaderInterface pairInterface(const ShaderInterface& vertex, const ShaderInterface& fragmentStage,
                              const std::string& fragmentFile) {
  // Every declaration of the fragment shader says so, for the messages that name its line.
  ShaderInterface fragment = fragmentStage;
  for (auto* list : {&fragment.inputs, &fragment.uniforms, &fragment.outputs})
    for (InterfaceVariable& v : *list) v.file = fragmentFile;
  for (ConstantGlobal& c : fragment.constants) c.file = fragmentFile;
  for (CodeConstant& c : fragment.codeConstants) c.file = fragmentFile;
  ShaderInterface pair;
  pair.inputs = vertex.inputs;
  pair.uniforms = vertex.uniforms;
  for (const InterfaceVariable& u : fragment.uniforms) {
    const auto same = std::find_if(pair.uniforms.begin(), pair.uniforms.end(),
                                   [&](const InterfaceVariable& v) { return v.name == u.name; });
    if (same == pair.uniforms.end()) pair.uniforms.push_back(u);
    else same->live = same->live || u.live;
  }
  pair.outputs = fragment.outputs;
  pair.constants = vertex.constants;
  pair.constants.insert(pair.constants.end(), fragment.constants.begin(), fragment.constants.end());
  pair.codeConstants = vertex.codeConstants;
  for (const CodeConstant& c : fragment.codeConstants) {
    const bool known = std::any_of(pair.codeConstants.begin(), pair.codeConstants.end(), [&](const CodeConstant& k) {
      return k.type == c.type && k.value == c.value;
    });
    if (!known) pair.codeConstants.push_back(c);
  }
  return pair;
}

std::optional<Diagnostic> unwrittenVarying(const ShaderInterface& vertex, const ShaderInterface& fragment,
                                           const std::string& fragmentFile) {
  for (const InterfaceVariable& in : fragment.inputs) {
    if (!in.live) continue;
    // An interface block (`in VS_OUT { ... } fs_in;`) links by its block name, not its instance's.
    const bool written = std::any_of(vertex.outputs.begin(), vertex.outputs.end(), [&](const InterfaceVariable& out) {
      return out.name == in.name || (in.type == GlslType::Other && out.type == GlslType::Other && out.typeName == in.typeName);
    });
    if (written) continue;
    std::string outputs;
    for (const InterfaceVariable& out : vertex.outputs) outputs += (outputs.empty() ? "" : ", ") + out.name;
    return Diagnostic{Severity::Error, {fragmentFile, in.line, 0},
                      "your fragment shader reads `" + in.name + "`, which your vertex shader does not output" +
                          (outputs.empty() ? std::string(" (it has no outputs)")
                                           : " (its outputs are " + outputs + ")") +
                          ": the two shaders do not link",
                      "declare `out " + in.typeName + " " + in.name + ";` in the vertex shader and set it in its main(), "
                      "or read one of the vertex shader's outputs under its own name"};
  }
  return std::nullopt;
}

Result<Binding> bindInterface(const ShaderInterface& shader, const std::vector<rubric::RoleSpec>& roles,
                              const std::string& file, const std::vector<rubric::UniformSetting>& uniforms,
                              const std::vector<rubric::DerivedUniform>& derived) {
  Binding binding;
  Diagnostics errors;
  std::set<std::string> taken;  // variables bound to a role

  // The rubric's derived uniforms: what the instructor names is bound to its formula before anything else.
  for (const rubric::DerivedUniform& d : derived) {
    for (const InterfaceVariable& u : shader.uniforms) {
      if (u.name != d.name) continue;
      const char* given = rubric::formulaTypeName(d.formula.evaluate({}));
      const bool convertible = (u.type == GlslType::Mat3 || u.type == GlslType::Mat4)
                                   ? std::string(given).rfind("mat", 0) == 0
                                   : (u.type == GlslType::Vec3 || u.type == GlslType::Vec4)
                                         ? std::string(given).rfind("vec", 0) == 0
                                         : u.type == GlslType::Float && std::string(given) == "float";
      if (!convertible) {
        errors.push_back({Severity::Error, {inFile(u.file, file), u.line, 0},
                          "uniform '" + u.name + "' is a " + u.typeName + ", but the rubric's formula for it (" +
                              d.formula.text() + ") gives a " + given,
                          "declare '" + u.name + "' as a " + given + ", as the program computes it"});
      }
      binding.derived.push_back({u.name, u.type, u.line, d.formula});
      taken.insert(u.name);
    }
  }

  for (const Role role : rubric::allRoles()) {
    RoleBinding b;
    b.role = role;
    binding.roles.push_back(b);
  }
  const auto specOf = [&](Role role) -> const rubric::RoleSpec* {
    for (const rubric::RoleSpec& spec : roles)
      if (spec.role == role) return &spec;
    return nullptr;
  };

  for (const Role role : rubric::allRoles()) {
    const rubric::RoleSpec* spec = specOf(role);
    if (spec == nullptr || spec->names.empty()) continue;
    RoleBinding& b = binding.of(role);
    if (role == Role::OutputColour) {
      if (const InterfaceVariable* v = findByNames(shader.outputs, spec->names, role, taken)) {
        bindFrom(b, *v, BindingKind::Output, Evidence::Name);
        taken.insert(v->name);
      }
      continue;
    }
    const InterfaceVariable* v = isAttributeRole(role) ? findByNames(shader.inputs, spec->names, role, taken) : nullptr;
    if (v != nullptr) {
      bindFrom(b, *v, BindingKind::Attribute, Evidence::Name);
    } else if (mayBeUniform(role) && (v = findByNames(shader.uniforms, spec->names, role, taken)) != nullptr) {
      bindFrom(b, *v, BindingKind::Uniform, Evidence::Name);
    } else if (mayBeConstant(role)) {
      if (const ConstantGlobal* c = findConstantByNames(shader.constants, spec->names, role)) {
        b.kind = BindingKind::Constant;
        b.name = c->name;
        b.type = c->type;
        b.constant = c->value;
        b.line = c->line;
        b.file = c->file;
        b.evidence = Evidence::Name;
      }
    }
    if (v != nullptr) taken.insert(v->name);
  }

  // A named variable the harness cannot drive (`uniform vec3 TG`): say so; it is graded as what it is.
  for (const Role role : rubric::allRoles()) {
    const rubric::RoleSpec* spec = specOf(role);
    if (spec == nullptr || binding.of(role).kind != BindingKind::Absent) continue;
    const InterfaceVariable* wrong = wronglyTyped(isAttributeRole(role) ? shader.inputs : shader.uniforms, spec->names, role);
    if (wrong == nullptr || taken.count(wrong->name) > 0) continue;
    binding.notes.push_back({Severity::Warning, {inFile(wrong->file, file), wrong->line, 0},
                             "'" + wrong->name + "' is a " + wrong->typeName + ", so the harness cannot give it the " +
                                 rubric::roleDescription(role) + " (a " + typesText(typesFor(role)) + ")",
                             "declare '" + wrong->name + "' as " + glslTypeName(typesFor(role).front())});
  }

  // Uniforms no name binds: the rubric's value, or zero; the live ones (but toggles) are open questions.
  for (const InterfaceVariable& u : shader.uniforms) {
    if (taken.count(u.name) > 0) continue;
    const auto setting = std::find_if(uniforms.begin(), uniforms.end(),
                                      [&](const rubric::UniformSetting& s) { return s.name == u.name; });
    ExtraUniform extra{u.name, u.type, u.line, {}, u.live, u.file};
    if (setting != uniforms.end()) {
      const int needed = u.type == GlslType::Bool || u.type == GlslType::Int ? 1 : componentCount(u.type);
      if (needed != static_cast<int>(setting->value.size())) {
        errors.push_back({Severity::Error, {inFile(u.file, file), u.line, 0},
                          "uniform '" + u.name + "' is a " + u.typeName + ", but the rubric gives it " +
                              std::to_string(setting->value.size()) + " number(s)",
                          "the rubric's [interface.uniforms] must match the shader's declaration"});
        continue;
      }
      extra.value = setting->value;
    }
    const bool toggle = u.type == GlslType::Bool || u.type == GlslType::Int;
    if (u.live && !toggle && setting == uniforms.end() && u.type != GlslType::Other) binding.open.uniforms.push_back(u.name);
    binding.extraUniforms.push_back(std::move(extra));
  }
  for (const InterfaceVariable& in : shader.inputs)
    if (taken.count(in.name) == 0 && in.live && in.type != GlslType::Other) binding.open.inputs.push_back(in.name);

  for (const InterfaceVariable& out : shader.outputs)
    if (out.type == GlslType::Vec3 || out.type == GlslType::Vec4) binding.outputs.push_back(out);
  if (binding.of(Role::OutputColour).kind == BindingKind::Absent) {
    for (const InterfaceVariable& out : binding.outputs)
      if (out.live) binding.open.outputs.push_back(out.name);
  }
  binding.constants = shader.codeConstants;
  for (const ConstantGlobal& c : shader.constants) {
    if (c.value.empty() || (c.type != GlslType::Vec3 && c.type != GlslType::Vec4 && c.type != GlslType::Float)) continue;
    const bool known = std::any_of(binding.constants.begin(), binding.constants.end(),
                                   [&](const CodeConstant& k) { return k.type == c.type && k.value == c.value; });
    if (!known) binding.constants.push_back({c.type, c.value, c.line, {}});
  }
  // The roles no name binds that something left could play: an open input, an open uniform, or (for a light
  // role) a value the shader holds.
  for (const Role role : rubric::allRoles()) {
    if (rubric::isDerivedRole(role) || role == Role::OutputColour || binding.of(role).kind != BindingKind::Absent) continue;
    const bool answerable = (isAttributeRole(role) && !binding.open.inputs.empty()) ||
                            (mayBeUniform(role) && !binding.open.uniforms.empty()) ||
                            (mayBeConstant(role) && !binding.constants.empty());
    if (answerable) binding.open.roles.push_back(role);
  }

  // What the task needs that nothing of the shader can play.
  const auto required = [&](Role role) {
    const rubric::RoleSpec* spec = specOf(role);
    return spec != nullptr && spec->required;
  };
  std::size_t freeVectors = 0;  // live vec3/vec4 inputs no name binds: what the position and normal may be
  for (const InterfaceVariable& in : shader.inputs)
    freeVectors += in.live && taken.count(in.name) == 0 && (in.type == GlslType::Vec3 || in.type == GlslType::Vec4);
  const bool positionBound = binding.of(Role::Position).kind != BindingKind::Absent;
  const bool normalBound = binding.of(Role::Normal).kind != BindingKind::Absent;
  if (required(Role::Position) && !positionBound && freeVectors == 0) {
    errors.push_back({Severity::Error, {file, 0, 0},
                      "your shader reads no vertex position: the harness looks for an `in vec3` (or vec4) that "
                      "feeds gl_Position, and the shader's inputs are: " + declared(shader.inputs, "in"),
                      "read the vertex position as the lab's skeleton does: in vec3 vertex; and use it in "
                      "gl_Position = proj * view * TG * vec4(vertex, 1.0);"});
  }
  const RoleBinding& normal = binding.of(Role::Normal);
  const bool normalUnused = normalBound && !normal.live;
  if (required(Role::Normal) && (normalUnused || (!normalBound && freeVectors <= (positionBound ? 0u : 1u)))) {
    errors.push_back({Severity::Error, {normalUnused ? inFile(normal.file, file) : file, normalUnused ? normal.line : 0, 0},
                      normalUnused ? "your shader declares the vertex normal '" + normal.name +
                                         "' but never reads it: lighting needs the normal at every vertex"
                                   : "your shader reads no vertex normal: the harness looks for a second `in vec3` "
                                     "(or vec4) besides the position, and the shader's inputs are: " +
                                         declared(shader.inputs, "in"),
                      "bring the normal to eye space and use it for N: N = normalize(NormalMatrix * " +
                          (normalBound ? normal.name : std::string("normal")) + ");"});
  }
  if (required(Role::OutputColour) && binding.of(Role::OutputColour).kind == BindingKind::Absent &&
      binding.open.outputs.empty()) {
    errors.push_back({Severity::Error, {file, 0, 0},
                      "your shader writes no output colour: the harness looks for an `out vec3` (or vec4) that main() "
                      "sets, and the shader's outputs are: " + declared(shader.outputs, "out"),
                      "declare the lit colour as the lab's skeleton does, out vec3 fcolor; and set it in main()"});
  }
  if (!errors.empty()) return Failure{std::move(errors)};
  return binding;
}

void bindVariable(Binding& binding, const ShaderInterface& shader, Role role, const std::string& name,
                  Evidence evidence) {
  RoleBinding& b = binding.of(role);
  if (role == Role::OutputColour) {
    for (const InterfaceVariable& out : shader.outputs)
      if (out.name == name) bindFrom(b, out, BindingKind::Output, evidence);
    binding.open.outputs.clear();
  }
  for (const InterfaceVariable& in : shader.inputs)
    if (in.name == name) bindFrom(b, in, BindingKind::Attribute, evidence);
  for (const InterfaceVariable& u : shader.uniforms)
    if (u.name == name) bindFrom(b, u, BindingKind::Uniform, evidence);
  eraseValue(binding.open.inputs, name);
  eraseValue(binding.open.uniforms, name);
  eraseValue(binding.open.roles, role);
  std::erase_if(binding.extraUniforms, [&](const ExtraUniform& e) { return e.name == name; });
}

void bindConstant(Binding& binding, Role role, const CodeConstant& constant, Evidence evidence) {
  RoleBinding& b = binding.of(role);
  b.kind = BindingKind::Constant;
  b.name.clear();
  b.type = constant.type;
  b.constant = constant.value;
  b.line = constant.line;
  b.file = constant.file;
  b.live = true;
  b.evidence = evidence;
  eraseValue(binding.open.roles, role);
}

namespace {

/// The roles whose values a shader can use in each other's place and still compile and light: the light's
/// colours and the material's. An experiment tells which one a variable plays; only the program knows which it
/// sends.
constexpr Role kInterchangeableColours[] = {Role::LightColour, Role::AmbientLight, Role::MaterialAmbient,
                                            Role::MaterialDiffuse, Role::MaterialSpecular};

/// The other role `b`'s name plainly says, when the experiment bound it to a role its name does not suggest.
std::optional<Role> roleTheNameSays(const RoleBinding& b) {
  const auto interchangeable = [](Role r) {
    return std::find(std::begin(kInterchangeableColours), std::end(kInterchangeableColours), r) !=
           std::end(kInterchangeableColours);
  };
  if (!interchangeable(b.role) || b.name.empty() || nameHint(b.role, b.name) >= 0.5) return std::nullopt;
  std::optional<Role> said;
  double strongest = 0.7;
  for (const Role other : kInterchangeableColours) {
    const double hint = nameHint(other, b.name);
    if (other != b.role && hint >= strongest) {
      said = other;
      strongest = hint;
    }
  }
  return said;
}

}  // namespace

void addBindingNotes(Binding& binding, const std::string& file, const NoteSettings& settings) {
  for (const RoleBinding& b : binding.roles) {
    const std::string what = std::string("the ") + rubric::roleDescription(b.role);
    if (b.kind == BindingKind::Constant) {
      const std::string held = b.name.empty() ? "the value " + constantText(b.type, b.constant)
                                              : "'" + b.name + "' = " + constantText(b.type, b.constant);
      const bool fixed = (b.role == Role::LightPosition && settings.fixedPosition) ||
                         (b.role == Role::LightColour && settings.fixedColour) ||
                         (b.role == Role::AmbientLight && settings.fixedAmbient);
      binding.notes.push_back(
          {Severity::Note, {inFile(b.file, file), b.line, 0},
           fixed ? what + " is " + held + " in your shader: the exercise fixes it, so your shader is graded against "
                          "the exercise's value"
                 : what + " is " + held + " in your shader, not a uniform the program sets: the harness cannot change "
                          "it, so the scenarios that " + scenariosOf(b.role) + " were graded with your value",
           ""});
    } else if (b.kind != BindingKind::Absent && !b.live) {
      binding.notes.push_back({Severity::Warning, {inFile(b.file, file), b.line, 0}, "'" + b.name + "' (" + what + ") is declared but never used", ""});
    } else if (b.evidence == Evidence::Experiment) {
      if (const std::optional<Role> named = roleTheNameSays(b); named)
        binding.notes.push_back(
            {Severity::Warning, {inFile(b.file, file), b.line, 0},
             "'" + b.name + "' is used as " + what + " (that is what makes your shader match the reference), but its "
                 "name says the " + rubric::roleDescription(*named) + ". It was graded as your shader uses it; if your "
                 "program sends the " + rubric::roleDescription(*named) + " in '" + b.name + "', your shader has the "
                 "two mixed up",
             ""});
    } else if (b.evidence == Evidence::Hint) {
      binding.notes.push_back({Severity::Note, {inFile(b.file, file), b.line, 0},
                               "'" + b.name + "' was taken for " + what + " by its name: no assignment the harness "
                                   "tried made your shader match the reference, so this is a guess",
                               ""});
    }
  }
  for (const Role role : {Role::LightColour, Role::AmbientLight}) {
    const RoleBinding& b = binding.of(role);
    if (b.kind != BindingKind::Uniform || b.type != GlslType::Float) continue;
    binding.notes.push_back({Severity::Note, {inFile(b.file, file), b.line, 0},
                             "'" + b.name + "' (the " + rubric::roleDescription(role) + ") is one float, a grey light: "
                                 "the scenarios that give it a colour were graded with that colour's grey (the mean "
                                 "of its components), as your program could only send a grey",
                             ""});
  }
  if (binding.of(rubric::Role::LightPositionEye).kind == BindingKind::Uniform && settings.lightSpace == LightSpace::World) {
    const RoleBinding& b = binding.of(rubric::Role::LightPositionEye);
    binding.notes.push_back({Severity::Note, {inFile(b.file, file), b.line, 0},
                             "your shader uses '" + b.name + "' as a light position already in eye space (SCO), "
                                 "without view: it was graded as if your program sends view * posFocus, as the lab "
                                 "allows. If your MyGLWidget sends it in world space (SCA), multiply it by view in "
                                 "the shader.",
                             ""});
  }
  if (binding.normalMatrixSpace == NormalMatrixSpace::World) {
    const RoleBinding& b = binding.of(rubric::Role::NormalMatrix);
    const RoleBinding& model = binding.of(rubric::Role::Model);
    const std::string tg = model.kind == BindingKind::Uniform ? model.name : "TG";
    const std::string formula = b.type == GlslType::Mat3 ? "inverse(transpose(mat3(" + tg + ")))"
                                                         : "inverse(transpose(" + tg + "))";
    binding.notes.push_back({Severity::Note, {inFile(b.file, file), b.line, 0},
                             "your shader lights in world space, so '" + b.name + "' was driven with the world-space "
                                 "normal matrix, " + formula + ": your program must send that one (with the "
                                 "eye-space one, view included, your lighting would not match the reference)",
                             ""});
  }
  for (const std::string& input : binding.open.inputs)
    binding.notes.push_back({Severity::Note, {file, 0, 0},
                             "input '" + input + "' plays no role the harness knows (it tried): it reads as 0", ""});
  binding.open = {};
  for (const ExtraUniform& e : binding.extraUniforms) {
    if (!e.live || !e.value.empty()) continue;  // the rubric says what a uniform it gives a value is
    const bool toggle = e.type == GlslType::Bool || e.type == GlslType::Int;
    binding.notes.push_back({Severity::Note, {inFile(e.file, file), e.line, 0},
                             toggle ? "uniform '" + e.name + "' is no role of the lab's interface: the harness sets it to 0"
                                    : "uniform '" + e.name + "' plays no role the harness could find (it tried each "
                                          "role a " + glslTypeName(e.type) + " can play): it was set to 0",
                             ""});
  }
}

}  // namespace grader::bind
