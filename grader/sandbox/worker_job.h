#pragma once
/// The worker's side of the protocol: validate, bind and run one submission. Linked only into the
/// grader-worker executable (it pulls in glslang and OSMesa).

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "grader/sandbox/protocol.h"
#include "grader/gl/backend.h"
#include "grader/glsl/validate.h"
#include "grader/scene/harness_scene.h"

namespace grader::sandbox {

/// Called with the name of each step before it starts ("read", "validate", "bind", "gl-context",
/// "gl-compile", "gl-draw"), so the parent knows where a worker that died was.
using StageListener = std::function<void(const std::string& stage)>;

/// Everything a worker keeps between jobs: glslang's process state, the GL context, the scene.
struct WorkerContext {
  const glsl::GlslangProcess& glslang;
  const scene::HarnessScene& scene;
  /// The fragment path's sample points, scene::fragmentSampleScene(scene): made on the first fragment-path job
  /// when not given (a vertex shader's check never pays for them).
  std::optional<scene::HarnessScene> samples;
  /// Made by the worker while it waits for its first request (grader-worker's warm-up); else created on first
  /// use (the "gl-context" stage), which is also where a failure to make it is told.
  std::unique_ptr<gl::GlBackend> backend;
  /// The fragment path's surface pass (raster/pixel_pictures.h), built on the first picture job.
  std::optional<gl::ProgramId> surfaceProgram;
  /// This process runs under the fast GL settings (glsl/fast_gl.h): a shader they are not proven for is
  /// answered with WorkerStatus::NeedsMesaDefaults before the GL sees it.
  bool fastGl = false;
};

/// A grading job, or a picture job when request.pictureBinding is set.
WorkerResult performJob(WorkerContext& context, const WorkerRequest& request, const StageListener& onStage);

}  // namespace grader::sandbox
