#include "grader/sandbox/worker_job.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "grader/bind/binding.h"
#include "grader/glsl/source.h"
#include "grader/probe/probe.h"
#include "grader/run/harness_run.h"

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

}  // namespace

WorkerResult performJob(WorkerContext& context, const WorkerRequest& request, const StageListener& onStage) {
  onStage("read");
  std::ifstream in(request.shaderFile, std::ios::binary);
  if (!in) {
    return failed(WorkerStatus::InternalError,
                  {{Severity::Error, {request.displayPath, 0, 0}, "cannot read " + request.displayPath, ""}});
  }
  // Read at most one byte past the limit: a 10 GB file must not be loaded to be refused.
  std::string bytes(glsl::kMaxShaderBytes + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  Result<glsl::PreparedSource> prepared = glsl::prepareSource(bytes, request.displayPath);
  if (!prepared) return failed(WorkerStatus::InvalidSource, prepared.diagnostics());
  const std::string& text = prepared->text;

  onStage("validate");
  const Clock::time_point validateStart = Clock::now();
  glsl::Validation validation =
      glsl::validateShader(context.glslang, {request.displayPath, text}, glsl::ShaderStage::Vertex);
  WorkerResult result;
  result.timings.validateSeconds = secondsSince(validateStart);
  result.diagnostics = prepared->warnings;
  result.diagnostics.insert(result.diagnostics.end(), validation.diagnostics.begin(), validation.diagnostics.end());
  result.interface = validation.interface;
  result.facts = validation.facts;
  if (!validation.compiled) {
    result.status = WorkerStatus::CompileError;
    return result;
  }

  onStage("bind");
  Result<bind::Binding> named =
      bind::bindInterface(validation.interface, request.roles, request.displayPath, request.uniforms, request.derived);
  if (!named) {
    result.status = WorkerStatus::InterfaceError;
    result.diagnostics.insert(result.diagnostics.end(), named.diagnostics().begin(), named.diagnostics().end());
    return result;
  }
  bind::Binding binding = std::move(named).value();
  // An output colour declared but never written: the GL would drop it and say only that the harness's
  // capture has nothing to capture. Say what the student did instead.
  const bind::RoleBinding& output = binding.of(rubric::Role::OutputColour);
  const bool outputTouched = std::any_of(validation.facts.begin(), validation.facts.end(),
                                         [&](const SourceFact& f) { return f.name == output.name; });
  if (output.kind == bind::BindingKind::Output && !outputTouched) {
    result.status = WorkerStatus::InterfaceError;
    result.diagnostics.push_back({Severity::Error, {request.displayPath, output.line, 0},
                                  "your shader never sets " + output.name +
                                      ", the output colour: the harness has no colour to grade",
                                  "assign the lit colour to " + output.name + " in main(), e.g. " + output.name +
                                      " = Phong(...);"});
    return result;
  }

  if (!context.backend) {
    onStage("gl-context");
    Result<std::unique_ptr<gl::GlBackend>> backend = gl::createOsMesaBackend();
    if (!backend) {
      result.status = WorkerStatus::InternalError;
      result.diagnostics.insert(result.diagnostics.end(), backend.diagnostics().begin(), backend.diagnostics().end());
      return result;
    }
    context.backend = std::move(backend).value();
  }
  result.glDescription = context.backend->description();
  gl::GlBackend& gl = *context.backend;

  const Clock::time_point runStart = Clock::now();
  onStage("gl-compile");
  const run::ProgramBuildOutcome build = run::buildHarnessProgram(gl, text, request.displayPath, binding);
  if (!build.program) {
    result.status = WorkerStatus::GlRejected;
    result.diagnostics.insert(result.diagnostics.end(), build.diagnostics.begin(), build.diagnostics.end());
    return result;
  }
  onStage("gl-draw");
  const LightSpace lightSpace = request.probe.lightSpace;
  probe::HarnessRunner runner(gl, *build.program, context.scene, lightSpace);
  // What the names leave open is settled by experiment on the program just built.
  Result<bind::Binding> settled = probe::settleBinding(std::move(binding), validation.interface, runner, context.scene,
                                                       request.probeBase, request.probe, &result.probe);
  Result<Diagnostics> toggles = settled ? probe::settleToggles(*settled, runner, context.scene, request.probeBase,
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
    harness = run::runScenarios(gl, *build.program, *result.binding, context.scene, request.scenarios, lightSpace);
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
