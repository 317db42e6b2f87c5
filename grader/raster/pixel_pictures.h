#pragma once
/// The fragment path's pictures (for report.html, drawn after grading): the student's pair drawn as their own
/// program would draw it, gl_Position and all, into a square RGBA32F target; then the harness's surface pass
/// draws the same triangles at the very clip positions the student's vertex shader produced (captured with
/// transform feedback) and writes, per pixel, which triangle is there and its perspective-correct barycentric
/// weights. The same rasteriser, the same positions: the surface pass covers exactly the pixels the student's
/// draw did, with the weights their varyings were interpolated at, so the reference can be evaluated at those
/// very points (report/pictures.h). Runs only in the worker process.

#include <string>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/core/pixel_picture.h"
#include "grader/core/result.h"
#include "grader/core/scenario.h"
#include "grader/gl/backend.h"
#include "grader/run/harness_run.h"
#include "grader/scene/harness_scene.h"

namespace grader::raster {

/// The harness's surface pass: a fixed program (not the student's). Build it once per GL context.
gl::ProgramSource surfaceProgram();

/// The student's pair as their program runs it (a #version added where missing), capturing gl_Position.
run::ProgramBuildOutcome buildPictureProgram(gl::GlBackend& backend, const std::string& vertexSource,
                                             const std::string& vertexFile, const std::string& fragmentSource,
                                             const std::string& fragmentFile);

/// Draws each scenario `size` pixels square with `binding` (the graded result's): the student's colour and the
/// surface pass, on a background of `background`. Fails with the GL's error.
Result<std::vector<PixelPicture>> drawPixelPictures(gl::GlBackend& backend, gl::ProgramId student, gl::ProgramId surface,
                                                    const bind::Binding& binding, const scene::HarnessScene& scene,
                                                    const std::vector<Scenario>& scenarios, LightSpace lightSpace,
                                                    int size, const glm::vec3& background);

}  // namespace grader::raster
