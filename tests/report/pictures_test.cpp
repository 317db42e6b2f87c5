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
#include "grader/pipeline/pictures.h"
#include "grader/run/harness_run.h"
#include "grader/scene/fragment_samples.h"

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
  PictureCodec codec = ImageCodec::load(GRADER_IMAGE_MODULE_PATH);

  void SetUp() override { ASSERT_TRUE(codec.ok()) << formatDiagnostic(codec.diagnostics().front()); }
  PictureComparison compare(const Picture& a, const Picture& b) const { return comparePictures(a, b); }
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
  const PictureComparison same = compare(drawn, gl);
  EXPECT_LT(static_cast<double>(same.pixelsOff) / static_cast<double>(same.pixels), 0.005) << same.pixelsOff;
  EXPECT_LT(same.meanError, 0.002);
  std::printf("drawn vs OSMesa: %zu of %zu pixels off by more than one 8-bit level, mean difference %.5f\n",
              same.pixelsOff, same.pixels, same.meanError);
}

TEST_F(PicturesTest, ACorrectShaderLooksLikeTheReferenceAndAWrongOneDoesNot) {
  const model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
  const VertexOutputs expected = model::evaluateScenario(scene, scenarios[base], correct);
  const Picture reference = drawOutputs(scene, expected, 128, 128);
  EXPECT_EQ(compare(reference, reference).pixelsOff, 0u);
  const Picture none = heatMap(reference, reference);  // the colour map's zero everywhere
  for (std::size_t p = 3; p < none.rgb.size(); ++p) ASSERT_EQ(none.rgb[p], none.rgb[p % 3]) << p;

  model::ReferenceSettings faulty = correct;
  faulty.faults = model::FaultSet{model::FaultId::NoAmbient};
  const Picture wrong = drawOutputs(scene, model::simulateShader(scene, {scenarios[base]}, faulty)[0], 128, 128);
  const PictureComparison off = compare(wrong, reference);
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

TEST_F(PicturesTest, PerPixelPicturesShowTheReferenceAtTheSurfacePointsTheGlDrew) {
  // A 2 x 2 picture as a picture job returns it: pixel 0 names a triangle the floor does not have (no surface),
  // pixel 1 is on the floor, pixel 2 on the sphere with a NaN colour, pixel 3 on no surface (a fragment the
  // shader discarded: the colour buffer holds something else).
  const rubric::Rubric fragment = *rubric::loadRubricFile(std::string(GRADER_SOURCE_DIR) + "/rubrics/lab-3.2-fragment.toml");
  const model::ReferenceSettings reference = rubric::referenceSettings(fragment, {});
  const float floor = 3.0f, sphere = 0.0f;
  ASSERT_EQ(scene.objects[3].name, "floor");
  PixelPicture drawn{"base", 2, {}, {}};
  drawn.colour = {0.9f, 0.9f, 0.9f, 0.3f, 0.2f, 0.1f, std::nanf(""), 0.0f, 0.0f, 0.9f, 0.9f, 0.9f};
  drawn.surface = {0.25f, 0.25f, 1e6f, floor, 0.25f, 0.25f, 3.0f, floor, 0.5f, 0.1f, 7.0f, sphere, 0.0f, 0.0f, -1.0f, -1.0f};
  const PixelPictures both = drawPixelPictures(scene, scenarios[base], reference, drawn);
  ASSERT_EQ(both.student.rgb.size(), 12u);
  // The floor's point: the student's colour as they wrote it; the reference the model's at that very point.
  EXPECT_FLOAT_EQ(both.student.rgb[3], 0.3f);
  const scene::HarnessScene point = scene::samplesAt(scene, {{}, {}, {}, {{3, {0.5, 0.25, 0.25}}}});
  const glm::dvec3 expected = glm::clamp(model::evaluateScenario(point, scenarios[base], reference).colour[0], 0.0, 1.0);
  EXPECT_NEAR(both.reference.rgb[3], expected.x, 1e-6);
  EXPECT_NEAR(both.reference.rgb[5], expected.z, 1e-6);
  // NaN in magenta; no surface: the background in both, whatever the colour buffer held.
  EXPECT_EQ(both.student.rgb[6], kNonFiniteColour[0]);
  EXPECT_EQ(both.student.rgb[7], kNonFiniteColour[1]);
  EXPECT_GT(both.reference.rgb[6] + both.reference.rgb[7] + both.reference.rgb[8], 0.0f);
  for (const std::size_t i : {0u, 1u, 2u, 9u, 10u, 11u}) {
    EXPECT_EQ(both.student.rgb[i], kPictureBackground[i % 3]) << i;
    EXPECT_EQ(both.reference.rgb[i], kPictureBackground[i % 3]) << i;
  }
  // A picture of the wrong size is the background, not a crash.
  drawn.surface.pop_back();
  const PixelPictures broken = drawPixelPictures(scene, scenarios[base], reference, drawn);
  EXPECT_EQ(broken.reference.rgb[3], kPictureBackground[0]);
}

TEST_F(PicturesTest, APictureJobThatFailsLeavesNoPicturesAndSaysWhy) {
  // A graded fragment-path result whose picture job cannot run (no worker): no pictures, and the reason the
  // page gives.
  pipeline::GradingSetup setup = pipeline::makeGradingSetup(
      *rubric::loadRubricFile(std::string(GRADER_SOURCE_DIR) + "/rubrics/lab-3.2-fragment.toml"), "/nonexistent/grader-worker");
  setup.pictures = true;
  pipeline::SubmissionResult result;
  result.verdict = pipeline::Verdict::Passed;
  result.reference = rubric::referenceSettings(setup.rubric, {});
  result.outputs.resize(setup.scenarios.size());
  result.binding = bind::Binding{};
  sandbox::WorkerProcess worker(setup.workerExecutable, pipeline::workerLimits(setup), setup.scene.vertexCount());
  sandbox::WorkerRequest request;
  pipeline::drawFragmentPictures(setup, request, result, worker);
  EXPECT_TRUE(result.pixelPictures.empty());
  EXPECT_THAT(result.picturesProblem, testing::HasSubstr("failed-to-start"));
  Result<std::vector<ScenarioPictures>> pictures = makePictures(*codec, setup, result);
  ASSERT_TRUE(pictures.ok());
  EXPECT_TRUE(pictures->empty());
}

TEST_F(PicturesTest, APictureIsAPng) {
  const Picture picture = drawOutputs(
      scene, model::evaluateScenario(scene, scenarios[base], rubric::referenceSettings(rubric, {})), 32, 32);
  Result<std::string> png = codec->encodePng(picture);
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(PicturesTest, PicturesSharedAcrossStudentsAreTheOnesEachWouldGetAlone) {
  // A class's students share the reference's pictures and, where their picture is the reference's, its PNG:
  // each still gets exactly the pictures makePictures makes for them alone.
  const pipeline::GradingSetup setup = pipeline::makeGradingSetup(rubric, "/nonexistent/grader-worker");
  const model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
  model::ReferenceSettings faulty = correct;
  faulty.faults = model::FaultSet{model::FaultId::NoAmbient};
  const PictureMaker maker(ImageCodec::load(GRADER_IMAGE_MODULE_PATH));
  for (int round = 0; round < 2; ++round) {  // the second round from what the first shared
    for (const model::ReferenceSettings* student : std::initializer_list<const model::ReferenceSettings*>{&correct, &faulty}) {
      pipeline::SubmissionResult result;
      result.reference = correct;
      result.outputs = model::simulateShader(setup.scene, setup.scenarios, *student);
      const Result<std::vector<ScenarioPictures>> alone = makePictures(*codec, setup, result);
      const Result<std::vector<ScenarioPictures>> shared = maker.make(setup, result);
      ASSERT_TRUE(alone.ok() && shared.ok());
      ASSERT_FALSE(alone->empty());
      ASSERT_EQ(alone->size(), shared->size());
      for (std::size_t i = 0; i < alone->size(); ++i) {
        const ScenarioPictures &a = (*alone)[i], &b = (*shared)[i];
        EXPECT_EQ(a.scenarioId, b.scenarioId);
        EXPECT_EQ(a.studentPng, b.studentPng);
        EXPECT_EQ(a.referencePng, b.referencePng);
        EXPECT_EQ(a.differencePng, b.differencePng);
        EXPECT_EQ(a.comparison.pixelsOff, b.comparison.pixelsOff);
        EXPECT_EQ(a.comparison.meanError, b.comparison.meanError);
        EXPECT_EQ(a.comparison.psnr, b.comparison.psnr);
        if (student == &correct) EXPECT_EQ(b.studentPng, b.referencePng);  // shared, not encoded again
        else EXPECT_NE(b.studentPng, b.referencePng);
      }
    }
  }
  // Without a codec the maker says why.
  const PictureMaker none(ImageCodec::load("/nonexistent/grader_image.so"));
  pipeline::SubmissionResult result;
  result.reference = correct;
  result.outputs = model::simulateShader(setup.scene, setup.scenarios, correct);
  const Result<std::vector<ScenarioPictures>> failed = none.make(setup, result);
  ASSERT_FALSE(failed.ok());
  EXPECT_THAT(failed.diagnostics().front().message, testing::HasSubstr("cannot load the picture module"));
}

TEST_F(PicturesTest, TheComparisonCountsWhatDiffers) {
  Picture a{2, 1, {0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.5f}}, b = a;
  EXPECT_EQ(compare(a, b).pixelsOff, 0u);
  EXPECT_TRUE(std::isinf(compare(a, b).psnr));
  b.rgb[4] = 0.5f + 2.0f / 255.0f;  // one channel of one pixel, two levels off
  const PictureComparison c = compare(a, b);
  EXPECT_EQ(c.pixelsOff, 1u);
  EXPECT_EQ(c.pixels, 2u);
  EXPECT_NEAR(c.maxError, 2.0 / 255.0, 1e-6);
  EXPECT_NEAR(c.meanError, 2.0 / 255.0 / 6.0, 1e-6);
  EXPECT_NEAR(c.psnr, 20.0 * std::log10(1.0 / std::sqrt((2.0 / 255.0) * (2.0 / 255.0) / 6.0)), 1e-3);
  // Pictures of different sizes are entirely different.
  EXPECT_EQ(compare(Picture{2, 2, std::vector<float>(12)}, Picture{1, 1, std::vector<float>(3)}).pixelsOff, 4u);
}

TEST_F(PicturesTest, AMissingPictureModuleSaysWhereItWasLookedForAndWhatToDo) {
  const PictureCodec missing = ImageCodec::load("/nonexistent/grader_image.so");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.diagnostics().front().message, testing::HasSubstr("/nonexistent/grader_image.so"));
  EXPECT_THAT(missing.diagnostics().front().hint, testing::HasSubstr("GRADER_IMAGE_MODULE"));
  // A library that is not the module (no grader_image_* functions) is refused, not called.
  const PictureCodec other = ImageCodec::load("libz.so.1");
  ASSERT_FALSE(other.ok());
  EXPECT_THAT(other.diagnostics().front().message, testing::HasSubstr("is not grader_image.so"));
}

}  // namespace
}  // namespace grader::report
