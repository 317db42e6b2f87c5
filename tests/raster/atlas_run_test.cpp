// The fragment path's run stage: the reference pair (reference/phong-fragment.{vert,frag}) drawn in the atlas
// gives, at every sample point of every scenario, the colours the CPU model computes there (the per-pixel
// reference is exact, up to float rounding); the student's vertex shader keeps its line numbers when wrapped.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include <glm/gtc/type_ptr.hpp>
#include <sstream>

#include "grader/bind/binding.h"
#include "grader/compare/compare.h"
#include "grader/glsl/validate.h"
#include "grader/model/lighting_model.h"
#include "grader/probe/probe.h"
#include "grader/raster/atlas_run.h"
#include "grader/raster/pixel_pictures.h"
#include "grader/rubric/load.h"
#include "grader/scene/fragment_samples.h"
#include "grader/scene/scenarios.h"

namespace grader::raster {
namespace {

std::string readSource(const std::string& relative) {
  std::ifstream in(std::string(GRADER_SOURCE_DIR) + "/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtlasRun : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    glslang_ = std::make_unique<glsl::GlslangProcess>();
    Result<std::unique_ptr<gl::GlBackend>> backend = gl::createOsMesaBackend();
    ASSERT_TRUE(backend.ok()) << backend.diagnostics().front().message;
    backend_ = std::move(backend).value();
  }
  static void TearDownTestSuite() {
    backend_.reset();
    glslang_.reset();
  }

  /// A pair validated by glslang and bound by name, as the worker does it.
  struct BoundPair {
    glsl::Validation vertex, fragment;
    Result<bind::Binding> binding;
  };
  BoundPair bindPair(const std::string& vertexPath, const std::string& vertex, const std::string& fragmentPath,
                     const std::string& fragment) {
    glsl::Validation v = glsl::validateShader(*glslang_, {vertexPath, vertex}, glsl::ShaderStage::Vertex);
    glsl::Validation f = glsl::validateShader(*glslang_, {fragmentPath, fragment}, glsl::ShaderStage::Fragment);
    EXPECT_TRUE(v.compiled && f.compiled);
    Result<bind::Binding> bound = bind::bindInterface(bind::pairInterface(v.interface, f.interface, fragmentPath), rubric.roles, vertexPath);
    EXPECT_TRUE(bound.ok());
    return {std::move(v), std::move(f), std::move(bound)};
  }

  /// The outputs of the pair at the samples in `toRun`, with the pair's binding by name.
  std::vector<VertexOutputs> runPair(const std::string& vertexPath, const std::string& fragmentPath,
                                     const std::vector<Scenario>& toRun) {
    const std::string vertex = readSource(vertexPath), fragment = readSource(fragmentPath);
    const BoundPair pair = bindPair(vertexPath, vertex, fragmentPath, fragment);
    const Result<bind::Binding>& bound = pair.binding;
    if (!bound.ok()) return {};
    const run::ProgramBuildOutcome build = buildAtlasProgram(*backend_, vertex, vertexPath, fragment, fragmentPath, *bound);
    EXPECT_TRUE(build.program) << (build.diagnostics.empty() ? "" : build.diagnostics.front().message);
    if (!build.program) return {};
    probe::FragmentRunner runner(*backend_, *build.program, scene, samples, LightSpace::World);
    run::HarnessRun run = probe::runScenarios(runner, *bound, toRun);
    backend_->releaseProgram(build.program->id);
    EXPECT_EQ(run.status, run::RunStatus::Ok) << (run.diagnostics.empty() ? "" : run.diagnostics.front().message);
    return run.outputs;
  }

  /// What each varying of the reference pair holds in every scenario, with `from` in its vertex shader replaced
  /// by `to` (nothing when `from` is empty).
  std::map<std::string, VaryingMeaning> meanings(const std::string& from, const std::string& to) {
    const std::string vertexPath = "reference/phong-fragment.vert", fragmentPath = "reference/phong-fragment.frag";
    std::string vertex = readSource(vertexPath);
    const std::string fragment = readSource(fragmentPath);
    if (!from.empty()) {
      const std::size_t at = vertex.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at == std::string::npos) return {};
      vertex.replace(at, from.size(), to);
    }
    const BoundPair pair = bindPair(vertexPath, vertex, fragmentPath, fragment);
    const Result<bind::Binding>& bound = pair.binding;
    if (!bound.ok()) return {};
    const std::vector<InterfaceVariable> varyings = meantVaryings(pair.vertex.interface);
    const run::ProgramBuildOutcome build =
        buildAtlasProgram(*backend_, vertex, vertexPath, fragment, fragmentPath, *bound, varyings);
    EXPECT_TRUE(build.program);
    if (!build.program) return {};
    Result<std::vector<VaryingFact>> facts =
        varyingMeanings(*backend_, *build.program, *bound, scene, scenarios, LightSpace::World, varyings,
                        pair.fragment.interface);
    backend_->releaseProgram(build.program->id);
    EXPECT_TRUE(facts.ok());
    std::map<std::string, VaryingMeaning> out;
    if (!facts.ok()) return out;
    for (const VaryingFact& fact : *facts) {
      EXPECT_TRUE(fact.readByFragment) << fact.name;
      EXPECT_GT(fact.line, 0) << fact.name;
      out[fact.name] = fact.meaning;
    }
    return out;
  }

  static std::unique_ptr<glsl::GlslangProcess> glslang_;
  static std::unique_ptr<gl::GlBackend> backend_;
  rubric::Rubric rubric = *rubric::loadRubricFile(std::string(GRADER_SOURCE_DIR) + "/rubrics/lab-3.2-fragment.toml");
  scene::HarnessScene scene = scene::makeHarnessScene();
  scene::HarnessScene samples = scene::fragmentSampleScene(scene);
  std::vector<Scenario> scenarios = rubric::rubricScenarios(rubric, scene);
};

std::unique_ptr<glsl::GlslangProcess> AtlasRun::glslang_;
std::unique_ptr<gl::GlBackend> AtlasRun::backend_;

TEST_F(AtlasRun, TheReferencePairMatchesTheModelAtEverySampleOfEveryScenario) {
  const std::vector<VertexOutputs> outputs =
      runPair("reference/phong-fragment.vert", "reference/phong-fragment.frag", scenarios);
  ASSERT_EQ(outputs.size(), scenarios.size());
  const model::ReferenceSettings reference = rubric::referenceSettings(rubric, {});
  ASSERT_TRUE(reference.perFragment);
  double largestColour = 0.0, largestPosition = 0.0;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const VertexOutputs expected = model::evaluateScenario(samples, scenarios[s], reference);
    ASSERT_EQ(outputs[s].size(), expected.size());
    ASSERT_EQ(expected.size(), samples.vertexCount());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const glm::dvec3 d = glm::abs(glm::clamp(outputs[s].colour[i], 0.0, 1.0) - glm::clamp(expected.colour[i], 0.0, 1.0));
      largestColour = std::max({largestColour, d.x, d.y, d.z});
      const glm::dvec4 p = glm::abs(outputs[s].clipPosition[i] - expected.clipPosition[i]) /
                           glm::max(glm::dvec4(1.0), glm::abs(expected.clipPosition[i]));
      largestPosition = std::max({largestPosition, p.x, p.y, p.z, p.w});
    }
  }
  // What the closing note quotes: the per-pixel reference against Mesa drawing the reference pair.
  std::printf("largest difference over %zu scenarios x %zu samples: colour %.3g, position %.3g (relative)\n",
              scenarios.size(), samples.vertexCount(), largestColour, largestPosition);
  EXPECT_LT(largestColour, kReferenceAgreement);
  EXPECT_LT(largestPosition, kReferenceAgreement);
}

TEST_F(AtlasRun, TheOutputsAreNotTrivial) {
  const std::vector<VertexOutputs> outputs =
      runPair("reference/phong-fragment.vert", "reference/phong-fragment.frag", {scenarios.front()});
  ASSERT_EQ(outputs.size(), 1u);
  double darkest = 1e9, brightest = 0.0;
  for (const glm::dvec3& c : outputs[0].colour) {
    darkest = std::min(darkest, c.x + c.y + c.z);
    brightest = std::max(brightest, c.x + c.y + c.z);
  }
  EXPECT_LT(darkest, 0.3);
  EXPECT_GT(brightest, 2.0);
}

TEST_F(AtlasRun, PicturesPerPixelCoverWhatTheStudentsDrawCoversAndAgreeWithTheModelThere) {
  // The reference pair drawn as a program draws it, and the surface pass at the clip positions it produced:
  // every pixel the pair coloured has a surface point, every other pixel is the background, and the model at
  // those points is the pair's colour (so a heat map shows the shaders' difference alone).
  const std::string vertexPath = "reference/phong-fragment.vert", fragmentPath = "reference/phong-fragment.frag";
  const std::string vertex = readSource(vertexPath), fragment = readSource(fragmentPath);
  const BoundPair pair = bindPair(vertexPath, vertex, fragmentPath, fragment);
  const Result<bind::Binding>& bound = pair.binding;
  ASSERT_TRUE(bound.ok());
  const run::ProgramBuildOutcome build = buildPictureProgram(*backend_, vertex, vertexPath, fragment, fragmentPath);
  ASSERT_TRUE(build.program);
  const gl::ProgramBuild surface = backend_->buildProgram(surfaceProgram());
  ASSERT_TRUE(surface.program) << surface.vertexLog << surface.fragmentLog << surface.linkLog;
  const glm::vec3 background(0.25f, 0.5f, 0.75f);  // no colour the pair makes
  constexpr int kSize = 128;
  Result<std::vector<PixelPicture>> pictures = drawPixelPictures(*backend_, build.program->id, *surface.program, *bound,
                                                                 scene, scenarios, LightSpace::World, kSize, background);
  backend_->releaseProgram(build.program->id);
  backend_->releaseProgram(*surface.program);
  ASSERT_TRUE(pictures.ok()) << pictures.diagnostics().front().message;
  ASSERT_EQ(pictures->size(), scenarios.size());
  const model::ReferenceSettings reference = rubric::referenceSettings(rubric, {});
  double largest = 0.0;
  std::size_t covered = 0, wrongBackground = 0;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const PixelPicture& picture = (*pictures)[s];
    EXPECT_EQ(picture.scenarioId, scenarios[s].id);
    ASSERT_EQ(picture.colour.size(), 3u * kSize * kSize);
    ASSERT_EQ(picture.surface.size(), 4u * kSize * kSize);
    std::vector<std::vector<scene::SurfacePoint>> points(scene.objects.size());
    std::vector<std::size_t> pixelOf;
    for (std::size_t p = 0; p < picture.pixels(); ++p) {
      const float* at = &picture.surface[4 * p];
      const glm::vec3 colour = glm::make_vec3(&picture.colour[3 * p]);
      if (at[3] < 0.0f) {
        wrongBackground += colour != background;
        continue;
      }
      points[static_cast<std::size_t>(at[3])].push_back(
          {static_cast<std::uint32_t>(at[2]), glm::dvec3(1.0 - at[0] - at[1], at[0], at[1])});
    }
    // The model's colour at every point, object by object, against the pair's colour at that pixel.
    const scene::HarnessScene atPixels = scene::samplesAt(scene, points);
    const VertexOutputs expected = model::evaluateScenario(atPixels, scenarios[s], reference);
    std::vector<std::size_t> next(scene.objects.size(), 0);
    for (std::size_t p = 0; p < picture.pixels(); ++p) {
      const float* at = &picture.surface[4 * p];
      if (at[3] < 0.0f) continue;
      const auto o = static_cast<std::size_t>(at[3]);
      const glm::dvec3 model = glm::clamp(expected.colour[atPixels.firstVertex(o) + next[o]++], 0.0, 1.0);
      const glm::dvec3 d = glm::abs(glm::clamp(glm::dvec3(glm::make_vec3(&picture.colour[3 * p])), 0.0, 1.0) - model);
      largest = std::max({largest, d.x, d.y, d.z});
      ++covered;
    }
  }
  std::printf("pictures: %zu scenarios x %d^2 pixels, %zu covered, largest difference %.3g\n", scenarios.size(), kSize,
              covered, largest);
  EXPECT_EQ(wrongBackground, 0u);
  EXPECT_GT(covered, scenarios.size() * kSize * kSize / 4);
  EXPECT_LT(largest, kReferenceAgreement);
}

TEST_F(AtlasRun, TransformFeedbackOfTheVaryingsTellsWhatTheVertexShaderHandsOn) {
  const std::map<std::string, VaryingMeaning> right = meanings("", "");
  EXPECT_EQ(right.at("vertexSCO"), VaryingMeaning::EyePosition);
  EXPECT_EQ(right.at("normalSCO"), VaryingMeaning::EyeNormal);
  EXPECT_EQ(right.at("fmatdiff"), VaryingMeaning::Other);
  const std::string normal = "normalSCO = NormalMatrix * normal;";
  EXPECT_EQ(meanings(normal, "normalSCO = mat3(TG) * normal;").at("normalSCO"), VaryingMeaning::WorldNormal);
  EXPECT_EQ(meanings(normal, "normalSCO = normal;").at("normalSCO"), VaryingMeaning::ObjectNormal);
  EXPECT_EQ(meanings(normal, "normalSCO = mat3(view * TG) * normal;").at("normalSCO"),
            VaryingMeaning::EyeNormalNoInverseTranspose);
  // By its direction: a normal normalised already, or scaled, is still the normal.
  EXPECT_EQ(meanings(normal, "normalSCO = 3.0 * normalize(NormalMatrix * normal);").at("normalSCO"), VaryingMeaning::EyeNormal);
  EXPECT_EQ(meanings(normal, "normalSCO = -(NormalMatrix * normal);").at("normalSCO"), VaryingMeaning::Other);
  const std::string vertex = "vertexSCO = view * TG * vec4(vertex, 1.0);";
  EXPECT_EQ(meanings(vertex, "vertexSCO = TG * vec4(vertex, 1.0);").at("vertexSCO"), VaryingMeaning::WorldPosition);
  EXPECT_EQ(meanings(vertex, "vertexSCO = vec4(vertex, 1.0);").at("vertexSCO"), VaryingMeaning::ObjectPosition);
  EXPECT_EQ(meanings(vertex, "vertexSCO = view * TG * vec4(vertex, 0.5);").at("vertexSCO"), VaryingMeaning::Other);
}

TEST(AtlasVertexShader, RenamesTheStudentsMainAndKeepsTheirLineNumbers) {
  const std::string wrapped = atlasVertexShader("#version 330 core\nin vec3 vertex;\nvoid main() { gl_Position = vec4(vertex, 1.0); }\n");
  EXPECT_EQ(wrapped.rfind("#version 330 core\n#define main grader_student_main\n#line 2\nin vec3 vertex;\n", 0), 0u);
  EXPECT_THAT(wrapped, testing::HasSubstr("#undef main\n"));
  EXPECT_THAT(wrapped, testing::HasSubstr("grader_clip = gl_Position;"));
  // Without #version: 330, and line 1 is the student's first.
  EXPECT_EQ(atlasVertexShader("void main() {}").rfind("#version 330 core\n#define main grader_student_main\n#line 1\nvoid main() {}\n", 0), 0u);
  // A #version after comments, and a file without a final newline.
  EXPECT_EQ(atlasVertexShader("// x\n#version 330 core").rfind("// x\n#version 330 core\n#define main grader_student_main\n#line 3\n", 0), 0u);
}

TEST(AtlasFragmentShader, GlFragCoordIsTheHarnesssOnlyWhereTheShaderReadsIt) {
  const std::string plain = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  EXPECT_EQ(atlasFragmentShader(plain), plain);
  const std::string reads = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(gl_FragCoord.z, my_gl_FragCoord, 0.0, 1.0); }\n";
  const std::string wrapped = atlasFragmentShader(reads);
  EXPECT_THAT(wrapped, testing::HasSubstr("c = vec4(grader_FragCoord().z, my_gl_FragCoord, 0.0, 1.0);"));
  EXPECT_THAT(wrapped, testing::HasSubstr("in vec4 grader_clip;"));
  EXPECT_THAT(wrapped, testing::HasSubstr("#line 2\nout vec4 c;"));  // the student's line numbers
  // A redeclaration of gl_FragCoord is left alone, however it is spaced; one in a comment is none.
  const std::string redeclared = "#version 330 core\nlayout(origin_upper_left) in vec4\t gl_FragCoord ;\nout vec4 c;\n"
                                 "void main() { c = gl_FragCoord; }\n";
  EXPECT_EQ(atlasFragmentShader(redeclared), redeclared);
  const std::string commented = "#version 330 core\n// in vec4 gl_FragCoord;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n";
  EXPECT_THAT(atlasFragmentShader(commented), testing::HasSubstr("c = grader_FragCoord();"));
}

TEST_F(AtlasRun, AFragmentShaderWithExtensionsThatReadsGlFragCoordLinksAndKeepsItsLineNumbers) {
  const std::string vertex = "#version 330 core\nin vec3 vertex;\nvoid main() { gl_Position = vec4(vertex, 1.0); }\n";
  const std::string fragment = "#version 330 core\n// depth\n#extension GL_ARB_explicit_attrib_location : enable\n\n"
                               "layout(location = 0) out vec4 c;\nvoid main() { c = vec4(gl_FragCoord.zzz, 1.0); }\n";
  bind::Binding binding;  // every role absent: only the link matters here
  for (const rubric::Role role : rubric::allRoles())
    binding.roles.push_back({role, bind::BindingKind::Absent, "", GlslType::Other, true, {}, 0, {}, {}});
  const run::ProgramBuildOutcome built = buildAtlasProgram(*backend_, vertex, "a.vert", fragment, "a.frag", binding);
  ASSERT_TRUE(built.program) << (built.diagnostics.empty() ? "" : built.diagnostics.front().message);
  backend_->releaseProgram(built.program->id);
  EXPECT_THAT(atlasFragmentShader(fragment), testing::HasSubstr("enable\n// The grader's gl_FragCoord"));
  // An error the GL sees on line 6 is on line 6.
  std::string wrong = fragment;
  wrong.replace(wrong.find("1.0); }"), 3, "nope");
  const run::ProgramBuildOutcome rejected = buildAtlasProgram(*backend_, vertex, "a.vert", wrong, "a.frag", binding);
  ASSERT_FALSE(rejected.program);
  ASSERT_FALSE(rejected.diagnostics.empty());
  EXPECT_EQ(rejected.diagnostics.front().where.file, "a.frag");
  EXPECT_EQ(rejected.diagnostics.front().where.line, 6);
}

TEST_F(AtlasRun, AGlErrorInTheVertexShaderIsAtTheStudentsLine) {
  // Line 3 holds an error only the GL sees (glslang is not asked here).
  const std::string vertex = "#version 330 core\nin vec3 vertex;\nvoid main() { gl_Position = nope; }\n";
  const std::string fragment = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  bind::Binding binding;
  const run::ProgramBuildOutcome build = buildAtlasProgram(*backend_, vertex, "a.vert", fragment, "a.frag", binding);
  ASSERT_FALSE(build.program);
  ASSERT_FALSE(build.diagnostics.empty());
  EXPECT_EQ(build.diagnostics.front().where.file, "a.vert");
  EXPECT_EQ(build.diagnostics.front().where.line, 3);
}

}  // namespace
}  // namespace grader::raster
