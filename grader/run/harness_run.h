#pragma once
/// The run stage: feeds the student's vertex shader the harness scene, scenario by scenario, through the
/// GL backend, and captures every vertex's output colour and gl_Position with transform feedback.
/// Runs only in the worker process.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/core/diagnostic.h"
#include "grader/core/scenario.h"
#include "grader/core/vertex_outputs.h"
#include "grader/gl/backend.h"
#include "grader/scene/harness_scene.h"

namespace grader::run {

/// The harness's fragment shader for a vertex-lit submission whose colour output is `name` of `type`
/// (vec3 or vec4): it shows the interpolated colour. For fcolor/vec3 it is reference/harness.frag.
std::string harnessFragmentShader(const std::string& name, GlslType type);

/// The student's source as the GL must see it: unchanged when it has a #version directive; otherwise with
/// "#version 330 core" and "#line 1" in front (Mesa would compile it as GLSL 1.10, where the lab's `in`
/// and `out` do not exist), so the GL's line numbers stay the student's.
std::string withVersionDirective(const std::string& source);
/// The 1-based line of `source`'s #version directive, or 0 when it has none.
int versionDirectiveLine(const std::string& source);

enum class RunStatus {
  Ok,
  GlRejected,  ///< the GL compiler rejected a shader glslang accepted (diagnostics from Mesa's log)
  DrawFailed,  ///< the GL reported an error while drawing
};

struct HarnessRun {
  RunStatus status = RunStatus::Ok;
  Diagnostics diagnostics;
  std::vector<VertexOutputs> outputs;  ///< one per scenario when Ok
};

/// The output colours the harness captures: the bound one, or (when the name settles none) every `out`
/// vec3/vec4 the shader writes, so that the probes can tell which is the colour.
std::vector<InterfaceVariable> capturedOutputs(const bind::Binding& binding);

/// The program the harness builds for a vertex-lit submission: its vertex shader (with a #version), the
/// harness fragment shader (showing the first captured output), and the captured varyings: every captured
/// output colour, then gl_Position.
gl::ProgramSource harnessProgram(const std::string& vertexSource, const bind::Binding& binding);

/// The draws of every scenario, one per harness object (in scene order), with the binding's names:
/// attributes (positions, normals, per-vertex materials) and uniforms (matrices, light, the uniforms the program
/// would derive (NormalMatrix, view * TG, the light in eye space), extra uniforms at the rubric's value, the
/// scenario's own values, else 0). `lightSpace` is the space the scenarios' light positions are given in.
std::vector<std::vector<gl::DrawBatch>> harnessDrawBatches(const bind::Binding& binding,
                                                           const scene::HarnessScene& scene,
                                                           const std::vector<Scenario>& scenarios,
                                                           LightSpace lightSpace);

/// A student's program, built once, run with any binding (the probes try several; the scenarios use the one
/// they settle on).
struct BuiltProgram {
  gl::ProgramId id = 0;
  std::vector<InterfaceVariable> outputs;  ///< the captured output colours, in capture order
};

struct ProgramBuildOutcome {
  std::optional<BuiltProgram> program;
  Diagnostics diagnostics;  ///< the GL's errors, in the student's terms, when it rejected the shader
};

/// Compiles `vertexSource` (from `file`) with the harness fragment shader, capturing what `binding` says.
ProgramBuildOutcome buildHarnessProgram(gl::GlBackend& backend, const std::string& vertexSource,
                                        const std::string& file, const bind::Binding& binding);

/// One scenario's captures: each captured output colour's values (BuiltProgram::outputs order) and gl_Position.
struct CapturedScenario {
  std::vector<std::vector<glm::dvec3>> colours;
  std::vector<glm::dvec4> clipPositions;
};

/// Draws every scenario with `binding` and captures it. Fails with the GL's error.
Result<std::vector<CapturedScenario>> captureScenarios(gl::GlBackend& backend, const BuiltProgram& program,
                                                       const bind::Binding& binding, const scene::HarnessScene& scene,
                                                       const std::vector<Scenario>& scenarios, LightSpace lightSpace);

/// The outputs of one captured scenario as the grader compares them: the colour `output` (an index of
/// BuiltProgram::outputs) and gl_Position.
VertexOutputs outputsOf(const CapturedScenario& captured, std::size_t output);

/// The outputs of every captured scenario under `binding`: the bound output colour (of `outputs`, the captured
/// ones), and gl_Position; DrawFailed with the GL's error, or when nothing was captured.
HarnessRun collectOutputs(const Result<std::vector<CapturedScenario>>& captured,
                          const std::vector<InterfaceVariable>& outputs, const bind::Binding& binding);

/// Told "gl-compile" before the GL compiles the shader and "gl-draw" before the first draw.
using RunStageListener = std::function<void(const std::string& stage)>;

/// Runs every scenario with `binding` on a program built by buildHarnessProgram (and releases nothing).
HarnessRun runScenarios(gl::GlBackend& backend, const BuiltProgram& program, const bind::Binding& binding,
                        const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios, LightSpace lightSpace);

/// Compiles `vertexSource` (from `file`) with the harness fragment shader and runs every scenario.
HarnessRun runScenarios(gl::GlBackend& backend, const std::string& vertexSource, const std::string& file,
                        const bind::Binding& binding, const scene::HarnessScene& scene,
                        const std::vector<Scenario>& scenarios, LightSpace lightSpace,
                        const RunStageListener& onStage);

}  // namespace grader::run
