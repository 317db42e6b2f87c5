#include "grader/raster/pixel_pictures.h"

#include "grader/raster/atlas_run.h"

namespace grader::raster {

gl::ProgramSource surfaceProgram() {
  return {"#version 330 core\n"
          "// The grader's surface pass: which triangle covers each pixel, and where in it.\n"
          "in vec4 grader_position;\n"
          "in vec3 grader_corner;\n"
          "in float grader_triangle;\n"
          "out vec3 grader_weights;\n"
          "flat out float grader_id;\n"
          "void main()\n"
          "{\n"
          "    grader_weights = grader_corner;\n"
          "    grader_id = grader_triangle;\n"
          "    gl_Position = grader_position;\n"
          "}\n",
          "#version 330 core\n"
          "in vec3 grader_weights;\n"
          "flat in float grader_id;\n"
          "uniform float grader_object;\n"
          "out vec4 grader_surface;\n"
          "void main()\n"
          "{\n"
          "    grader_surface = vec4(grader_weights.y, grader_weights.z, grader_id, grader_object);\n"
          "}\n",
          {}};
}

run::ProgramBuildOutcome buildPictureProgram(gl::GlBackend& backend, const std::string& vertexSource,
                                             const std::string& vertexFile, const std::string& fragmentSource,
                                             const std::string& fragmentFile) {
  run::ProgramBuildOutcome outcome;
  const gl::ProgramBuild build = backend.buildProgram(
      {run::withVersionDirective(vertexSource), run::withVersionDirective(fragmentSource), {"gl_Position"}});
  if (build.program) outcome.program = run::BuiltProgram{*build.program, {}};
  else outcome.diagnostics = pairRejected(build, vertexFile, fragmentFile);
  return outcome;
}

namespace {

/// The surface pass's draw of one object: its triangles unrolled, each corner at the clip position the
/// student's vertex shader gave its vertex, with its own corner weights and the triangle's index.
gl::DrawBatch surfaceBatch(const gl::DrawBatch& indexed, const std::vector<float>& clip, std::size_t object) {
  gl::DrawBatch out;
  const std::size_t corners = indexed.triangles.size();
  out.vertexCount = static_cast<int>(corners);
  gl::VertexAttribute position{"grader_position", 4, {}}, corner{"grader_corner", 3, {}}, triangle{"grader_triangle", 1, {}};
  position.data.reserve(corners * 4);
  corner.data.reserve(corners * 3);
  triangle.data.reserve(corners);
  for (std::size_t i = 0; i < corners; ++i) {
    const std::size_t vertex = indexed.triangles[i];
    position.data.insert(position.data.end(), clip.begin() + static_cast<std::ptrdiff_t>(4 * vertex),
                         clip.begin() + static_cast<std::ptrdiff_t>(4 * vertex + 4));
    for (std::size_t c = 0; c < 3; ++c) corner.data.push_back(c == i % 3 ? 1.0f : 0.0f);
    triangle.data.push_back(static_cast<float>(i / 3));
  }
  out.attributes = {std::move(position), std::move(corner), std::move(triangle)};
  out.uniforms = {{"grader_object", static_cast<float>(object)}};
  for (std::uint32_t i = 0; i < corners; ++i) out.triangles.push_back(i);
  return out;
}

}  // namespace

Result<std::vector<PixelPicture>> drawPixelPictures(gl::GlBackend& backend, gl::ProgramId student, gl::ProgramId surface,
                                                    const bind::Binding& binding, const scene::HarnessScene& scene,
                                                    const std::vector<Scenario>& scenarios, LightSpace lightSpace,
                                                    int size, const glm::vec3& background) {
  const gl::RenderTarget colourTarget{size, size, glm::vec4(background, 1.0f), true};
  const gl::RenderTarget surfaceTarget{size, size, {0.0f, 0.0f, -1.0f, -1.0f}, true};
  const std::vector<std::vector<gl::DrawBatch>> batches = run::harnessDrawBatches(binding, scene, scenarios, lightSpace);
  std::vector<PixelPicture> pictures;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    Result<gl::Image> colour = backend.render(student, batches[s], colourTarget);
    if (!colour) return colour.failure();
    std::vector<gl::DrawBatch> surfaces;
    for (std::size_t o = 0; o < batches[s].size(); ++o) {
      Result<gl::Capture> clip = backend.capture(student, batches[s][o]);
      if (!clip) return clip.failure();
      surfaces.push_back(surfaceBatch(batches[s][o], clip->varyings.front().values, o));
    }
    Result<gl::Image> where = backend.render(surface, surfaces, surfaceTarget);
    if (!where) return where.failure();
    PixelPicture picture{scenarios[s].id, size, {}, std::move(where->rgba)};
    picture.colour.reserve(picture.pixels() * 3);
    for (std::size_t p = 0; p < picture.pixels(); ++p)
      picture.colour.insert(picture.colour.end(), colour->rgba.begin() + static_cast<std::ptrdiff_t>(4 * p),
                            colour->rgba.begin() + static_cast<std::ptrdiff_t>(4 * p + 3));
    pictures.push_back(std::move(picture));
  }
  return pictures;
}

}  // namespace grader::raster
