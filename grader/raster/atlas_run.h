#pragma once
/// The fragment path's run stage. The student's vertex and fragment shaders are linked as they are, except
/// that the vertex shader's main() is renamed and called from a harness main() that keeps the student's
/// gl_Position (captured with transform feedback) and then draws every triangle of the harness scene in a cell
/// of its own, an "atlas", with w = 1. There the GL interpolates the student's varyings affinely, so the
/// fragment shader runs at known barycentric weights of each triangle: the sample scene's points
/// (scene/fragment_samples.h), the same in every scenario and exactly what the CPU model evaluates. Colours are
/// read from an RGBA32F target, as the fragment shader wrote them. Camera, light and model change only the
/// uniforms, as in the vertex path; which pixels a camera covers does not enter the grade (gl_Position is
/// graded per vertex, from the capture).
/// Runs only in the worker process.

#include <string>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/core/result.h"
#include "grader/core/scenario.h"
#include "grader/core/shader_interface.h"
#include "grader/core/varying_meaning.h"
#include "grader/gl/backend.h"
#include "grader/run/harness_run.h"
#include "grader/scene/fragment_samples.h"
#include "grader/scene/harness_scene.h"

namespace grader::raster {

/// Where the atlas draws: cells of kCellPixels, kCellsPerRow to a row, one per triangle of the scene in scene
/// order (object 0's triangles, then object 1's, ...).
inline constexpr int kCellPixels = scene::kSampleLeg + 2;
inline constexpr int kCellsPerRow = 64;
struct AtlasSize {
  int width = 0;
  int height = 0;
};
AtlasSize atlasSize(const scene::HarnessScene& scene);

/// The student's vertex shader as the atlas runs it: their text with main() renamed by a macro after the
/// #version line (a #line keeps the GL's line numbers theirs), and the harness's main() appended.
std::string atlasVertexShader(const std::string& studentSource);

/// The student's fragment shader as the atlas runs it: unchanged (a #version added where missing) unless it
/// reads gl_FragCoord, which in the atlas would be the cell's pixel: then each gl_FragCoord reads what it would
/// be at that point of the scene in a kFragCoordWindow-pixel square window (x and y), depth and 1/w exactly, from
/// the interpolated clip position. Line numbers stay the student's.
inline constexpr int kFragCoordWindow = 800;
std::string atlasFragmentShader(const std::string& studentSource);

/// The output colour the fragment shader writes (to location 0): the binding's, else its only output.
std::vector<InterfaceVariable> fragmentOutputs(const bind::Binding& binding);

/// The vertex shader's outputs whose meaning varyingMeanings() finds: the live vec3 and vec4 ones outside
/// interface blocks, at most kMaxMeantVaryings of them (transform feedback captures them beside gl_Position).
inline constexpr std::size_t kMaxMeantVaryings = 8;
std::vector<InterfaceVariable> meantVaryings(const ShaderInterface& vertex);

/// Compiles and links the student's pair (vertex from `vertexFile`, fragment from `fragmentFile`) for the atlas,
/// capturing `varyings` (meantVaryings()) too, the fragment shader's gl_FragCoord the harness's when
/// `harnessFragCoord` (atlasFragmentShader). The GL's errors are the student's, each in the file of the stage
/// that has it, when the pair fails without the harness's additions as well (the worker builds it again so).
run::ProgramBuildOutcome buildAtlasProgram(gl::GlBackend& backend, const std::string& vertexSource,
                                           const std::string& vertexFile, const std::string& fragmentSource,
                                           const std::string& fragmentFile, const bind::Binding& binding,
                                           const std::vector<InterfaceVariable>& varyings = {},
                                           bool harnessFragCoord = true);

/// The GL's reasons for rejecting a student's pair, each in the file of the stage that has it (link errors in
/// the fragment shader's).
Diagnostics pairRejected(const gl::ProgramBuild& build, const std::string& vertexFile, const std::string& fragmentFile);

/// What each of `varyings` (the program's, from buildAtlasProgram) holds at the harness scene's vertices in
/// the scenarios that tell it (the first, the model scenarios, two other cameras; each costs a capture per
/// object): the vertex or the normal in eye, world or object space (the normal by its direction), or
/// none of them. `fragment` is the fragment shader's interface (which of them it reads). Fails with the GL's
/// error.
Result<std::vector<VaryingFact>> varyingMeanings(gl::GlBackend& backend, const run::BuiltProgram& program,
                                                 const bind::Binding& binding, const scene::HarnessScene& scene,
                                                 const std::vector<Scenario>& scenarios, LightSpace lightSpace,
                                                 const std::vector<InterfaceVariable>& varyings,
                                                 const ShaderInterface& fragment);

/// Draws every scenario with `binding` and reads each sample of `samples` (fragmentSampleScene(scene)):
/// colours[0] is the fragment shader's colour at each sample, clipPositions the student's gl_Position
/// interpolated there. Fails with the GL's error.
Result<std::vector<run::CapturedScenario>> captureScenarios(gl::GlBackend& backend, const run::BuiltProgram& program,
                                                            const bind::Binding& binding,
                                                            const scene::HarnessScene& scene,
                                                            const scene::HarnessScene& samples,
                                                            const std::vector<Scenario>& scenarios,
                                                            LightSpace lightSpace);

}  // namespace grader::raster
