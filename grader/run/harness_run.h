#pragma once
/// The run stage: feeds the student's vertex shader the harness scene, scenario by scenario, through the
/// GL backend, and captures every vertex's output colour and gl_Position with transform feedback.
/// Runs only in the worker process.

#include <functional>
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

/// The program the harness builds for a vertex-lit submission: its vertex shader (with a #version), the
/// harness fragment shader, and the captured varyings {output colour, gl_Position}.
gl::ProgramSource harnessProgram(const std::string& vertexSource, const bind::Binding& binding);

/// The draws of every scenario, one per harness object (in scene order), with the binding's names:
/// attributes (positions, normals, per-vertex materials) and uniforms (matrices, light, extra uniforms = 0).
std::vector<std::vector<gl::DrawBatch>> harnessDrawBatches(const bind::Binding& binding,
                                                           const scene::HarnessScene& scene,
                                                           const std::vector<Scenario>& scenarios);

/// Told "gl-compile" before the GL compiles the shader and "gl-draw" before the first draw.
using RunStageListener = std::function<void(const std::string& stage)>;

/// Compiles `vertexSource` (from `file`) with the harness fragment shader and runs every scenario.
HarnessRun runScenarios(gl::GlBackend& backend, const std::string& vertexSource, const std::string& file,
                        const bind::Binding& binding, const scene::HarnessScene& scene,
                        const std::vector<Scenario>& scenarios, const RunStageListener& onStage);

}  // namespace grader::run
