#include "grader/sandbox/protocol.h"

#include <cstring>
#include <nlohmann/json.hpp>

namespace grader::sandbox {
namespace {

using nlohmann::json;

json matrixJson(const glm::dmat4& m) {
  json out = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m[c][r]);
  return out;
}

glm::dmat4 matrixFrom(const json& j) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = j.at(static_cast<std::size_t>(c * 4 + r)).get<double>();
  return m;
}

json vec3Json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }
glm::dvec3 vec3From(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

json diagnosticsJson(const Diagnostics& diagnostics) {
  json out = json::array();
  for (const Diagnostic& d : diagnostics) {
    out.push_back({{"severity", severityName(d.severity)},
                   {"file", d.where.file},
                   {"line", d.where.line},
                   {"column", d.where.column},
                   {"message", d.message},
                   {"hint", d.hint}});
  }
  return out;
}

Diagnostics diagnosticsFrom(const json& j) {
  Diagnostics out;
  for (const json& d : j) {
    const std::string severity = d.at("severity").get<std::string>();
    out.push_back({severity == "warning" ? Severity::Warning : severity == "note" ? Severity::Note : Severity::Error,
                   {d.at("file").get<std::string>(), d.at("line").get<int>(), d.at("column").get<int>()},
                   d.at("message").get<std::string>(),
                   d.at("hint").get<std::string>()});
  }
  return out;
}

GlslType typeFrom(const json& j) { return parseGlslType(j.get<std::string>()).value_or(GlslType::Other); }

json variablesJson(const std::vector<InterfaceVariable>& variables) {
  json out = json::array();
  for (const InterfaceVariable& v : variables)
    out.push_back({{"name", v.name}, {"type", glslTypeName(v.type)}, {"typeName", v.typeName}, {"line", v.line},
                   {"live", v.live}});
  return out;
}

std::vector<InterfaceVariable> variablesFrom(const json& j) {
  std::vector<InterfaceVariable> out;
  for (const json& v : j)
    out.push_back({v.at("name").get<std::string>(), typeFrom(v.at("type")), v.at("typeName").get<std::string>(),
                   v.at("line").get<int>(), v.at("live").get<bool>(), {}});
  return out;
}

json interfaceJson(const ShaderInterface& s) {
  json constants = json::array();
  for (const ConstantGlobal& c : s.constants)
    constants.push_back({{"name", c.name}, {"type", glslTypeName(c.type)}, {"value", c.value}, {"line", c.line},
                         {"const", c.isConst}});
  json codeConstants = json::array();
  for (const CodeConstant& c : s.codeConstants)
    codeConstants.push_back({{"type", glslTypeName(c.type)}, {"value", c.value}, {"line", c.line}});
  return {{"inputs", variablesJson(s.inputs)},
          {"uniforms", variablesJson(s.uniforms)},
          {"outputs", variablesJson(s.outputs)},
          {"constants", constants},
          {"codeConstants", codeConstants}};
}

ShaderInterface interfaceFrom(const json& j) {
  ShaderInterface s{variablesFrom(j.at("inputs")), variablesFrom(j.at("uniforms")), variablesFrom(j.at("outputs")), {}, {}};
  for (const json& c : j.at("constants"))
    s.constants.push_back({c.at("name").get<std::string>(), typeFrom(c.at("type")),
                           c.at("value").get<std::vector<double>>(), c.at("line").get<int>(),
                           c.at("const").get<bool>(), {}});
  for (const json& c : j.at("codeConstants"))
    s.codeConstants.push_back({typeFrom(c.at("type")), c.at("value").get<std::vector<double>>(), c.at("line").get<int>(), {}});
  return s;
}

const char* factKindName(SourceFact::Kind kind) {
  switch (kind) {
    case SourceFact::Kind::Use: return "use";
    case SourceFact::Kind::Call: return "call";
    case SourceFact::Kind::Assign: return "assign";
  }
  return "use";
}

json factsJson(const SourceFacts& facts) {
  json out = json::array();
  for (const SourceFact& f : facts)
    out.push_back(json::array({factKindName(f.kind), f.name, f.line, f.function}));
  return out;
}

SourceFacts factsFrom(const json& j) {
  SourceFacts facts;
  for (const json& f : j) {
    const std::string kind = f.at(0).get<std::string>();
    facts.push_back({kind == "call" ? SourceFact::Kind::Call : kind == "assign" ? SourceFact::Kind::Assign : SourceFact::Kind::Use,
                     f.at(1).get<std::string>(), f.at(2).get<int>(), f.at(3).get<std::string>()});
  }
  return facts;
}

/// A formula as it travels: its text, parsed again (the rubric's loader checked it).
rubric::Formula formulaFrom(const json& j) {
  Result<rubric::Formula> formula = rubric::Formula::parse(j.get<std::string>());
  if (!formula) throw std::runtime_error("a derived uniform's formula does not parse: " + formula.diagnostics().front().message);
  return std::move(formula).value();
}

json bindingJson(const bind::Binding& b) {
  json roles = json::array();
  for (const bind::RoleBinding& r : b.roles)
    roles.push_back({{"role", rubric::roleKey(r.role)}, {"kind", bind::bindingKindName(r.kind)}, {"name", r.name},
                     {"type", glslTypeName(r.type)}, {"live", r.live}, {"constant", r.constant}, {"line", r.line},
                     {"file", r.file}, {"evidence", bind::evidenceName(r.evidence)}});
  json derived = json::array();
  for (const bind::DerivedBinding& d : b.derived)
    derived.push_back({{"name", d.name}, {"type", glslTypeName(d.type)}, {"line", d.line}, {"formula", d.formula.text()}});
  json extras = json::array();
  for (const bind::ExtraUniform& e : b.extraUniforms)
    extras.push_back({{"name", e.name}, {"type", glslTypeName(e.type)}, {"line", e.line}, {"value", e.value},
                      {"live", e.live}, {"file", e.file}});
  return {{"roles", roles},
          {"normalMatrixSpace", b.normalMatrixSpace == bind::NormalMatrixSpace::World ? "world" : "eye"},
          {"extraUniforms", extras},
          {"derived", derived},
          {"notes", diagnosticsJson(b.notes)}};
}

bind::Binding bindingFrom(const json& j) {
  bind::Binding b;
  for (const json& r : j.at("roles")) {
    bind::RoleBinding rb;
    rb.role = rubric::parseRoleKey(r.at("role").get<std::string>()).value();
    const std::string kind = r.at("kind").get<std::string>();
    for (bind::BindingKind k : {bind::BindingKind::Attribute, bind::BindingKind::Uniform, bind::BindingKind::Output,
                                bind::BindingKind::Constant, bind::BindingKind::Absent})
      if (kind == bind::bindingKindName(k)) rb.kind = k;
    rb.name = r.at("name").get<std::string>();
    rb.type = typeFrom(r.at("type"));
    rb.live = r.at("live").get<bool>();
    rb.constant = r.at("constant").get<std::vector<double>>();
    rb.line = r.at("line").get<int>();
    rb.file = r.at("file").get<std::string>();
    const std::string evidence = r.at("evidence").get<std::string>();
    for (bind::Evidence e : {bind::Evidence::None, bind::Evidence::Name, bind::Evidence::Experiment, bind::Evidence::Hint})
      if (evidence == bind::evidenceName(e)) rb.evidence = e;
    b.roles.push_back(std::move(rb));
  }
  if (b.roles.size() != rubric::kRoleCount) throw std::runtime_error("binding does not list every role");
  b.normalMatrixSpace = j.value("normalMatrixSpace", std::string("eye")) == "world" ? bind::NormalMatrixSpace::World
                                                                                    : bind::NormalMatrixSpace::Eye;
  for (const json& e : j.at("extraUniforms"))
    b.extraUniforms.push_back({e.at("name").get<std::string>(), typeFrom(e.at("type")), e.at("line").get<int>(),
                               e.at("value").get<std::vector<double>>(), e.at("live").get<bool>(),
                               e.at("file").get<std::string>()});
  for (const json& d : j.at("derived"))
    b.derived.push_back({d.at("name").get<std::string>(), typeFrom(d.at("type")), d.at("line").get<int>(),
                         formulaFrom(d.at("formula"))});
  b.notes = diagnosticsFrom(j.at("notes"));
  return b;
}

constexpr WorkerStatus kStatuses[] = {WorkerStatus::Ok,          WorkerStatus::InvalidSource, WorkerStatus::CompileError,
                                      WorkerStatus::InterfaceError, WorkerStatus::GlRejected, WorkerStatus::DrawFailed,
                                      WorkerStatus::InternalError, WorkerStatus::NeedsMesaDefaults};

constexpr std::size_t kFloatsPerVertex = 7;

}  // namespace

const char* workerStatusName(WorkerStatus status) {
  switch (status) {
    case WorkerStatus::Ok: return "ok";
    case WorkerStatus::InvalidSource: return "invalid-source";
    case WorkerStatus::CompileError: return "compile-error";
    case WorkerStatus::InterfaceError: return "interface-error";
    case WorkerStatus::GlRejected: return "gl-rejected";
    case WorkerStatus::DrawFailed: return "draw-failed";
    case WorkerStatus::InternalError: return "internal-error";
    case WorkerStatus::NeedsMesaDefaults: return "needs-mesa-defaults";
  }
  return "internal-error";
}

namespace {

json lightJson(const Light& l) {
  return {{"position", vec3Json(l.position)}, {"colour", vec3Json(l.colour)}, {"ambient", vec3Json(l.ambient)}};
}
Light lightFrom(const json& j) { return {vec3From(j.at("position")), vec3From(j.at("colour")), vec3From(j.at("ambient"))}; }

json scenarioJson(const Scenario& s) {
  json objects = json::array();
  for (const ObjectPose& o : s.objects)
    objects.push_back({{"model", matrixJson(o.model)},
                       {"ambient", vec3Json(o.material.ambient)},
                       {"diffuse", vec3Json(o.material.diffuse)},
                       {"specular", vec3Json(o.material.specular)},
                       {"shininess", o.material.shininess}});
  json uniforms = json::array();
  for (const UniformOverride& u : s.uniforms) uniforms.push_back({{"name", u.name}, {"value", u.value}});
  return {{"id", s.id},
          {"view", matrixJson(s.view)},
          {"projection", matrixJson(s.projection)},
          {"light", lightJson(s.light)},
          {"objects", objects},
          {"uniforms", uniforms}};
}

Scenario scenarioFrom(const json& js) {
  Scenario s;
  s.id = js.at("id").get<std::string>();
  s.view = matrixFrom(js.at("view"));
  s.projection = matrixFrom(js.at("projection"));
  s.light = lightFrom(js.at("light"));
  for (const json& o : js.at("objects"))
    s.objects.push_back({matrixFrom(o.at("model")),
                         {vec3From(o.at("ambient")), vec3From(o.at("diffuse")), vec3From(o.at("specular")),
                          o.at("shininess").get<double>()}});
  for (const json& u : js.at("uniforms"))
    s.uniforms.push_back({u.at("name").get<std::string>(), u.at("value").get<std::vector<double>>()});
  return s;
}

json probeSettingsJson(const probe::ProbeSettings& p) {
  json models = json::array();
  for (const model::LightingModel m : p.models) models.push_back(model::lightingModelName(m));
  return {{"models", models},
          {"lightSpace", lightSpaceName(p.lightSpace)},
          {"fixed", {p.fixedPosition, p.fixedColour, p.fixedAmbient}},
          {"rubricLight", lightJson(p.rubricLight)},
          {"lightMayBeSentInEyeSpace", p.lightMayBeSentInEyeSpace},
          {"perFragment", p.perFragment},
          {"tolerances", {p.tolerances.colour, p.tolerances.position, p.tolerances.vertexShare}}};
}

probe::ProbeSettings probeSettingsFrom(const json& j) {
  probe::ProbeSettings p;
  p.models.clear();
  for (const json& m : j.at("models")) {
    const std::string name = m.get<std::string>();
    for (const model::LightingModel known :
         {model::LightingModel::Lambert, model::LightingModel::Phong, model::LightingModel::BlinnPhong})
      if (name == model::lightingModelName(known)) p.models.push_back(known);
  }
  if (p.models.empty()) throw std::runtime_error("probe settings name no lighting model");
  p.lightSpace = j.at("lightSpace").get<std::string>() == lightSpaceName(LightSpace::Eye) ? LightSpace::Eye : LightSpace::World;
  const json& fixed = j.at("fixed");
  p.fixedPosition = fixed.at(0).get<bool>();
  p.fixedColour = fixed.at(1).get<bool>();
  p.fixedAmbient = fixed.at(2).get<bool>();
  p.rubricLight = lightFrom(j.at("rubricLight"));
  p.lightMayBeSentInEyeSpace = j.at("lightMayBeSentInEyeSpace").get<bool>();
  p.perFragment = j.at("perFragment").get<bool>();
  const json& t = j.at("tolerances");
  p.tolerances = {t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>()};
  return p;
}

}  // namespace

std::string encodeRequest(const WorkerRequest& request) {
  json roles = json::array();
  for (const rubric::RoleSpec& r : request.roles)
    roles.push_back({{"role", rubric::roleKey(r.role)}, {"names", r.names}, {"required", r.required}});
  json scenarios = json::array();
  for (const Scenario& s : request.scenarios) scenarios.push_back(scenarioJson(s));
  json uniforms = json::array();
  for (const rubric::UniformSetting& u : request.uniforms) uniforms.push_back({{"name", u.name}, {"value", u.value}});
  json derived = json::array();
  for (const rubric::DerivedUniform& d : request.derived) derived.push_back({{"name", d.name}, {"formula", d.formula.text()}});
  json j{{"shaderFile", request.shaderFile},
              {"displayPath", request.displayPath},
              {"fragmentFile", request.fragmentFile},
              {"fragmentDisplayPath", request.fragmentDisplayPath},
              {"roles", roles},
              {"uniforms", uniforms},
              {"scenarios", scenarios},
              {"derived", derived},
              {"probe", probeSettingsJson(request.probe)},
              {"probeBase", scenarioJson(request.probeBase)},
              {"pictureSize", request.pictureSize}};
  if (request.pictureBinding) j["pictureBinding"] = bindingJson(*request.pictureBinding);
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Result<WorkerRequest> decodeRequest(std::string_view text) {
  try {
    const json j = json::parse(text);
    WorkerRequest request;
    request.shaderFile = j.at("shaderFile").get<std::string>();
    request.displayPath = j.at("displayPath").get<std::string>();
    request.fragmentFile = j.at("fragmentFile").get<std::string>();
    request.fragmentDisplayPath = j.at("fragmentDisplayPath").get<std::string>();
    for (const json& r : j.at("roles")) {
      std::optional<rubric::Role> role = rubric::parseRoleKey(r.at("role").get<std::string>());
      if (!role) return fail("worker request names an unknown role");
      request.roles.push_back({*role, r.at("names").get<std::vector<std::string>>(), r.at("required").get<bool>()});
    }
    for (const json& u : j.at("uniforms"))
      request.uniforms.push_back({u.at("name").get<std::string>(), u.at("value").get<std::vector<double>>()});
    for (const json& js : j.at("scenarios")) request.scenarios.push_back(scenarioFrom(js));
    for (const json& d : j.at("derived")) request.derived.push_back({d.at("name").get<std::string>(), formulaFrom(d.at("formula"))});
    request.probe = probeSettingsFrom(j.at("probe"));
    request.probeBase = scenarioFrom(j.at("probeBase"));
    request.pictureSize = j.at("pictureSize").get<int>();
    if (request.pictureSize < 1 || request.pictureSize > kMaxPictureSize) return fail("worker request's picture size is out of range");
    if (j.contains("pictureBinding")) request.pictureBinding = bindingFrom(j.at("pictureBinding"));
    return request;
  } catch (const std::exception& e) {
    return fail(std::string("malformed worker request: ") + e.what());
  }
}

std::string encodeResult(const WorkerResult& result) {
  json j{{"status", workerStatusName(result.status)},
         {"diagnostics", diagnosticsJson(result.diagnostics)},
         {"interface", interfaceJson(result.interface)},
         {"facts", factsJson(result.facts)},
         {"fragmentFacts", factsJson(result.fragmentFacts)},
         {"gl", result.glDescription},
         {"probe", {{"ran", result.probe.ran}, {"explained", result.probe.explained},
                    {"experiments", result.probe.experiments}}},
         {"timings", {{"validate", result.timings.validateSeconds}, {"run", result.timings.runSeconds}}},
         {"environment",
          {{"glslang", result.environment.glslangVersion},
           {"peakResidentKiB", result.environment.peakResidentKiB},
           {"glSettings", result.environment.glSettings}}}};
  if (result.binding) j["binding"] = bindingJson(*result.binding);
  json varyings = json::array();
  for (const VaryingFact& v : result.varyings)
    varyings.push_back({v.name, v.line, varyingMeaningKey(v.meaning), v.readByFragment});
  j["varyings"] = varyings;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string encodeOutputs(const std::vector<VertexOutputs>& outputs) {
  std::vector<float> values;
  for (const VertexOutputs& o : outputs) {
    for (std::size_t v = 0; v < o.size(); ++v) {
      for (int c = 0; c < 3; ++c) values.push_back(static_cast<float>(o.colour[v][c]));
      for (int c = 0; c < 4; ++c) values.push_back(static_cast<float>(o.clipPosition[v][c]));
    }
  }
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
}

std::string encodePictures(const std::vector<PixelPicture>& pictures) {
  std::string bytes;
  for (const PixelPicture& p : pictures) {
    bytes.append(reinterpret_cast<const char*>(p.colour.data()), p.colour.size() * sizeof(float));
    bytes.append(reinterpret_cast<const char*>(p.surface.data()), p.surface.size() * sizeof(float));
  }
  return bytes;
}

std::string encodeFrame(FrameKind kind, std::string_view payload) {
  std::string frame(5, '\0');
  frame[0] = static_cast<char>(kind);
  const auto length = static_cast<std::uint32_t>(payload.size());
  for (int i = 0; i < 4; ++i) frame[static_cast<std::size_t>(1 + i)] = static_cast<char>((length >> (8 * i)) & 0xFF);
  frame.append(payload);
  return frame;
}

namespace {

std::uint32_t littleEndian32(std::string_view bytes) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  return value;
}

bool knownFrameKind(char kind) {
  return kind == static_cast<char>(FrameKind::Stage) || kind == static_cast<char>(FrameKind::Result) ||
         kind == static_cast<char>(FrameKind::Outputs) || kind == static_cast<char>(FrameKind::Pictures);
}

}  // namespace

std::string encodeRequestFrame(const WorkerRequest& request) {
  const std::string body = encodeRequest(request);
  std::string frame(4, '\0');
  const auto length = static_cast<std::uint32_t>(body.size());
  for (std::size_t i = 0; i < 4; ++i) frame[i] = static_cast<char>((length >> (8 * i)) & 0xFF);
  return frame + body;
}

ResponseScan scanResponse(std::string_view stream) {
  ResponseScan scan;
  std::size_t at = 0;
  while (stream.size() - at >= 5) {
    const char kind = stream[at];
    if (!knownFrameKind(kind)) {
      scan.state = ResponseScan::State::Malformed;
      return scan;
    }
    const std::uint32_t length = littleEndian32(stream.substr(at + 1, 4));
    if (stream.size() - at - 5 < length) break;
    if (kind == static_cast<char>(FrameKind::Stage)) scan.lastStage = std::string(stream.substr(at + 5, length));
    at += 5 + length;
    if (kind == static_cast<char>(FrameKind::Result)) {
      scan.state = ResponseScan::State::Complete;
      scan.size = at;
      return scan;
    }
  }
  return scan;
}

Result<WorkerResult> decodeResponse(std::string_view stream, const WorkerRequest& request, std::size_t vertexCount,
                                    std::string& lastStage) {
  const std::size_t scenarioCount = request.scenarios.size();
  std::optional<WorkerResult> result;
  std::optional<std::string_view> outputs, pictures;
  std::size_t at = 0;
  while (at < stream.size()) {
    if (stream.size() - at < 5) return fail("worker response ends inside a frame header");
    const char kind = stream[at];
    const std::uint32_t length = littleEndian32(stream.substr(at + 1, 4));
    at += 5;
    if (stream.size() - at < length) return fail("worker response ends inside a frame");
    const std::string_view payload = stream.substr(at, length);
    at += length;
    if (kind == static_cast<char>(FrameKind::Stage)) {
      lastStage = std::string(payload);
    } else if (kind == static_cast<char>(FrameKind::Outputs)) {
      outputs = payload;
    } else if (kind == static_cast<char>(FrameKind::Pictures)) {
      pictures = payload;
    } else if (kind == static_cast<char>(FrameKind::Result)) {
      try {
        const json j = json::parse(payload);
        WorkerResult r;
        const std::string status = j.at("status").get<std::string>();
        for (WorkerStatus s : kStatuses)
          if (status == workerStatusName(s)) r.status = s;
        r.diagnostics = diagnosticsFrom(j.at("diagnostics"));
        r.interface = interfaceFrom(j.at("interface"));
        r.facts = factsFrom(j.at("facts"));
        r.fragmentFacts = factsFrom(j.at("fragmentFacts"));
        r.glDescription = j.at("gl").get<std::string>();
        const json& probe = j.at("probe");
        r.probe = {probe.at("experiments").get<std::size_t>(), probe.at("explained").get<bool>(),
                   probe.at("ran").get<bool>()};
        r.timings = {j.at("timings").at("validate").get<double>(), j.at("timings").at("run").get<double>()};
        r.environment = {j.at("environment").at("glslang").get<std::string>(),
                         j.at("environment").at("peakResidentKiB").get<std::uint64_t>(),
                         j.at("environment").at("glSettings").get<std::string>()};
        if (j.contains("binding")) r.binding = bindingFrom(j.at("binding"));
        for (const json& v : j.at("varyings")) {
          VaryingFact fact{v.at(0).get<std::string>(), v.at(1).get<int>(), VaryingMeaning::Other, v.at(3).get<bool>()};
          const std::string key = v.at(2).get<std::string>();
          bool known = false;
          for (int m = 0; m <= static_cast<int>(VaryingMeaning::Other); ++m)
            if (key == varyingMeaningKey(static_cast<VaryingMeaning>(m))) fact.meaning = static_cast<VaryingMeaning>(m), known = true;
          if (!known) throw std::runtime_error("unknown meaning of a varying: " + key);
          r.varyings.push_back(std::move(fact));
        }
        result = std::move(r);
      } catch (const std::exception& e) {
        return fail(std::string("malformed worker result: ") + e.what());
      }
    } else {
      return fail("worker response holds an unknown frame");
    }
  }
  if (!result) return fail("worker response has no result");
  // A picture job answers with pictures, a grading job with outputs: never the other's frame.
  if (request.pictureBinding ? outputs.has_value() : pictures.has_value())
    return fail(request.pictureBinding ? "a picture job's response holds outputs" : "a grading job's response holds pictures");
  if (request.pictureBinding && (request.pictureSize < 1 || request.pictureSize > kMaxPictureSize))
    return fail("the picture size asked for is out of range");
  if (result->status == WorkerStatus::Ok && request.pictureBinding) {
    const auto size = static_cast<std::size_t>(request.pictureSize);
    const std::size_t perPicture = size * size * 7;
    const std::size_t expected = scenarioCount * perPicture * sizeof(float);
    if (!pictures || pictures->size() != expected) {
      return fail("worker pictures have " + std::to_string(pictures ? pictures->size() : 0) + " bytes, expected " +
                  std::to_string(expected));
    }
    for (std::size_t s = 0; s < scenarioCount; ++s) {
      PixelPicture p{request.scenarios[s].id, request.pictureSize, std::vector<float>(size * size * 3),
                     std::vector<float>(size * size * 4)};
      const char* from = pictures->data() + s * perPicture * sizeof(float);
      std::memcpy(p.colour.data(), from, p.colour.size() * sizeof(float));
      std::memcpy(p.surface.data(), from + p.colour.size() * sizeof(float), p.surface.size() * sizeof(float));
      result->pictures.push_back(std::move(p));
    }
  } else if (result->status == WorkerStatus::Ok) {
    if (!result->binding) return fail("worker result is ok but has no binding");
    const std::size_t expected = scenarioCount * vertexCount * kFloatsPerVertex * sizeof(float);
    if (!outputs || outputs->size() != expected) {
      return fail("worker outputs have " + std::to_string(outputs ? outputs->size() : 0) + " bytes, expected " +
                  std::to_string(expected));
    }
    std::vector<float> values(expected / sizeof(float));
    std::memcpy(values.data(), outputs->data(), expected);
    std::size_t i = 0;
    for (std::size_t s = 0; s < scenarioCount; ++s) {
      VertexOutputs o;
      o.colour.reserve(vertexCount);
      o.clipPosition.reserve(vertexCount);
      for (std::size_t v = 0; v < vertexCount; ++v, i += kFloatsPerVertex) {
        o.colour.emplace_back(values[i], values[i + 1], values[i + 2]);
        o.clipPosition.emplace_back(values[i + 3], values[i + 4], values[i + 5], values[i + 6]);
      }
      result->outputs.push_back(std::move(o));
    }
  }
  return std::move(*result);
}

}  // namespace grader::sandbox
