#include "grader/rubric/load.h"

#include "grader/rubric/builtin.h"
#include "grader/rubric/program_section_load.h"
#include "grader/scene/scenarios.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

namespace grader::rubric {
namespace {

/// Collects diagnostics while reading one rubric; every read names the key's dotted path and line.
class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  void error(const toml::node* node, const std::string& message, std::string hint = {}) {
    error(node != nullptr ? node->source() : toml::source_region{}, message, std::move(hint));
  }

  void error(const toml::source_region& region, const std::string& message, std::string hint = {}) {
    const SourceLocation where{origin_, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
    diagnostics_.push_back({Severity::Error, where, message, std::move(hint)});
  }

  /// Reports keys of `table` not in `allowed`.
  void onlyKeys(const toml::table& table, const std::string& path, std::initializer_list<std::string_view> allowed) {
    for (const auto& [key, node] : table) {
      if (std::find(allowed.begin(), allowed.end(), std::string_view(key.str())) != allowed.end()) continue;
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      (void)node;
      error(key.source(), "unknown key '" + join(path, key.str()) + "'", "allowed keys here: " + list);
    }
  }

  const toml::table* table(const toml::table& parent, const std::string& path, std::string_view key,
                           bool required) {
    const toml::node* node = parent.get(key);
    if (node == nullptr) {
      if (required) error(nullptr, "missing table [" + join(path, key) + "]");
      return nullptr;
    }
    if (!node->is_table()) {
      error(node, "'" + join(path, key) + "' must be a table");
      return nullptr;
    }
    return node->as_table();
  }

  std::optional<std::string> string(const toml::table& t, const std::string& path, std::string_view key,
                                    bool required) {
    const toml::node* node = t.get(key);
    if (node == nullptr) {
      if (required) error(&t, "missing key '" + join(path, key) + "' (a string)");
      return std::nullopt;
    }
    if (!node->is_string()) {
      error(node, "'" + join(path, key) + "' must be a string");
      return std::nullopt;
    }
    return std::string(node->as_string()->get());
  }

  std::optional<double> number(const toml::table& t, const std::string& path, std::string_view key,
                               bool required, double min, double max) {
    const toml::node* node = t.get(key);
    if (node == nullptr) {
      if (required) error(&t, "missing key '" + join(path, key) + "' (a number)");
      return std::nullopt;
    }
    std::optional<double> value = node->value<double>();
    if (!node->is_number() || !value) {
      error(node, "'" + join(path, key) + "' must be a number");
      return std::nullopt;
    }
    if (!(*value >= min && *value <= max) || !std::isfinite(*value)) {
      error(node, "'" + join(path, key) + "' is " + format(*value) + ", outside " + format(min) + " .. " +
                      format(max));
      return std::nullopt;
    }
    return value;
  }

  std::optional<std::vector<std::string>> strings(const toml::table& t, const std::string& path,
                                                  std::string_view key, bool required) {
    const toml::node* node = t.get(key);
    if (node == nullptr) {
      if (required) error(&t, "missing key '" + join(path, key) + "' (a list of strings)");
      return std::nullopt;
    }
    std::vector<std::string> out;
    if (node->is_string()) {
      out.emplace_back(node->as_string()->get());
      return out;
    }
    const toml::array* array = node->as_array();
    if (array == nullptr) {
      error(node, "'" + join(path, key) + "' must be a string or a list of strings");
      return std::nullopt;
    }
    for (const toml::node& item : *array) {
      if (!item.is_string() || item.as_string()->get().empty()) {
        error(&item, "'" + join(path, key) + "' must hold only non-empty strings");
        return std::nullopt;
      }
      out.emplace_back(item.as_string()->get());
    }
    if (out.empty()) {
      error(node, "'" + join(path, key) + "' must not be empty");
      return std::nullopt;
    }
    return out;
  }

  std::optional<glm::dvec3> vec3(const toml::table& t, const std::string& path, std::string_view key,
                                 bool required, double min, double max) {
    const toml::node* node = t.get(key);
    if (node == nullptr) {
      if (required) error(&t, "missing key '" + join(path, key) + "' (three numbers)");
      return std::nullopt;
    }
    const toml::array* array = node->as_array();
    if (array == nullptr || array->size() != 3) {
      error(node, "'" + join(path, key) + "' must be a list of three numbers, like [1.0, 0.5, 0.0]");
      return std::nullopt;
    }
    glm::dvec3 out;
    for (std::size_t i = 0; i < 3; ++i) {
      std::optional<double> v = (*array)[i].value<double>();
      if (!(*array)[i].is_number() || !v || !std::isfinite(*v) || *v < min || *v > max) {
        error(node, "'" + join(path, key) + "' must hold three numbers in " + format(min) + " .. " +
                        format(max));
        return std::nullopt;
      }
      out[static_cast<glm::length_t>(i)] = *v;
    }
    return out;
  }

  Diagnostics take() { return std::move(diagnostics_); }
  bool failed() const { return hasErrors(diagnostics_); }
  const std::string& origin() const { return origin_; }

  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
  static std::string format(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }

 private:
  std::string origin_;
  Diagnostics diagnostics_;
};

void readAssignment(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "assignment", true);
  if (t == nullptr) return;
  r.onlyKeys(*t, "assignment", {"id", "title", "model", "total", "language", "accept", "lighting"});
  rubric.id = r.string(*t, "assignment", "id", true).value_or("");
  rubric.title = r.string(*t, "assignment", "title", true).value_or("");
  const auto parseModel = [](const std::string& name) -> std::optional<model::LightingModel> {
    for (model::LightingModel m :
         {model::LightingModel::Lambert, model::LightingModel::Phong, model::LightingModel::BlinnPhong})
      if (name == model::lightingModelName(m)) return m;
    return std::nullopt;
  };
  if (std::optional<std::string> m = r.string(*t, "assignment", "model", true)) {
    if (std::optional<model::LightingModel> parsed = parseModel(*m)) {
      rubric.lightingModel = *parsed;
    } else {
      r.error(t->get("model"), "'assignment.model' is \"" + *m + "\"", "use \"lambert\", \"phong\" or \"blinn-phong\"");
    }
  }
  if (std::optional<std::vector<std::string>> accepted = r.strings(*t, "assignment", "accept", false)) {
    for (const std::string& name : *accepted) {
      const std::optional<model::LightingModel> parsed = parseModel(name);
      if (!parsed || *parsed == model::LightingModel::Lambert) {
        r.error(t->get("accept"), "'assignment.accept' names \"" + name + "\"",
                "the models a rubric can accept besides its own: \"phong\", \"blinn-phong\"");
      } else if (*parsed != rubric.lightingModel) {
        rubric.acceptedModels.push_back(*parsed);
      }
    }
  }
  if (std::optional<std::string> lighting = r.string(*t, "assignment", "lighting", false)) {
    if (*lighting != "vertex" && *lighting != "fragment") {
      r.error(t->get("lighting"), "'assignment.lighting' is \"" + *lighting + "\"",
              "use \"vertex\" (lighting in the vertex shader) or \"fragment\" (in the fragment shader)");
    }
    rubric.lighting = *lighting;
  }
  rubric.totalPoints = r.number(*t, "assignment", "total", true, 0.0, 1000.0).value_or(0.0);
  if (std::optional<std::string> language = r.string(*t, "assignment", "language", false)) {
    if (*language == "en" || *language == "ca" || *language == "es") {
      rubric.language = *language;
    } else {
      r.error(t->get("language"), "'assignment.language' is \"" + *language + "\"",
              "use \"en\" (English), \"ca\" (Catalan) or \"es\" (Spanish)");
    }
  }
}

void readFiles(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "files", true);
  if (t == nullptr) return;
  r.onlyKeys(*t, "files", {"vertex", "fragment"});
  rubric.vertexShaderGlobs = r.strings(*t, "files", "vertex", true).value_or(std::vector<std::string>{});
  rubric.fragmentShaderGlobs = r.strings(*t, "files", "fragment", false).value_or(std::vector<std::string>{});
  if (rubric.lighting == "fragment" && rubric.fragmentShaderGlobs.empty()) {
    r.error(t, "'assignment.lighting' is \"fragment\" but [files] has no 'fragment' globs",
            "add e.g. fragment = [\"**/shaders/basicLlumShader.frag\", \"**/*.frag\"]");
  }
}

/// A table of uniform name = value (a number, true/false, or 3 or 4 numbers), as [interface.uniforms] and
/// [[scenarios.extra]] uniforms hold.
std::vector<UniformSetting> readUniformSettings(Reader& r, const toml::node& node, const std::string& path) {
  std::vector<UniformSetting> settings;
  const toml::table* table = node.as_table();
  if (table == nullptr) {
    r.error(&node, "'" + path + "' must be a table of name = value", "e.g. uniforms = { stripes = 4 }");
    return settings;
  }
  for (const auto& [key, value] : *table) {
    UniformSetting setting{std::string(key.str()), {}};
    if (const std::optional<bool> flag = value.value_exact<bool>()) {
      setting.value = {*flag ? 1.0 : 0.0};
    } else if (value.is_number()) {
      setting.value = {value.value<double>().value_or(0.0)};
    } else if (const toml::array* array = value.as_array(); array != nullptr && (array->size() == 3 || array->size() == 4)) {
      for (const toml::node& item : *array) setting.value.push_back(item.value<double>().value_or(std::nan("")));
    }
    if (setting.value.empty() || std::any_of(setting.value.begin(), setting.value.end(),
                                             [](double v) { return !std::isfinite(v); })) {
      r.error(&value, "'" + path + "." + setting.name + "' must be a number, true/false, or 3 or 4 numbers");
      continue;
    }
    settings.push_back(std::move(setting));
  }
  return settings;
}

/// The names the uniforms a program derives usually go by, when a rubric lists none.
std::vector<std::string> defaultRoleNames(Role role) {
  switch (role) {
    case Role::NormalMatrix: return {"NormalMatrix", "normalMatrix", "NM", "matNormal", "normalMat", "MatriuNormal"};
    case Role::ModelView: return {"modelView", "ModelView", "MV", "modelViewMatrix", "viewModel"};
    case Role::ModelViewProjection: return {"MVP", "mvp", "modelViewProjection", "PVM", "pvm"};
    case Role::LightPositionEye:
      return {"posFocusSCO", "focusSCO", "posFocusObs", "posFocoSCO", "posicioFocusSCO", "lightPosEye",
              "lightPosView", "posFocusEye"};
    default: return {};
  }
}

void readInterface(Reader& r, const toml::table& root, Rubric& rubric) {
  rubric.roles.clear();
  for (Role role : allRoles()) rubric.roles.push_back({role, {}, true});
  const toml::table* t = r.table(root, "", "interface", true);
  if (t == nullptr) return;
  r.onlyKeys(*t, "interface",
             {"position", "normal", "material_ambient", "material_diffuse", "material_specular",
              "material_shininess", "projection", "view", "model", "light_position", "light_colour",
              "ambient_light", "output_colour", "camera_position", "normal_matrix", "model_view",
              "model_view_projection", "light_position_eye", "optional", "uniforms", "derived"});
  for (Role role : allRoles()) {
    RoleSpec& spec = rubric.roles[static_cast<std::size_t>(role)];
    // The camera position is for shaders that light in world space, and the uniforms the program derives are
    // found by what they do: a rubric names them only to add names (the defaults are defaultRoleNames()).
    const bool needed = role != Role::CameraPosition && !isDerivedRole(role);
    spec.names = r.strings(*t, "interface", roleKey(role), needed).value_or(defaultRoleNames(role));
    if (spec.names.empty() || isDerivedRole(role)) spec.required = false;
  }
  if (const toml::node* uniforms = t->get("uniforms")) rubric.uniforms = readUniformSettings(r, *uniforms, "interface.uniforms");
  if (const toml::node* derived = t->get("derived")) {
    const toml::table* table = derived->as_table();
    if (table == nullptr) {
      r.error(derived, "'interface.derived' must be a table of uniform = \"formula\"",
              "e.g. derived = { NM = \"inverse(transpose(mat3(view * TG)))\" }");
    } else {
      for (const auto& [key, value] : *table) {
        const std::string path = "interface.derived." + std::string(key.str());
        if (!value.is_string()) {
          r.error(&value, "'" + path + "' must be a formula, as a string");
          continue;
        }
        Result<Formula> formula = Formula::parse(std::string(value.as_string()->get()));
        if (!formula) {
          r.error(&value, "'" + path + "': " + formula.diagnostics().front().message,
                  "see rubrics/README.md, [interface.derived], for the names and functions a formula may use");
          continue;
        }
        rubric.derived.push_back({std::string(key.str()), std::move(formula).value()});
      }
    }
  }
  if (std::optional<std::vector<std::string>> optional = r.strings(*t, "interface", "optional", false)) {
    for (const std::string& key : *optional) {
      if (std::optional<Role> role = parseRoleKey(key)) {
        rubric.roles[static_cast<std::size_t>(*role)].required = false;
      } else {
        r.error(t->get("optional"), "'interface.optional' names '" + key + "', which is not a role",
                "roles: position, normal, material_ambient, ..., output_colour");
      }
    }
  }
}

void readLight(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "light", true);
  if (t == nullptr) return;
  r.onlyKeys(*t, "light", {"space", "position", "colour", "ambient", "from", "fixed", "sent_in_eye_space"});
  if (const toml::node* flag = t->get("sent_in_eye_space")) {
    if (!flag->is_boolean()) r.error(flag, "'light.sent_in_eye_space' must be true or false");
    rubric.lightMayBeSentInEyeSpace = flag->value_or(true);
  }
  if (std::optional<std::string> from = r.string(*t, "light", "from", false)) {
    if (*from == "rubric") {
      rubric.fixedLight = {true, true, true};
    } else if (*from != "harness") {
      r.error(t->get("from"), "'light.from' is \"" + *from + "\"",
              "use \"harness\" (the harness moves and colours the light) or \"rubric\" (the light is fixed at the "
              "rubric's values, which the shader must hold)");
    }
  }
  if (std::optional<std::vector<std::string>> fixed = r.strings(*t, "light", "fixed", false)) {
    for (const std::string& value : *fixed) {
      if (value == "position") {
        rubric.fixedLight.position = true;
      } else if (value == "colour") {
        rubric.fixedLight.colour = true;
      } else if (value == "ambient") {
        rubric.fixedLight.ambient = true;
      } else {
        r.error(t->get("fixed"), "'light.fixed' names '" + value + "'", "use \"position\", \"colour\" or \"ambient\"");
      }
    }
  }
  if (std::optional<std::string> space = r.string(*t, "light", "space", true)) {
    if (*space == "world") {
      rubric.lightSpace = LightSpace::World;
    } else if (*space == "eye") {
      rubric.lightSpace = LightSpace::Eye;
    } else {
      r.error(t->get("space"), "'light.space' is \"" + *space + "\"",
              "use \"world\" (a scene light, SCA) or \"eye\" (a camera light, SCO)");
    }
  }
  rubric.light.position = r.vec3(*t, "light", "position", true, -1e4, 1e4).value_or(glm::dvec3(0));
  rubric.light.colour = r.vec3(*t, "light", "colour", true, 0.0, 1.0).value_or(glm::dvec3(0));
  rubric.light.ambient = r.vec3(*t, "light", "ambient", true, 0.0, 1.0).value_or(glm::dvec3(0));
}

void readScenarios(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "scenarios", false);
  if (t == nullptr) return;
  r.onlyKeys(*t, "scenarios", {"set", "only", "exclude", "extra"});
  if (const toml::node* extra = t->get("extra")) {
    if (!extra->is_array_of_tables()) {
      r.error(extra, "'scenarios.extra' must be [[scenarios.extra]] tables");
    } else {
      // Scenario ids of the default set, to check `from` and clashes (the set does not depend on the light).
      const std::vector<Scenario> defaults = scene::defaultScenarios(scene::makeHarnessScene(), {}, LightSpace::World);
      std::vector<std::string> ids;
      for (const Scenario& s : defaults) ids.push_back(s.id);
      for (const toml::node& item : *extra->as_array()) {
        const toml::table& e = *item.as_table();
        const std::string path = "scenarios.extra";
        r.onlyKeys(e, path, {"id", "description", "from", "tags", "camera", "light_position", "light_colour", "ambient",
                             "scale", "shininess", "no_specular", "uniforms"});
        scene::ScenarioChange change;
        change.id = r.string(e, path, "id", true).value_or("");
        if (std::find(ids.begin(), ids.end(), change.id) != ids.end()) {
          r.error(e.get("id"), "scenario id '" + change.id + "' is taken", "give the extra scenario its own id");
        }
        ids.push_back(change.id);
        change.description = r.string(e, path, "description", false).value_or("added by the rubric");
        change.from = r.string(e, path, "from", false).value_or("base");
        if (std::find(ids.begin(), ids.end(), change.from) == ids.end()) {
          r.error(e.get("from"), "'scenarios.extra.from' names '" + change.from + "', which is no scenario",
                  "start from a scenario of the set, e.g. \"base\"");
        }
        change.tags = r.strings(e, path, "tags", false).value_or(std::vector<std::string>{"extra"});
        if (const toml::table* camera = r.table(e, path, "camera", false)) {
          r.onlyKeys(*camera, path + ".camera", {"azimuth", "elevation", "roll", "distance"});
          scene::ScenarioChange::Camera c;
          c.azimuthDegrees = r.number(*camera, path + ".camera", "azimuth", false, -360, 360).value_or(c.azimuthDegrees);
          c.elevationDegrees = r.number(*camera, path + ".camera", "elevation", false, -89, 89).value_or(c.elevationDegrees);
          c.rollDegrees = r.number(*camera, path + ".camera", "roll", false, -180, 180).value_or(c.rollDegrees);
          c.distance = r.number(*camera, path + ".camera", "distance", false, 2, 30).value_or(c.distance);
          change.camera = c;
        }
        change.lightPosition = r.vec3(e, path, "light_position", false, -1e4, 1e4);
        change.lightColour = r.vec3(e, path, "light_colour", false, 0.0, 1.0);
        change.ambient = r.vec3(e, path, "ambient", false, 0.0, 1.0);
        change.scale = r.vec3(e, path, "scale", false, 0.05, 20.0);
        change.shininess = r.number(e, path, "shininess", false, 0.0, 1000.0);
        if (const toml::node* flag = e.get("no_specular")) {
          if (!flag->is_boolean()) r.error(flag, "'scenarios.extra.no_specular' must be true or false");
          change.noSpecular = flag->value_or(false);
        }
        if (const toml::node* uniforms = e.get("uniforms")) {
          for (UniformSetting& u : readUniformSettings(r, *uniforms, path + ".uniforms"))
            change.uniforms.push_back({std::move(u.name), std::move(u.value)});
        }
        rubric.extraScenarios.push_back(std::move(change));
      }
    }
  }
  rubric.scenariosOnly = r.strings(*t, "scenarios", "only", false).value_or(std::vector<std::string>{});
  rubric.scenariosExclude = r.strings(*t, "scenarios", "exclude", false).value_or(std::vector<std::string>{});
  if (std::optional<std::string> set = r.string(*t, "scenarios", "set", false)) {
    if (*set != "default") r.error(t->get("set"), "'scenarios.set' is \"" + *set + "\"", "use \"default\"");
    rubric.scenarioSet = *set;
  }
}

void readCriteria(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::node* node = root.get("criteria");
  if (node == nullptr || !node->is_array_of_tables()) {
    r.error(node, "the rubric needs criteria: one or more [[criteria]] tables");
    return;
  }
  std::set<std::string> ids;
  double sum = 0.0;
  for (const toml::node& item : *node->as_array()) {
    const toml::table& t = *item.as_table();
    r.onlyKeys(t, "criteria",
               {"id", "title", "check", "points", "credit", "scenarios", "exclude", "term", "fault", "deductions"});
    Criterion c;
    c.id = r.string(t, "criteria", "id", true).value_or("");
    if (!c.id.empty() && !ids.insert(c.id).second) r.error(t.get("id"), "criterion id '" + c.id + "' is used twice");
    c.title = r.string(t, "criteria", "title", true).value_or(c.id);
    c.points = r.number(t, "criteria", "points", true, 0.0, 1000.0).value_or(0.0);
    sum += c.points;
    if (std::optional<std::string> check = r.string(t, "criteria", "check", true)) {
      bool known = false;
      for (CriterionCheck k : {CriterionCheck::Compiles, CriterionCheck::Interface, CriterionCheck::Position,
                               CriterionCheck::Colour,
                               CriterionCheck::CameraInvariance, CriterionCheck::Term, CriterionCheck::FaultAbsent,
                               CriterionCheck::LightUniforms}) {
        if (*check == criterionCheckName(k)) {
          c.check = k;
          known = true;
        }
      }
      if (!known)
        r.error(t.get("check"), "criterion '" + c.id + "' has check \"" + *check + "\"",
                "use one of: compiles, interface, position, colour, camera-invariance, term, fault-absent, "
                "light-uniforms");
    }
    if (std::optional<std::string> credit = r.string(t, "criteria", "credit", false)) {
      if (*credit == "all-or-nothing") {
        c.credit = Credit::AllOrNothing;
      } else if (*credit == "proportional") {
        c.credit = Credit::Proportional;
      } else {
        r.error(t.get("credit"), "criterion '" + c.id + "' has credit \"" + *credit + "\"",
                "use \"all-or-nothing\" or \"proportional\"");
      }
    }
    if (auto tags = r.strings(t, "criteria", "scenarios", false)) c.scenarioTags = *tags;
    if (auto tags = r.strings(t, "criteria", "exclude", false)) c.excludeTags = *tags;
    if (std::optional<std::string> term = r.string(t, "criteria", "term", c.check == CriterionCheck::Term)) {
      if (*term != "ambient" && *term != "diffuse" && *term != "specular") {
        r.error(t.get("term"), "criterion '" + c.id + "' has term \"" + *term + "\"",
                "use \"ambient\", \"diffuse\" or \"specular\"");
      }
      c.term = *term;
    }
    if (std::optional<std::string> fault = r.string(t, "criteria", "fault", c.check == CriterionCheck::FaultAbsent)) {
      c.fault = model::parseFaultKey(*fault);
      if (!c.fault)
        r.error(t.get("fault"), "criterion '" + c.id + "' names the fault \"" + *fault + "\", which is not in the catalogue",
                "`grader explain` lists the fault ids");
    }
    if (const toml::node* deductions = t.get("deductions")) {
      if (const toml::table* table = deductions->as_table()) {
        for (const auto& [key, value] : *table) {
          const std::optional<model::FaultId> fault = model::parseFaultKey(key.str());
          const std::optional<double> points = value.value<double>();
          if (!fault) {
            r.error(key.source(), "criterion '" + c.id + "' deducts for \"" + std::string(key.str()) +
                                      "\", which is not a fault of the catalogue",
                    "`grader explain` lists the fault ids");
          } else if (!value.is_number() || !points || *points < 0.0 || *points > c.points) {
            r.error(&value, "criterion '" + c.id + "': the deduction for " + std::string(key.str()) +
                                " must be a number from 0 to the criterion's points (" + Reader::format(c.points) + ")");
          } else {
            c.deductions.emplace_back(*fault, *points);
          }
        }
      } else {
        r.error(deductions, "'criteria.deductions' must be a table of fault = points",
                "e.g. deductions = { l-not-normalised = 1, normal-not-normalised = 1 }");
      }
    }
    rubric.criteria.push_back(std::move(c));
  }
  if (!r.failed() && std::abs(sum - rubric.totalPoints) > 1e-9) {
    r.error(node, "the criteria's points add up to " + Reader::format(sum) + ", but assignment.total is " +
                      Reader::format(rubric.totalPoints),
            "make the points of the [[criteria]] add up to the total");
  }
}

void readTolerances(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "tolerances", false);
  if (t == nullptr) return;
  r.onlyKeys(*t, "tolerances", {"colour", "position", "vertex_share"});
  Tolerances& tol = rubric.tolerances;
  tol.colour = r.number(*t, "tolerances", "colour", false, 1e-7, 0.5).value_or(tol.colour);
  tol.position = r.number(*t, "tolerances", "position", false, 1e-7, 0.5).value_or(tol.position);
  tol.vertexShare = r.number(*t, "tolerances", "vertex_share", false, 0.5, 1.0).value_or(tol.vertexShare);
}

void readLimits(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "limits", false);
  if (t == nullptr) return;
  r.onlyKeys(*t, "limits", {"timeout_seconds", "memory_mib"});
  Limits& limits = rubric.limits;
  limits.timeoutSeconds = r.number(*t, "limits", "timeout_seconds", false, 0.5, 600.0).value_or(limits.timeoutSeconds);
  limits.memoryMiB =
      r.number(*t, "limits", "memory_mib", false, kMinWorkerMemoryMiB, 16384.0).value_or(limits.memoryMiB);
}

void readGradescope(Reader& r, const toml::table& root, Rubric& rubric) {
  const toml::table* t = r.table(root, "", "gradescope", false);
  if (t == nullptr) return;
  r.onlyKeys(*t, "gradescope", {"visibility", "visible_criteria"});
  if (std::optional<std::string> visibility = r.string(*t, "gradescope", "visibility", false)) {
    if (*visibility == "visible" || *visibility == "hidden" || *visibility == "after_due_date" ||
        *visibility == "after_published") {
      rubric.gradescope.visibility = *visibility;
    } else {
      r.error(t->get("visibility"), "'gradescope.visibility' is \"" + *visibility + "\"",
              "use \"visible\", \"hidden\", \"after_due_date\" or \"after_published\"");
    }
  }
  if (std::optional<std::vector<std::string>> visible = r.strings(*t, "gradescope", "visible_criteria", false)) {
    for (const std::string& id : *visible) {
      if (std::none_of(rubric.criteria.begin(), rubric.criteria.end(), [&](const Criterion& c) { return c.id == id; }))
        r.error(t->get("visible_criteria"), "'gradescope.visible_criteria' names \"" + id + "\", which is no criterion",
                "give ids of the rubric's [[criteria]]");
    }
    rubric.gradescope.visibleCriteria = *visible;
  }
}

}  // namespace

Result<Rubric> parseRubric(std::string_view text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    return fail(std::string(e.description()),
                {origin, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column)},
                "this is not valid TOML; see rubrics/README.md for the format");
  }
  Reader r(origin);
  Rubric rubric;
  rubric.origin = origin;
  rubric.text = std::string(text);
  r.onlyKeys(root, "", {"assignment", "files", "interface", "light", "scenarios", "criteria", "tolerances", "limits",
                        "gradescope", "program"});
  readAssignment(r, root, rubric);
  readFiles(r, root, rubric);
  readInterface(r, root, rubric);
  readLight(r, root, rubric);
  readScenarios(r, root, rubric);
  readCriteria(r, root, rubric);
  readTolerances(r, root, rubric);
  readLimits(r, root, rubric);
  readGradescope(r, root, rubric);
  Diagnostics diagnostics = r.take();
  const Diagnostics program = readProgramSection(root, origin, rubric.program);
  diagnostics.insert(diagnostics.end(), program.begin(), program.end());
  if (hasErrors(diagnostics)) return Failure{std::move(diagnostics)};
  return rubric;
}

Result<Rubric> builtInRubric(std::string_view id) {
  std::string known;
  for (const EmbeddedFile& embedded : embeddedRubrics()) {
    if (embedded.id == id) return parseRubric(embedded.text, "built-in:" + std::string(id));
    known += (known.empty() ? "" : ", ") + std::string(embedded.id);
  }
  return fail("there is no built-in rubric '" + std::string(id) + "'", {}, "built-in rubrics: " + known);
}

std::vector<std::string> builtInRubricIds() {
  std::vector<std::string> ids;
  for (const EmbeddedFile& embedded : embeddedRubrics()) ids.emplace_back(embedded.id);
  return ids;
}

Result<Rubric> loadRubricFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot read the rubric file " + path, {path, 0, 0}, "check the path given to --rubric");
  std::ostringstream text;
  text << in.rdbuf();
  return parseRubric(text.str(), path);
}

}  // namespace grader::rubric
