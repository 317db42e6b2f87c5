#include "grader/sandbox/worker_job.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "grader/bind/binding.h"
#include "grader/glsl/fast_gl.h"
#include "grader/glsl/source.h"
#include "grader/probe/probe.h"
#include "grader/raster/atlas_run.h"
#include "grader/raster/pixel_pictures.h"
#include "grader/run/harness_run.h"
#include "grader/scene/fragment_samples.h"

namespace grader::sandbox {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

WorkerResult failed(WorkerStatus status, Diagnostics diagnostics) {
  WorkerResult result;
  result.status = status;
  result.diagnostics = std::move(diagnostics);
  return result;
}

/// A shader file's text through prepareSource; on failure `refused` says why (an unreadable file is the
/// machine's or the instructor's, an invalid one the student's).
std::optional<glsl::PreparedSource> readShader(const std::string& file, const std::string& displayPath,
                                               WorkerResult& refused) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    refused = failed(WorkerStatus::InternalError, {{Severity::Error, {displayPath, 0, 0}, "cannot read " + displayPath, ""}});
    return std::nullopt;
  }
  // Read at most one byte past the limit: a 10 GB file must not be loaded to be refused.
  std::string bytes(glsl::kMaxShaderBytes + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  Result<glsl::PreparedSource> prepared = glsl::prepareSource(bytes, displayPath);
  if (!prepared) {
    refused = failed(WorkerStatus::InvalidSource, prepared.diagnostics());
    return std::nullopt;
  }
  return std::move(prepared).value();
}

/// What the student handed in, validated: one vertex shader, or a vertex + fragment pair.
struct Validated {
  std::string vertexText;
  std::string fragmentText;  ///< empty for the vertex path
  ShaderInterface interface;  ///< the pair's, as the binding sees it (bind::pairInterface)
  SourceFacts facts;
  SourceFacts fragmentFacts;
  /// On the fragment path: the vertex shader's outputs whose meaning is found, and the fragment shader's own
  /// interface.
  std::vector<InterfaceVariable> varyings;
  ShaderInterface fragmentInterface;
  std::vector<int> operations;  ///< of both shaders (glsl/fast_gl.h)
};

/// The GL context, created on first use (the "gl-context" stage); false with `result` saying why not.
bool ensureBackend(WorkerContext& context, WorkerResult& result, const StageListener& onStage) {
  if (!context.backend) {
    onStage("gl-context");
    Result<std::unique_ptr<gl::GlBackend>> backend = gl::createOsMesaBackend();
    if (!backend) {
      result.status = WorkerStatus::InternalError;
      result.diagnostics.insert(result.diagnostics.end(), backend.diagnostics().begin(), backend.diagnostics().end());
      return false;
    }
    context.backend = std::move(backend).value();
  }
  result.glDescription = context.backend->description();
  return true;
}

/// The fragment path's pictures of a pair that was graded (so it compiles, links and runs): the pair drawn as
/// the student's program would draw it, and the surface pass (raster/pixel_pictures.h).
WorkerResult performPictureJob(WorkerContext& context, const WorkerRequest& request, const StageListener& onStage) {
  onStage("read");
  WorkerResult result;
  std::optional<glsl::PreparedSource> vertex = readShader(request.shaderFile, request.displayPath, result);
  if (!vertex) return result;
  std::optional<glsl::PreparedSource> fragment = readShader(request.fragmentFile, request.fragmentDisplayPath, result);
  if (!fragment) return result;
  if (!ensureBackend(context, result, onStage)) return result;
  gl::GlBackend& gl = *context.backend;
  const Clock::time_point runStart = Clock::now();
  onStage("gl-compile");
  if (!context.surfaceProgram) {
    const gl::ProgramBuild surface = gl.buildProgram(raster::surfaceProgram());
    if (!surface.program) {
      result.status = WorkerStatus::InternalError;
      result.diagnostics.push_back({Severity::Error, {}, "the grader's surface pass does not compile: " + surface.vertexLog +
                                                             surface.fragmentLog + surface.linkLog, ""});
      return result;
    }
    context.surfaceProgram = *surface.program;
  }
  const run::ProgramBuildOutcome build = raster::buildPictureProgram(gl, vertex->text, request.displayPath, fragment->text,
                                                                     request.fragmentDisplayPath);
  if (!build.program) {
    result.status = WorkerStatus::GlRejected;
    result.diagnostics = build.diagnostics;
    return result;
  }
  onStage("gl-draw");
  Result<std::vector<PixelPicture>> pictures =
      raster::drawPixelPictures(gl, build.program->id, *context.surfaceProgram, *request.pictureBinding, context.scene,
                                request.scenarios, request.probe.lightSpace, request.pictureSize,
                                glm::vec3(kPictureBackground[0], kPictureBackground[1], kPictureBackground[2]));
  gl.releaseProgram(build.program->id);
  result.timings.runSeconds = secondsSince(runStart);
  if (!pictures) {
    result.status = WorkerStatus::DrawFailed;
    result.diagnostics = pictures.diagnostics();
    return result;
  }
  result.status = WorkerStatus::Ok;
  result.pictures = std::move(pictures).value();
  return result;
}

}  // namespace

WorkerResult performJob(WorkerContext& context, const WorkerRequest& request, const StageListener& onStage) {
  if (request.pictureBinding) return performPictureJob(context, request, onStage);
  const bool perFragment = !request.fragmentFile.empty();
  onStage("read");
  WorkerResult refused;
  std::optional<glsl::PreparedSource> vertex = readShader(request.shaderFile, request.displayPath, refused);
  if (!vertex) return refused;
  std::optional<glsl::PreparedSource> fragment;
  if (perFragment) {
    fragment = readShader(request.fragmentFile, request.fragmentDisplayPath, refused);
    if (!fragment) return refused;
  }

  onStage("validate");
  const Clock::time_point validateStart = Clock::now();
  WorkerResult result;
  Validated validated;
  validated.vertexText = vertex->text;
  result.diagnostics = vertex->warnings;
  bool compiled = true;
  {
    glsl::Validation v = glsl::validateShader(context.glslang, {request.displayPath, vertex->text}, glsl::ShaderStage::Vertex);
    result.diagnostics.insert(result.diagnostics.end(), v.diagnostics.begin(), v.diagnostics.end());
    compiled = v.compiled;
    validated.varyings = raster::meantVaryings(v.interface);
    validated.interface = std::move(v.interface);
    validated.facts = std::move(v.facts);
    validated.operations = std::move(v.operations);
  }
  if (perFragment) {
    validated.fragmentText = fragment->text;
    result.diagnostics.insert(result.diagnostics.end(), fragment->warnings.begin(), fragment->warnings.end());
    glsl::Validation f =
        glsl::validateShader(context.glslang, {request.fragmentDisplayPath, fragment->text}, glsl::ShaderStage::Fragment);
    result.diagnostics.insert(result.diagnostics.end(), f.diagnostics.begin(), f.diagnostics.end());
    compiled = compiled && f.compiled;
    if (compiled) {
      if (std::optional<Diagnostic> unwritten =
              bind::unwrittenVarying(validated.interface, f.interface, request.fragmentDisplayPath)) {
        result.diagnostics.push_back(*unwritten);
        compiled = false;
      }
    }
    validated.interface = bind::pairInterface(validated.interface, f.interface, request.fragmentDisplayPath);
    validated.fragmentFacts = std::move(f.facts);
    validated.fragmentInterface = std::move(f.interface);
    validated.operations.insert(validated.operations.end(), f.operations.begin(), f.operations.end());
  }
  result.timings.validateSeconds = secondsSince(validateStart);
  result.interface = validated.interface;
  result.facts = validated.facts;
  result.fragmentFacts = validated.fragmentFacts;
  if (!compiled) {
    result.status = WorkerStatus::CompileError;
    return result;
  }

  onStage("bind");
  // The output colour is the fragment shader's on the fragment path: its file is the one the messages name.
  const std::string& outputFile = perFragment ? request.fragmentDisplayPath : request.displayPath;
  Result<bind::Binding> named =
      bind::bindInterface(validated.interface, request.roles, request.displayPath, request.uniforms, request.derived);
  if (!named) {
    result.status = WorkerStatus::InterfaceError;
    result.diagnostics.insert(result.diagnostics.end(), named.diagnostics().begin(), named.diagnostics().end());
    return result;
  }
  bind::Binding binding = std::move(named).value();
  // An output colour declared but never written: the GL would drop it and say only that the harness's
  // capture has nothing to capture. Say what the student did instead.
  const bind::RoleBinding& output = binding.of(rubric::Role::OutputColour);
  const SourceFacts& outputFacts = perFragment ? validated.fragmentFacts : validated.facts;
  const bool outputTouched = std::any_of(outputFacts.begin(), outputFacts.end(),
                                         [&](const SourceFact& f) { return f.name == output.name; });
  if (output.kind == bind::BindingKind::Output && !outputTouched) {
    result.status = WorkerStatus::InterfaceError;
    result.diagnostics.push_back({Severity::Error, {outputFile, output.line, 0},
                                  "your shader never sets " + output.name +
                                      ", the output colour: the harness has no colour to grade",
                                  "assign the lit colour to " + output.name + " in main(), e.g. " + output.name +
                                      " = Phong(...);"});
    return result;
  }

  std::vector<int> unproven;
  if (context.fastGl && !glsl::provenUnderFastGl(validated.operations, &unproven)) {
    result.status = WorkerStatus::NeedsMesaDefaults;
    std::string ops;
    for (const int op : unproven) ops += (ops.empty() ? "" : ", ") + std::to_string(op);
    result.diagnostics.push_back({Severity::Note, {}, "operations not proven under the fast GL settings: " + ops, ""});
    return result;
  }
  if (!ensureBackend(context, result, onStage)) return result;
  gl::GlBackend& gl = *context.backend;

  const Clock::time_point runStart = Clock::now();
  onStage("gl-compile");
  run::ProgramBuildOutcome build =
      perFragment ? raster::buildAtlasProgram(gl, validated.vertexText, request.displayPath, validated.fragmentText,
                                              request.fragmentDisplayPath, binding, validated.varyings)
                  : run::buildHarnessProgram(gl, validated.vertexText, request.displayPath, binding);
  if (perFragment && !build.program) {
    // Capturing the varyings and the harness's gl_FragCoord are the grader's ideas: a pair the GL links without
    // them is not the student's error (and its errors are about the student's text alone).
    build = raster::buildAtlasProgram(gl, validated.vertexText, request.displayPath, validated.fragmentText,
                                      request.fragmentDisplayPath, binding, {}, false);
    validated.varyings.clear();
  }
  if (!build.program) {
    result.status = WorkerStatus::GlRejected;
    result.diagnostics.insert(result.diagnostics.end(), build.diagnostics.begin(), build.diagnostics.end());
    return result;
  }
  onStage("gl-draw");
  const LightSpace lightSpace = request.probe.lightSpace;
  // The points the shader is graded at: the scene's vertices, or on the fragment path its sample points.
  if (perFragment && !context.samples) context.samples = scene::fragmentSampleScene(context.scene);
  const scene::HarnessScene& points = perFragment ? *context.samples : context.scene;
  std::unique_ptr<probe::ProgramRunner> runner;
  if (perFragment) runner = std::make_unique<probe::FragmentRunner>(gl, *build.program, context.scene, *context.samples, lightSpace);
  else runner = std::make_unique<probe::HarnessRunner>(gl, *build.program, context.scene, lightSpace);
  // What the names leave open is settled by experiment on the program just built.
  Result<bind::Binding> settled = probe::settleBinding(std::move(binding), validated.interface, *runner, points,
                                                       request.probeBase, request.probe, &result.probe);
  Result<Diagnostics> toggles = settled ? probe::settleToggles(*settled, *runner, points, request.probeBase,
                                                               request.scenarios, request.probe, request.displayPath)
                                        : Result<Diagnostics>(settled.failure());
  run::HarnessRun harness;
  if (!settled || !toggles) {
    harness.status = run::RunStatus::DrawFailed;
    harness.diagnostics = settled ? toggles.diagnostics() : settled.diagnostics();
  } else {
    bind::addBindingNotes(*settled, request.displayPath,
                          {lightSpace, request.probe.fixedPosition, request.probe.fixedColour, request.probe.fixedAmbient});
    settled->notes.insert(settled->notes.end(), toggles->begin(), toggles->end());
    result.binding = std::move(settled).value();
    harness = probe::runScenarios(*runner, *result.binding, request.scenarios);
    // What the vertex stage hands on, for where a mistake is (the GL drew it all already: no error expected).
    if (perFragment && harness.status == run::RunStatus::Ok) {
      Result<std::vector<VaryingFact>> meanings =
          raster::varyingMeanings(gl, *build.program, *result.binding, context.scene, request.scenarios, lightSpace,
                                  validated.varyings, validated.fragmentInterface);
      if (meanings) result.varyings = std::move(meanings).value();
    }
  }
  gl.releaseProgram(build.program->id);
  result.timings.runSeconds = secondsSince(runStart);
  result.diagnostics.insert(result.diagnostics.end(), harness.diagnostics.begin(), harness.diagnostics.end());
  switch (harness.status) {
    case run::RunStatus::Ok:
      result.status = WorkerStatus::Ok;
      result.outputs = std::move(harness.outputs);
      break;
    case run::RunStatus::GlRejected: result.status = WorkerStatus::GlRejected; break;
    case run::RunStatus::DrawFailed: result.status = WorkerStatus::DrawFailed; break;
  }
  return result;
}

}  // namespace grader::sandbox
