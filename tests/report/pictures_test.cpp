// Pictures drawn from per-vertex outputs: what OSMesa itself renders for the same shader, the same for a
// correct student and the reference, and differences where a shader is wrong.

#include "grader/report/pictures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "grader/bind/binding.h"
#include "grader/gl/backend.h"
#include "grader/glsl/validate.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/load.h"
#include "grader/run/harness_run.h"

namespace grader::report {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class PicturesTest : public testing::Test {
 protected:
  rubric::Rubric rubric = rubric::builtInRubric(rubric::kDefaultRubricId).value();
  scene::HarnessScene scene = scene::makeHarnessScene();
  std::vector<Scenario> scenarios = rubric::rubricScenarios(rubric, scene);
  std::size_t base = findScenario(scenarios, "base").value();
};

TEST_F(PicturesTest, DrawnOutputsMatchWhatOsMesaRendersForTheSameShader) {
  const std::string source = readFile(std::string(GRADER_SOURCE_DIR) + "/reference/phong.vert");
  const glsl::GlslangProcess glslang;
  const glsl::Validation validation = glsl::validateShader(glslang, {"phong.vert", source}, glsl::ShaderStage::Vertex);
  ASSERT_TRUE(validation.compiled);
  Result<bind::Binding> binding = bind::bindInterface(validation.interface, rubric.roles, "phong.vert", rubric.uniforms);
  ASSERT_TRUE(binding.ok());
  Result<std::unique_ptr<gl::GlBackend>> backend = gl::createOsMesaBackend();
  ASSERT_TRUE(backend.ok());
  const std::vector<Scenario> only{scenarios[base]};
  const run::HarnessRun run = run::runScenarios(**backend, source, "phong.vert", *binding, scene, only, LightSpace::World, [](const std::string&) {});
  ASSERT_EQ(run.status, run::RunStatus::Ok);

  constexpr int kSize = 256;
  const Picture drawn = drawOutputs(scene, run.outputs[0], kSize, kSize);
  const gl::ProgramBuild build = (*backend)->buildProgram(run::harnessProgram(source, *binding));
  ASSERT_TRUE(build.program.has_value());
  const std::vector<gl::DrawBatch> batches = run::harnessDrawBatches(*binding, scene, only, LightSpace::World)[0];
  const glm::vec4 clear{kPictureBackground[0], kPictureBackground[1], kPictureBackground[2], 1.0f};
  Result<gl::Image> rendered = (*backend)->render(*build.program, batches, {kSize, kSize, clear});
  ASSERT_TRUE(rendered.ok());
  Picture gl{kSize, kSize, {}};
  for (std::size_t p = 0; p < static_cast<std::size_t>(kSize * kSize); ++p)
    for (int c = 0; c < 3; ++c) gl.rgb.push_back(rendered->rgba[4 * p + static_cast<std::size_t>(c)]);

  // Only rasterisation rules at triangle edges and 8-bit rounding may differ.
  const PictureComparison same = comparePictures(drawn, gl);
  EXPECT_LT(static_cast<double>(same.pixelsOff) / static_cast<double>(same.pixels), 0.005) << same.pixelsOff;
  EXPECT_LT(same.meanError, 0.002);
  std::printf("drawn vs OSMesa: %zu of %zu pixels off by more than one 8-bit level, mean difference %.5f\n",
              same.pixelsOff, same.pixels, same.meanError);
}

TEST_F(PicturesTest, ACorrectShaderLooksLikeTheReferenceAndAWrongOneDoesNot) {
  const model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
  const VertexOutputs expected = model::evaluateScenario(scene, scenarios[base], correct);
  const Picture reference = drawOutputs(scene, expected, 128, 128);
  EXPECT_EQ(comparePictures(reference, reference).pixelsOff, 0u);
  const Picture none = heatMap(reference, reference);  // the colour map's zero everywhere
  for (std::size_t p = 3; p < none.rgb.size(); ++p) ASSERT_EQ(none.rgb[p], none.rgb[p % 3]) << p;

  model::ReferenceSettings faulty = correct;
  faulty.faults = model::FaultSet{model::FaultId::NoAmbient};
  const Picture wrong = drawOutputs(scene, model::simulateShader(scene, {scenarios[base]}, faulty)[0], 128, 128);
  const PictureComparison off = comparePictures(wrong, reference);
  EXPECT_GT(off.pixelsOff, 1000u);
  EXPECT_TRUE(std::isfinite(off.psnr));
}

TEST_F(PicturesTest, NonFiniteColoursShowInMagentaAndBadPositionsAreLeftOut) {
  VertexOutputs outputs = model::evaluateScenario(scene, scenarios[base], rubric::referenceSettings(rubric, {}));
  for (glm::dvec3& c : outputs.colour) c = glm::dvec3(std::nan(""));
  const Picture nan = drawOutputs(scene, outputs, 64, 64);
  std::size_t magenta = 0;
  for (std::size_t p = 0; p < nan.rgb.size(); p += 3)
    magenta += nan.rgb[p] == 1.0f && nan.rgb[p + 1] == 0.0f && nan.rgb[p + 2] == 1.0f ? 1 : 0;
  EXPECT_GT(magenta, 500u);
  for (glm::dvec4& p : outputs.clipPosition) p = glm::dvec4(std::nan(""));
  const Picture empty = drawOutputs(scene, outputs, 64, 64);
  for (std::size_t p = 0; p < empty.rgb.size(); p += 3) ASSERT_EQ(empty.rgb[p], kPictureBackground[0]);
}

TEST_F(PicturesTest, APictureIsAPng) {
  const Picture picture = drawOutputs(
      scene, model::evaluateScenario(scene, scenarios[base], rubric::referenceSettings(rubric, {})), 32, 32);
  Result<std::string> png = encodePng(picture);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace
}  // namespace grader::report
