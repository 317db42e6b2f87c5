#include "grader/rubric/program_section.h"

#include <cmath>
#include <set>
#include <sstream>

#include "grader/rubric/program_section_load.h"

namespace grader::rubric {

const char* programCheckName(ProgramCheck check) {
  switch (check) {
    case ProgramCheck::Builds: return "builds";
    case ProgramCheck::Runs: return "runs";
    case ProgramCheck::Material: return "material";
    case ProgramCheck::LightPosition: return "light-position";
    case ProgramCheck::LightUniforms: return "light-uniforms";
    case ProgramCheck::LightKeys: return "light-keys";
    case ProgramCheck::LightFollowsScene: return "light-follows-scene";
  }
  return "builds";
}

std::optional<ProgramCheck> parseProgramCheck(const std::string& name) {
  for (ProgramCheck c : {ProgramCheck::Builds, ProgramCheck::Runs, ProgramCheck::Material, ProgramCheck::LightPosition,
                         ProgramCheck::LightUniforms, ProgramCheck::LightKeys, ProgramCheck::LightFollowsScene})
    if (name == programCheckName(c)) return c;
  return std::nullopt;
}

namespace {

/// The diagnostics of one [program] table, each with the rubric's file:line.
class ProgramReader {
 public:
  explicit ProgramReader(std::string origin) : origin_(std::move(origin)) {}

  void error(const toml::node* node, const std::string& message, std::string hint = {}) {
    const toml::source_region region = node != nullptr ? node->source() : toml::source_region{};
    diagnostics.push_back({Severity::Error,
                           {origin_, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)},
                           message,
                           std::move(hint)});
  }

  std::optional<double> number(const toml::table& t, const std::string& key, double min, double max) {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    const std::optional<double> v = node->value<double>();
    if (!node->is_number() || !v || !std::isfinite(*v) || *v < min || *v > max) {
      std::ostringstream range;
      range << min << " .. " << max;
      error(node, "'program." + key + "' must be a number in " + range.str());
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> string(const toml::table& t, const std::string& key, bool required) {
    const toml::node* node = t.get(key);
    if (node == nullptr) {
      if (required) error(&t, "missing key 'program." + key + "' (a string)");
      return std::nullopt;
    }
    if (!node->is_string() || node->as_string()->get().empty()) {
      error(node, "'program." + key + "' must be a non-empty string");
      return std::nullopt;
    }
    return std::string(node->as_string()->get());
  }

  Diagnostics diagnostics;

 private:
  std::string origin_;
};

bool knownKey(const std::string& key) {
  if (key.size() == 1 && std::isalnum(static_cast<unsigned char>(key[0]))) return true;
  for (const char* name : {"Left", "Right", "Up", "Down", "PageUp", "PageDown", "Plus", "Minus"})
    if (key == name) return true;
  return false;
}

const char* kKeyHint = "a letter or digit (\"K\"), or Left, Right, Up, Down, PageUp, PageDown, Plus, Minus";

}  // namespace

Diagnostics readProgramSection(const toml::table& root, const std::string& origin, std::optional<ProgramSpec>& program) {
  ProgramReader r(origin);
  const toml::node* node = root.get("program");
  if (node == nullptr) return {};
  const toml::table* t = node->as_table();
  if (t == nullptr) {
    r.error(node, "'program' must be a table: [program]");
    return r.diagnostics;
  }
  ProgramSpec spec;
  static const std::set<std::string> allowed = {
      "skeleton", "total", "build_timeout_seconds", "run_timeout_seconds", "memory_mib", "light_minus_x_key",
      "light_plus_x_key", "camera_keys", "light_step", "light_position", "position_tolerance", "material", "criteria"};
  for (const auto& [key, value] : *t) {
    if (allowed.count(std::string(key.str())) == 0) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      r.error(&value, "unknown key 'program." + std::string(key.str()) + "'", "allowed keys here: " + list);
    }
  }
  if (std::optional<std::string> skeleton = r.string(*t, "skeleton", true)) {
    std::filesystem::path path(*skeleton);
    if (path.is_relative()) {
      const std::filesystem::path base = std::filesystem::path(origin).parent_path();
      path = std::filesystem::absolute(base.empty() ? path : base / path).lexically_normal();
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec))
      r.error(t->get("skeleton"), "'program.skeleton' names " + path.string() + ", which is not a folder",
              "the folder of course files (Model/, models/, ...), relative to the rubric file");
    spec.skeleton = path;
  }
  spec.total = r.number(*t, "total", 0.0, 1000.0).value_or(0.0);
  spec.buildTimeoutSeconds = r.number(*t, "build_timeout_seconds", 5.0, 3600.0).value_or(spec.buildTimeoutSeconds);
  spec.runTimeoutSeconds = r.number(*t, "run_timeout_seconds", 2.0, 600.0).value_or(spec.runTimeoutSeconds);
  spec.memoryMiB = r.number(*t, "memory_mib", 512.0, 65536.0).value_or(spec.memoryMiB);
  for (auto [key, target] : {std::pair{"light_minus_x_key", &spec.lightMinusXKey}, std::pair{"light_plus_x_key", &spec.lightPlusXKey}}) {
    if (std::optional<std::string> k = r.string(*t, key, false)) {
      if (knownKey(*k)) *target = *k;
      else r.error(t->get(key), "'program." + std::string(key) + "' is \"" + *k + "\"", kKeyHint);
    }
  }
  if (const toml::node* keys = t->get("camera_keys")) {
    spec.cameraKeys.clear();
    const toml::array* array = keys->as_array();
    if (array == nullptr || array->empty()) {
      r.error(keys, "'program.camera_keys' must be a list of keys, like [\"Left\"]");
    } else {
      for (const toml::node& k : *array) {
        const std::optional<std::string> name = k.value<std::string>();
        if (!name || !knownKey(*name)) r.error(&k, "'program.camera_keys' holds a key the harness cannot send", kKeyHint);
        else spec.cameraKeys.push_back(*name);
      }
    }
  }
  spec.lightStep = r.number(*t, "light_step", 1e-4, 1e4);
  if (const toml::node* position = t->get("light_position")) {
    const toml::array* array = position->as_array();
    bool ok = array != nullptr && array->size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      const std::optional<double> v = (*array)[i].value<double>();
      ok = v && std::isfinite(*v);
      if (ok) spec.lightPosition[static_cast<glm::length_t>(i)] = *v;
    }
    if (!ok) r.error(position, "'program.light_position' must be three numbers, like [1, 0, 1] (world space, SCA)");
  }
  spec.positionTolerance = r.number(*t, "position_tolerance", 1e-6, 10.0).value_or(spec.positionTolerance);
  if (const toml::node* material = t->get("material")) {
    if (const toml::table* m = material->as_table()) {
      for (const auto& [key, value] : *m) {
        const std::string k(key.str());
        if (k != "name" && k != "diffuse_blue_min" && k != "diffuse_blue_margin" && k != "specular_min" && k != "tint" &&
            k != "shininess_min")
          r.error(&value, "unknown key 'program.material." + k + "'",
                  "allowed keys here: name, diffuse_blue_min, diffuse_blue_margin, specular_min, tint, shininess_min");
      }
      if (std::optional<std::string> name = r.string(*m, "name", false)) spec.material.name = *name;
      MaterialSpec& ms = spec.material;
      ms.diffuseBlueMin = r.number(*m, "diffuse_blue_min", 0.0, 1.0).value_or(ms.diffuseBlueMin);
      ms.diffuseBlueMargin = r.number(*m, "diffuse_blue_margin", 0.0, 1.0).value_or(ms.diffuseBlueMargin);
      ms.specularMin = r.number(*m, "specular_min", 0.0, 1.0).value_or(ms.specularMin);
      ms.tint = r.number(*m, "tint", 0.0, 1.0).value_or(ms.tint);
      ms.shininessMin = r.number(*m, "shininess_min", 0.0, 1000.0).value_or(ms.shininessMin);
    } else {
      r.error(material, "'program.material' must be a table: [program.material]");
    }
  }
  const toml::node* criteria = t->get("criteria");
  if (criteria == nullptr || !criteria->is_array_of_tables()) {
    r.error(criteria != nullptr ? criteria : node, "[program] needs criteria: one or more [[program.criteria]] tables");
  } else {
    std::set<std::string> ids;
    double sum = 0.0;
    for (const toml::node& item : *criteria->as_array()) {
      const toml::table& c = *item.as_table();
      for (const auto& [key, value] : c)
        if (key.str() != "id" && key.str() != "title" && key.str() != "check" && key.str() != "points")
          r.error(&value, "unknown key 'program.criteria." + std::string(key.str()) + "'", "allowed keys here: id, title, check, points");
      ProgramCriterion pc;
      pc.id = r.string(c, "id", true).value_or("");
      if (!pc.id.empty() && !ids.insert(pc.id).second) r.error(c.get("id"), "program criterion id '" + pc.id + "' is used twice");
      pc.title = r.string(c, "title", false).value_or(pc.id);
      if (std::optional<std::string> check = r.string(c, "check", true)) {
        if (std::optional<ProgramCheck> parsed = parseProgramCheck(*check)) pc.check = *parsed;
        else
          r.error(c.get("check"), "program criterion '" + pc.id + "' has check \"" + *check + "\"",
                  "use one of: builds, runs, material, light-position, light-uniforms, light-keys, light-follows-scene");
      }
      const toml::node* points = c.get("points");
      const std::optional<double> p = points != nullptr ? points->value<double>() : std::nullopt;
      if (!p || !std::isfinite(*p) || *p < 0.0 || *p > 1000.0) r.error(points != nullptr ? points : &c, "'program.criteria.points' must be a number in 0 .. 1000");
      pc.points = p.value_or(0.0);
      sum += pc.points;
      spec.criteria.push_back(std::move(pc));
    }
    if (r.diagnostics.empty() && std::abs(sum - spec.total) > 1e-9) {
      std::ostringstream text;
      text << "the program criteria's points add up to " << sum << ", but program.total is " << spec.total;
      r.error(criteria, text.str(), "make the points of the [[program.criteria]] add up to program.total");
    }
  }
  if (r.diagnostics.empty()) program = std::move(spec);
  return r.diagnostics;
}

}  // namespace grader::rubric
