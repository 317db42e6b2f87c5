#include "grader/run/harness_run.h"

#include "grader/glsl/info_log.h"

#include <algorithm>

namespace grader::run {
namespace {

using rubric::Role;

std::vector<float> flatten(const std::vector<glm::dvec3>& values) {
  std::vector<float> out;
  out.reserve(values.size() * 3);
  for (const glm::dvec3& v : values) {
    out.push_back(static_cast<float>(v.x));
    out.push_back(static_cast<float>(v.y));
    out.push_back(static_cast<float>(v.z));
  }
  return out;
}

/// The value for a vec3-or-vec4 uniform: a vec4 position is a point (w = 1); a vec4 colour is opaque (a = 1).
gl::UniformValue vectorValue(const glm::dvec3& v, GlslType type) {
  if (type == GlslType::Vec4) return glm::vec4(glm::vec3(v), 1.0f);
  if (type == GlslType::Float) return static_cast<float>(model::greyOf(v).x);  // a grey light's one value
  return glm::vec3(v);
}

/// The value the harness gives an extra uniform: the rubric's (`value`, sized for `type`), else zero.
std::optional<gl::UniformValue> extraValue(GlslType type, const std::vector<double>& value) {
  const auto at = [&](std::size_t i) { return i < value.size() ? static_cast<float>(value[i]) : 0.0f; };
  switch (type) {
    case GlslType::Float: return at(0);
    case GlslType::Int:
    case GlslType::Bool: return static_cast<int>(at(0));
    case GlslType::Vec3: return glm::vec3(at(0), at(1), at(2));
    case GlslType::Vec4: return glm::vec4(at(0), at(1), at(2), at(3));
    case GlslType::Mat3: return glm::mat3(0.0f);
    case GlslType::Mat4: return glm::mat4(0.0f);
    default: return std::nullopt;  // samplers, arrays, vec2: left at GL's default (0)
  }
}

/// A uniform's value from numbers as the rubric writes them, for the uniform's declared type.
std::optional<gl::UniformValue> overrideValue(GlslType type, const std::vector<double>& value) {
  return extraValue(type, value);
}

/// A derived uniform's value as its declared type: a mat4 formula for a mat3 uniform is its upper-left 3x3, a vec3
/// for a vec4 a point (w = 1), as GLSL's constructors convert.
std::optional<gl::UniformValue> derivedValue(GlslType type, const rubric::FormulaValue& value) {
  switch (type) {
    case GlslType::Float:
      if (const double* f = std::get_if<double>(&value)) return static_cast<float>(*f);
      return std::nullopt;
    case GlslType::Vec3:
      if (const auto* v = std::get_if<glm::dvec3>(&value)) return glm::vec3(*v);
      if (const auto* v = std::get_if<glm::dvec4>(&value)) return glm::vec3(*v);
      return std::nullopt;
    case GlslType::Vec4:
      if (const auto* v = std::get_if<glm::dvec4>(&value)) return glm::vec4(*v);
      if (const auto* v = std::get_if<glm::dvec3>(&value)) return glm::vec4(glm::vec3(*v), 1.0f);
      return std::nullopt;
    case GlslType::Mat3:
      if (const auto* m = std::get_if<glm::dmat3>(&value)) return glm::mat3(*m);
      if (const auto* m = std::get_if<glm::dmat4>(&value)) return glm::mat3(glm::dmat3(*m));
      return std::nullopt;
    case GlslType::Mat4:
      if (const auto* m = std::get_if<glm::dmat4>(&value)) return glm::mat4(*m);
      if (const auto* m = std::get_if<glm::dmat3>(&value)) return glm::mat4(glm::dmat4(*m));
      return std::nullopt;
    default: return std::nullopt;
  }
}

class BatchBuilder {
 public:
  BatchBuilder(const bind::Binding& binding, const scene::HarnessScene& scene, LightSpace lightSpace)
      : binding_(binding), scene_(scene), lightSpace_(lightSpace) {
    for (const scene::HarnessObject& object : scene.objects) {
      geometry_.push_back({flatten(object.mesh.positions), flatten(object.mesh.normals)});
    }
  }

  gl::DrawBatch build(const Scenario& scenario, std::size_t objectIndex) const {
    const scene::HarnessObject& object = scene_.objects[objectIndex];
    const ObjectPose& pose = scenario.objects[objectIndex];
    const auto vertexCount = static_cast<int>(object.mesh.positions.size());
    gl::DrawBatch batch;
    batch.vertexCount = vertexCount;
    batch.triangles = object.mesh.triangles;

    addAttribute(batch, Role::Position, 3, geometry_[objectIndex].positions);
    addAttribute(batch, Role::Normal, 3, geometry_[objectIndex].normals);
    const Material& m = pose.material;
    addAttribute(batch, Role::MaterialAmbient, 3, repeat({m.ambient.x, m.ambient.y, m.ambient.z}, vertexCount));
    addAttribute(batch, Role::MaterialDiffuse, 3, repeat({m.diffuse.x, m.diffuse.y, m.diffuse.z}, vertexCount));
    addAttribute(batch, Role::MaterialSpecular, 3,
                 repeat({m.specular.x, m.specular.y, m.specular.z}, vertexCount));
    addAttribute(batch, Role::MaterialShininess, 1, repeat({m.shininess}, vertexCount));

    // Materials as uniforms (one per object) when the shader declares them so.
    addUniform(batch, Role::MaterialAmbient, vectorValue(m.ambient, binding_.of(Role::MaterialAmbient).type));
    addUniform(batch, Role::MaterialDiffuse, vectorValue(m.diffuse, binding_.of(Role::MaterialDiffuse).type));
    addUniform(batch, Role::MaterialSpecular, vectorValue(m.specular, binding_.of(Role::MaterialSpecular).type));
    addUniform(batch, Role::MaterialShininess, static_cast<float>(m.shininess));
    addUniform(batch, Role::CameraPosition,
               vectorValue(glm::dvec3(glm::inverse(scenario.view)[3]), binding_.of(Role::CameraPosition).type));
    addUniform(batch, Role::Projection, glm::mat4(scenario.projection));
    addUniform(batch, Role::View, glm::mat4(scenario.view));
    addUniform(batch, Role::Model, glm::mat4(pose.model));
    addUniform(batch, Role::LightPosition,
               vectorValue(scenario.light.position, binding_.of(Role::LightPosition).type));
    addUniform(batch, Role::LightColour, vectorValue(scenario.light.colour, binding_.of(Role::LightColour).type));
    addUniform(batch, Role::AmbientLight, vectorValue(scenario.light.ambient, binding_.of(Role::AmbientLight).type));

    // What the student's program would derive and send.
    const glm::dmat4 modelView = scenario.view * pose.model;
    const glm::dmat4 toLightingSpace =
        binding_.normalMatrixSpace == bind::NormalMatrixSpace::World ? pose.model : modelView;
    addUniform(batch, Role::NormalMatrix,
               binding_.of(Role::NormalMatrix).type == GlslType::Mat3
                   ? gl::UniformValue(glm::mat3(glm::inverse(glm::transpose(glm::dmat3(toLightingSpace)))))
                   : gl::UniformValue(glm::mat4(glm::inverse(glm::transpose(toLightingSpace)))));
    addUniform(batch, Role::ModelView, glm::mat4(modelView));
    addUniform(batch, Role::ModelViewProjection, glm::mat4(scenario.projection * modelView));
    const glm::dvec3 lightEye = lightSpace_ == LightSpace::Eye
                                    ? scenario.light.position
                                    : glm::dvec3(scenario.view * glm::dvec4(scenario.light.position, 1.0));
    addUniform(batch, Role::LightPositionEye, vectorValue(lightEye, binding_.of(Role::LightPositionEye).type));

    for (const bind::DerivedBinding& d : binding_.derived) {
      const rubric::FormulaValue value = d.formula.evaluate(rubric::formulaInputs(scenario, objectIndex, lightSpace_));
      if (std::optional<gl::UniformValue> v = derivedValue(d.type, value)) batch.uniforms.push_back({d.name, *v});
    }
    for (const bind::ExtraUniform& extra : binding_.extraUniforms) {
      const auto scenarioValue = std::find_if(scenario.uniforms.begin(), scenario.uniforms.end(),
                                              [&](const UniformOverride& u) { return u.name == extra.name; });
      const std::vector<double>& value = scenarioValue != scenario.uniforms.end() ? scenarioValue->value : extra.value;
      if (std::optional<gl::UniformValue> v = overrideValue(extra.type, value)) batch.uniforms.push_back({extra.name, *v});
    }
    return batch;
  }

 private:
  struct Geometry {
    std::vector<float> positions;
    std::vector<float> normals;
  };

  static std::vector<float> repeat(std::initializer_list<double> value, int count) {
    std::vector<float> out;
    out.reserve(value.size() * static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
      for (double v : value) out.push_back(static_cast<float>(v));
    return out;
  }

  void addAttribute(gl::DrawBatch& batch, Role role, int components, std::vector<float> data) const {
    const bind::RoleBinding& b = binding_.of(role);
    if (b.kind == bind::BindingKind::Attribute) batch.attributes.push_back({b.name, components, std::move(data)});
  }

  void addUniform(gl::DrawBatch& batch, Role role, gl::UniformValue value) const {
    const bind::RoleBinding& b = binding_.of(role);
    if (b.kind == bind::BindingKind::Uniform) batch.uniforms.push_back({b.name, value});
  }

  const bind::Binding& binding_;
  const scene::HarnessScene& scene_;
  LightSpace lightSpace_;
  std::vector<Geometry> geometry_;
};

}  // namespace

int versionDirectiveLine(const std::string& source) {
  int line = 1;
  std::size_t lineStart = 0;
  while (lineStart < source.size()) {
    std::size_t at = source.find_first_not_of(" \t", lineStart);
    if (at != std::string::npos && source[at] == '#') {
      at = source.find_first_not_of(" \t", at + 1);
      if (at != std::string::npos && source.compare(at, 7, "version") == 0) return line;
    }
    const std::size_t end = source.find('\n', lineStart);
    if (end == std::string::npos) break;
    lineStart = end + 1;
    ++line;
  }
  return 0;
}

std::string withVersionDirective(const std::string& source) {
  return versionDirectiveLine(source) > 0 ? source : "#version 330 core\n#line 1\n" + source;
}

std::string harnessFragmentShader(const std::string& name, GlslType type) {
  const std::string colour = type == GlslType::Vec4 ? name + ".rgb" : name;
  return "#version 330 core\n"
         "// The harness's fragment shader for vertex-lit submissions: shows the interpolated vertex colour.\n"
         "// The grader renames `fcolor` (and its type) to the submission's own output when they differ.\n"
         "\n"
         "in " + std::string(glslTypeName(type)) + " " + name + ";\n"
         "out vec4 FragColor;\n"
         "\n"
         "void main()\n"
         "{\n"
         "    FragColor = vec4(" + colour + ", 1.0);\n"
         "}\n";
}

std::vector<InterfaceVariable> capturedOutputs(const bind::Binding& binding) {
  const bind::RoleBinding& output = binding.of(Role::OutputColour);
  if (output.kind == bind::BindingKind::Output) return {{output.name, output.type, glslTypeName(output.type), output.line, output.live, {}}};
  std::vector<InterfaceVariable> outputs;
  for (const InterfaceVariable& out : binding.outputs)
    if (out.live) outputs.push_back(out);
  return outputs;
}

gl::ProgramSource harnessProgram(const std::string& vertexSource, const bind::Binding& binding) {
  const std::vector<InterfaceVariable> outputs = capturedOutputs(binding);
  gl::ProgramSource source{withVersionDirective(vertexSource), "", {}};
  if (!outputs.empty()) source.fragment = harnessFragmentShader(outputs.front().name, outputs.front().type);
  for (const InterfaceVariable& out : outputs) source.capturedVaryings.push_back(out.name);
  source.capturedVaryings.push_back("gl_Position");
  return source;
}

std::vector<std::vector<gl::DrawBatch>> harnessDrawBatches(const bind::Binding& binding,
                                                           const scene::HarnessScene& scene,
                                                           const std::vector<Scenario>& scenarios,
                                                           LightSpace lightSpace) {
  const BatchBuilder builder(binding, scene, lightSpace);
  std::vector<std::vector<gl::DrawBatch>> batches(scenarios.size());
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    for (std::size_t o = 0; o < scene.objects.size(); ++o) batches[s].push_back(builder.build(scenarios[s], o));
  return batches;
}

namespace {

/// Mesa drops an output that no path to the end of main() writes (after a loop that never ends, say); the
/// harness's capture of it then fails to link with "Transform feedback varying X undeclared." That is the
/// harness's wording: the student reads what their shader does instead.
void explainMissingCapture(Diagnostic& d) {
  const std::string prefix = "Transform feedback varying ";
  const std::size_t at = d.message.find(prefix);
  const std::size_t end = d.message.find(" undeclared", at == std::string::npos ? 0 : at);
  if (at == std::string::npos || end == std::string::npos) return;
  const std::string variable = d.message.substr(at + prefix.size(), end - at - prefix.size());
  d.message = "the GL finds no value of " + variable + " when main() ends: your shader never reaches the end of "
              "main() with " + variable + " written (a loop that never ends, such as while (true) without a break, "
              "or a return before it is set)";
  d.hint = "make every loop end, and set " + variable + " on every path through main()";
}

}  // namespace

ProgramBuildOutcome buildHarnessProgram(gl::GlBackend& backend, const std::string& vertexSource,
                                        const std::string& file, const bind::Binding& binding) {
  ProgramBuildOutcome outcome;
  const gl::ProgramSource source = harnessProgram(vertexSource, binding);
  const gl::ProgramBuild build = backend.buildProgram(source);
  if (build.program) {
    outcome.program = BuiltProgram{*build.program, capturedOutputs(binding)};
    return outcome;
  }
  outcome.diagnostics = glsl::parseMesaLog(build.vertexLog, file);
  Diagnostics link = glsl::parseMesaLog(build.linkLog, file);
  for (Diagnostic& d : link) explainMissingCapture(d);
  outcome.diagnostics.insert(outcome.diagnostics.end(), link.begin(), link.end());
  if (outcome.diagnostics.empty())
    outcome.diagnostics.push_back({Severity::Error, {file, 0, 0}, "the GL compiler rejected the shader", ""});
  return outcome;
}

Result<std::vector<CapturedScenario>> captureScenarios(gl::GlBackend& backend, const BuiltProgram& program,
                                                       const bind::Binding& binding, const scene::HarnessScene& scene,
                                                       const std::vector<Scenario>& scenarios, LightSpace lightSpace) {
  std::vector<CapturedScenario> captured;
  captured.reserve(scenarios.size());
  const std::vector<std::vector<gl::DrawBatch>> batches = harnessDrawBatches(binding, scene, scenarios, lightSpace);
  for (const std::vector<gl::DrawBatch>& scenarioBatches : batches) {
    CapturedScenario scenario;
    scenario.colours.resize(program.outputs.size());
    for (std::vector<glm::dvec3>& c : scenario.colours) c.reserve(scene.vertexCount());
    scenario.clipPositions.reserve(scene.vertexCount());
    for (const gl::DrawBatch& batch : scenarioBatches) {
      Result<gl::Capture> capture = backend.capture(program.id, batch);
      if (!capture) return capture.failure();
      for (std::size_t o = 0; o < program.outputs.size(); ++o) {
        const gl::CapturedVarying& colour = capture->varyings[o];
        for (int v = 0; v < capture->vertexCount; ++v) {
          const float* c = &colour.values[static_cast<std::size_t>(v * colour.components)];
          scenario.colours[o].emplace_back(c[0], colour.components > 1 ? c[1] : 0.0f, colour.components > 2 ? c[2] : 0.0f);
        }
      }
      const gl::CapturedVarying& position = capture->varyings.back();
      for (int v = 0; v < capture->vertexCount; ++v) {
        const float* p = &position.values[static_cast<std::size_t>(v * position.components)];
        scenario.clipPositions.emplace_back(p[0], p[1], p[2], p[3]);
      }
    }
    captured.push_back(std::move(scenario));
  }
  return captured;
}

VertexOutputs outputsOf(const CapturedScenario& captured, std::size_t output) {
  VertexOutputs outputs;
  outputs.colour = captured.colours[output];
  outputs.clipPosition = captured.clipPositions;
  return outputs;
}

HarnessRun collectOutputs(const Result<std::vector<CapturedScenario>>& captured,
                          const std::vector<InterfaceVariable>& outputs, const bind::Binding& binding) {
  HarnessRun run;
  if (!captured) {
    run.status = RunStatus::DrawFailed;
    run.diagnostics = captured.diagnostics();
    return run;
  }
  if (outputs.empty()) {
    run.status = RunStatus::DrawFailed;
    run.diagnostics.push_back({Severity::Error, {}, "the program has no output colour to capture", ""});
    return run;
  }
  std::size_t output = 0;
  for (std::size_t o = 0; o < outputs.size(); ++o)
    if (outputs[o].name == binding.of(Role::OutputColour).name) output = o;
  for (const CapturedScenario& c : *captured) run.outputs.push_back(outputsOf(c, output));
  return run;
}

HarnessRun runScenarios(gl::GlBackend& backend, const BuiltProgram& program, const bind::Binding& binding,
                        const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios, LightSpace lightSpace) {
  return collectOutputs(captureScenarios(backend, program, binding, scene, scenarios, lightSpace), program.outputs,
                        binding);
}

HarnessRun runScenarios(gl::GlBackend& backend, const std::string& vertexSource, const std::string& file,
                        const bind::Binding& binding, const scene::HarnessScene& scene,
                        const std::vector<Scenario>& scenarios, LightSpace lightSpace,
                        const RunStageListener& onStage) {
  onStage("gl-compile");
  const ProgramBuildOutcome build = buildHarnessProgram(backend, vertexSource, file, binding);
  if (!build.program) {
    HarnessRun run;
    run.status = RunStatus::GlRejected;
    run.diagnostics = build.diagnostics;
    return run;
  }
  onStage("gl-draw");
  HarnessRun run = runScenarios(backend, *build.program, binding, scene, scenarios, lightSpace);
  backend.releaseProgram(build.program->id);
  return run;
}

}  // namespace grader::run
