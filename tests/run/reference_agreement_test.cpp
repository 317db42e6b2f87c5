// The reference GLSL shaders (reference/) and the CPU model (grader/model) are two statements of the
// same equations: on every scenario of the default set, their per-vertex colours (clamped to [0,1]) and
// gl_Position agree within kReferenceAgreement.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "grader/bind/binding.h"
#include "grader/compare/compare.h"
#include "grader/glsl/validate.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/load.h"
#include "grader/run/harness_run.h"
#include "grader/scene/scenarios.h"

namespace grader::run {
namespace {

std::string readSource(const std::string& relative) {
  std::ifstream in(std::string(GRADER_SOURCE_DIR) + "/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// One GL context and glslang for the whole suite, as in a worker.
class ReferenceAgreement : public testing::Test {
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

  /// Runs `shaderPath` on every scenario and returns the outputs, failing the test on any error.
  std::vector<VertexOutputs> runShader(const std::string& shaderPath, const std::vector<Scenario>& toRun,
                                       bind::Binding& binding) {
    const std::string source = readSource(shaderPath);
    const glsl::Validation validation = glsl::validateShader(*glslang_, {shaderPath, source}, glsl::ShaderStage::Vertex);
    EXPECT_TRUE(validation.compiled);
    Result<bind::Binding> bound = bind::bindInterface(validation.interface, rubric.roles, shaderPath);
    EXPECT_TRUE(bound.ok());
    if (!bound.ok()) return {};
    binding = *bound;
    HarnessRun run = runScenarios(*backend_, source, shaderPath, binding, scene, toRun, LightSpace::World, [](const std::string&) {});
    EXPECT_EQ(run.status, RunStatus::Ok) << (run.diagnostics.empty() ? "" : run.diagnostics.front().message);
    return run.outputs;
  }

  void expectAgreement(const std::string& shaderPath, const rubric::Rubric& reference) {
    bind::Binding binding;
    const std::vector<VertexOutputs> outputs = runShader(shaderPath, scenarios, binding);
    ASSERT_EQ(outputs.size(), scenarios.size());
    Tolerances agreement;
    agreement.colour = kReferenceAgreement;
    agreement.position = kReferenceAgreement;
    agreement.vertexShare = 1.0;
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      const VertexOutputs expected =
          model::evaluateScenario(scene, scenarios[s], rubric::referenceSettings(reference, binding.lightConstants()));
      ASSERT_EQ(outputs[s].size(), expected.size());
      const compare::ScenarioComparison c = compare::compareOutputs(outputs[s], expected, agreement);
      EXPECT_TRUE(c.colour.matches) << scenarios[s].id << ": colour off by " << c.colour.maxError;
      EXPECT_TRUE(c.position.matches) << scenarios[s].id << ": position off by " << c.position.maxError;
    }
  }

  static std::unique_ptr<glsl::GlslangProcess> glslang_;
  static std::unique_ptr<gl::GlBackend> backend_;
  rubric::Rubric rubric = *rubric::builtInRubric("lab-3.1-phong");
  scene::HarnessScene scene = scene::makeHarnessScene();
  std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, LightSpace::World);
};

std::unique_ptr<glsl::GlslangProcess> ReferenceAgreement::glslang_;
std::unique_ptr<gl::GlBackend> ReferenceAgreement::backend_;

TEST_F(ReferenceAgreement, PhongShaderMatchesTheModelOnEveryScenario) {
  expectAgreement("reference/phong.vert", rubric);
}

TEST_F(ReferenceAgreement, LambertShaderMatchesTheModelOnEveryScenario) {
  expectAgreement("reference/lambert.vert", *rubric::builtInRubric("lab-3.1-lambert"));
}

TEST_F(ReferenceAgreement, TheOutputsAreNotTrivial) {
  // A guard for the agreement tests: the scene is lit, with highlights and shadowed sides.
  bind::Binding binding;
  const std::vector<VertexOutputs> outputs = runShader("reference/phong.vert", {scenarios[0]}, binding);
  ASSERT_EQ(outputs.size(), 1u);
  double darkest = 1e9, brightest = 0.0;
  for (const glm::dvec3& c : outputs[0].colour) {
    darkest = std::min(darkest, c.x + c.y + c.z);
    brightest = std::max(brightest, c.x + c.y + c.z);
  }
  EXPECT_LT(darkest, 0.3);
  EXPECT_GT(brightest, 2.0);
}

TEST_F(ReferenceAgreement, AShaderWithoutVersionRunsAsGlsl330AndKeepsItsLineNumbers) {
  std::string source = readSource("reference/phong.vert");
  source.erase(0, source.find('\n') + 1);  // no #version line
  EXPECT_EQ(withVersionDirective(source).rfind("#version 330 core\n#line 1\n", 0), 0u);
  EXPECT_EQ(withVersionDirective("  # version 330\nvoid main() {}\n"), "  # version 330\nvoid main() {}\n");

  // Line 3 holds an error only the GL sees once the source is complete: an undeclared name.
  const gl::ProgramBuild broken =
      backend_->buildProgram({withVersionDirective("in vec3 vertex;\nvoid main() {\n  gl_Position = nope;\n}\n"),
                              harnessFragmentShader("fcolor", GlslType::Vec3), {}});
  EXPECT_FALSE(broken.program);
  EXPECT_THAT(broken.vertexLog, testing::HasSubstr("0:3("));

  bind::Binding binding;
  const std::string path = "no-version.vert";
  const glsl::Validation validation = glsl::validateShader(*glslang_, {path, source}, glsl::ShaderStage::Vertex);
  ASSERT_TRUE(validation.compiled);
  binding = *bind::bindInterface(validation.interface, rubric.roles, path);
  const HarnessRun run = runScenarios(*backend_, source, path, binding, scene, {scenarios[0]}, LightSpace::World, [](const std::string&) {});
  EXPECT_EQ(run.status, RunStatus::Ok) << (run.diagnostics.empty() ? "" : run.diagnostics.front().message);
}

TEST(HarnessFragmentShader, IsTheReferenceFileForTheLabsOutput) {
  EXPECT_EQ(harnessFragmentShader("fcolor", GlslType::Vec3), readSource("reference/harness.frag"));
}

TEST(HarnessFragmentShader, FollowsTheStudentsOutputNameAndType) {
  const std::string frag = harnessFragmentShader("colorV", GlslType::Vec4);
  EXPECT_THAT(frag, testing::HasSubstr("in vec4 colorV;"));
  EXPECT_THAT(frag, testing::HasSubstr("FragColor = vec4(colorV.rgb, 1.0);"));
}

}  // namespace
}  // namespace grader::run
