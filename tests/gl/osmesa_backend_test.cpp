#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "grader/gl/backend.h"

namespace grader::gl {
namespace {

using ::testing::HasSubstr;

/// Transform feedback returns the GL's own float arithmetic; a few ulps of slack for fused multiply-adds.
constexpr float kCaptureTolerance = 1e-6f;
/// A render target stores 8 bits per channel: a colour comes back within half a level of what was written.
constexpr float kEightBitTolerance = 0.5f / 255.0f + 1e-6f;

constexpr const char* kTintVertexShader = R"(#version 330 core
in vec3 vertex;
in vec3 normal;  // declared but unused: inactive
uniform mat4 M;
uniform vec3 tint;
out vec3 fcolor;
void main() {
  fcolor = vertex * tint;
  gl_Position = M * vec4(vertex, 1.0);
}
)";

constexpr const char* kColourFragmentShader = R"(#version 330 core
in vec3 fcolor;
out vec4 fragColor;
void main() { fragColor = vec4(fcolor, 1.0); }
)";

/// Positions pass through; the fragment shader paints one uniform colour.
constexpr const char* kPassThroughVertexShader = R"(#version 330 core
in vec3 vertex;
void main() { gl_Position = vec4(vertex, 1.0); }
)";

constexpr const char* kUniformColourFragmentShader = R"(#version 330 core
uniform vec4 colour;
out vec4 fragColor;
void main() { fragColor = colour; }
)";

class OsMesaBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<GlBackend>> created = createOsMesaBackend(BackendOptions{.maxImageSize = 512});
    ASSERT_TRUE(created.ok()) << created.diagnostics().front().message;
    backend_ = std::move(created).value();
  }

  /// Builds a program and fails the test, showing the GL's logs, when it does not link.
  ProgramId build(const ProgramSource& source) {
    const ProgramBuild built = backend_->buildProgram(source);
    EXPECT_TRUE(built.program.has_value())
        << "vertex: " << built.vertexLog << "\nfragment: " << built.fragmentLog
        << "\nlink: " << built.linkLog;
    return built.program.value_or(0);
  }

  std::unique_ptr<GlBackend> backend_;
};

std::vector<float> flatten(const std::vector<glm::vec3>& points) {
  std::vector<float> floats;
  for (const glm::vec3& p : points) floats.insert(floats.end(), {p.x, p.y, p.z});
  return floats;
}

/// An axis-aligned rectangle in clip space at depth z, as two indexed triangles.
DrawBatch rectangle(float x0, float y0, float x1, float y1, float z, glm::vec4 colour) {
  DrawBatch batch;
  batch.vertexCount = 4;
  batch.attributes = {{"vertex", 3, flatten({{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}})}};
  batch.uniforms = {{"colour", colour}};
  batch.triangles = {0, 1, 2, 0, 2, 3};
  return batch;
}

glm::vec4 pixel(const Image& image, int column, int row) {
  const auto at = static_cast<std::size_t>(4 * (row * image.width + column));
  return {image.rgba[at], image.rgba[at + 1], image.rgba[at + 2], image.rgba[at + 3]};
}

void expectColour(const Image& image, int column, int row, glm::vec4 expected) {
  const glm::vec4 actual = pixel(image, column, row);
  for (int channel = 0; channel < 4; ++channel) {
    EXPECT_NEAR(actual[channel], expected[channel], kEightBitTolerance)
        << "channel " << channel << " of pixel (" << column << ", " << row << ")";
  }
}

TEST_F(OsMesaBackendTest, DescribesAMesaLlvmpipeCoreContext) {
  const std::string description = backend_->description();
  EXPECT_THAT(description, HasSubstr("Core Profile"));
  EXPECT_THAT(description, HasSubstr("Mesa"));
  EXPECT_THAT(description, HasSubstr("llvmpipe"));
}

TEST_F(OsMesaBackendTest, CapturesEveryVaryingOfEveryVertexExactly) {
  const ProgramId program = build({kTintVertexShader, kColourFragmentShader, {"fcolor", "gl_Position"}});
  const std::vector<glm::vec3> vertices = {{0, 0, 0}, {1, 2, 3}, {-0.5f, 0.25f, 4}, {10, -20, 0.125f}};
  const glm::vec3 tint{0.5f, 2.0f, -1.0f};
  const glm::mat4 M =
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, -2.0f, 0.5f)), glm::vec3(2.0f, 3.0f, 0.25f));

  DrawBatch batch;
  batch.vertexCount = static_cast<int>(vertices.size());
  batch.attributes = {{"vertex", 3, flatten(vertices)}};
  batch.uniforms = {{"M", M}, {"tint", tint}};
  const Result<Capture> captured = backend_->capture(program, batch);
  ASSERT_TRUE(captured.ok()) << captured.diagnostics().front().message;

  ASSERT_EQ(captured->vertexCount, 4);
  ASSERT_EQ(captured->varyings.size(), 2u);
  const CapturedVarying& fcolor = captured->varyings[0];
  const CapturedVarying& position = captured->varyings[1];
  EXPECT_EQ(fcolor.name, "fcolor");
  EXPECT_EQ(fcolor.components, 3);
  ASSERT_EQ(fcolor.values.size(), 12u);
  EXPECT_EQ(position.name, "gl_Position");
  EXPECT_EQ(position.components, 4);
  ASSERT_EQ(position.values.size(), 16u);
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const glm::vec3 colour = vertices[v] * tint;
    const glm::vec4 clip = M * glm::vec4(vertices[v], 1.0f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(fcolor.values[3 * v + c], colour[c], kCaptureTolerance)
          << "vertex " << v << ", component " << c;
    }
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(position.values[4 * v + c], clip[c], kCaptureTolerance)
          << "vertex " << v << ", component " << c;
    }
  }
}

TEST_F(OsMesaBackendTest, CapturesVaryingsInTheRequestedOrderWithTheirOwnSizes) {
  constexpr const char* kMixedVertexShader = R"(#version 330 core
in vec3 vertex;
out float depth;
out vec4 shade;
void main() {
  depth = vertex.z;
  shade = vec4(vertex, 7.0);
  gl_Position = vec4(vertex, 1.0);
}
)";
  constexpr const char* kMixedFragmentShader = R"(#version 330 core
in float depth;
in vec4 shade;
out vec4 fragColor;
void main() { fragColor = shade * depth; }
)";
  const ProgramId program = build({kMixedVertexShader, kMixedFragmentShader, {"shade", "depth"}});
  DrawBatch batch;
  batch.vertexCount = 2;
  batch.attributes = {{"vertex", 3, {1, 2, 3, 4, 5, 6}}};
  const Result<Capture> captured = backend_->capture(program, batch);
  ASSERT_TRUE(captured.ok()) << captured.diagnostics().front().message;
  ASSERT_EQ(captured->varyings.size(), 2u);
  EXPECT_EQ(captured->varyings[0].name, "shade");
  EXPECT_EQ(captured->varyings[0].components, 4);
  EXPECT_EQ(captured->varyings[0].values, (std::vector<float>{1, 2, 3, 7, 4, 5, 6, 7}));
  EXPECT_EQ(captured->varyings[1].name, "depth");
  EXPECT_EQ(captured->varyings[1].components, 1);
  EXPECT_EQ(captured->varyings[1].values, (std::vector<float>{3, 6}));
}

TEST_F(OsMesaBackendTest, SkipsAttributesAndUniformsTheProgramDoesNotHave) {
  const ProgramId program = build({kTintVertexShader, kColourFragmentShader, {"fcolor"}});
  DrawBatch batch;
  batch.vertexCount = 2;
  batch.attributes = {{"normal", 3, {9, 9, 9, 9, 9, 9}},  // declared in the shader, but inactive
                      {"texCoord", 2, {9, 9, 9, 9}},      // not declared at all
                      {"vertex", 3, {1, 2, 3, -1, -2, -3}}};
  batch.uniforms = {{"noSuchUniform", 3.0f}, {"M", glm::mat4(1.0f)}, {"tint", glm::vec3(1, 10, 100)}};
  const Result<Capture> captured = backend_->capture(program, batch);
  ASSERT_TRUE(captured.ok()) << captured.diagnostics().front().message;
  ASSERT_EQ(captured->varyings.size(), 1u);
  EXPECT_EQ(captured->varyings[0].values, (std::vector<float>{1, 20, 300, -1, -20, -300}));
}

TEST_F(OsMesaBackendTest, AUniformOfTheWrongTypeIsAnErrorNamingIt) {
  constexpr const char* kVec4FocusShader = R"(#version 330 core
in vec3 vertex;
uniform vec4 posFocus;
out vec3 fcolor;
void main() {
  fcolor = posFocus.xyz - vertex;
  gl_Position = vec4(vertex, 1.0);
}
)";
  const ProgramId program = build({kVec4FocusShader, kColourFragmentShader, {"fcolor"}});
  DrawBatch batch;
  batch.vertexCount = 1;
  batch.attributes = {{"vertex", 3, {0, 0, 0}}};
  batch.uniforms = {{"posFocus", glm::vec3(1, 2, 3)}};
  const Result<Capture> captured = backend_->capture(program, batch);
  ASSERT_FALSE(captured.ok());
  ASSERT_EQ(captured.diagnostics().size(), 1u);
  EXPECT_EQ(captured.diagnostics()[0].severity, Severity::Error);
  EXPECT_EQ(captured.diagnostics()[0].message,
            "uniform posFocus is vec4 in the shader but the harness sets a vec3");

  batch.uniforms = {{"posFocus", 2}};
  const Result<Capture> withInt = backend_->capture(program, batch);
  ASSERT_FALSE(withInt.ok());
  EXPECT_EQ(withInt.diagnostics()[0].message,
            "uniform posFocus is vec4 in the shader but the harness sets an int");

  batch.uniforms = {{"posFocus", glm::vec4(1, 2, 3, 1)}};  // the backend is still usable afterwards
  const Result<Capture> fixed = backend_->capture(program, batch);
  ASSERT_TRUE(fixed.ok()) << fixed.diagnostics().front().message;
  EXPECT_EQ(fixed->varyings[0].values, (std::vector<float>{1, 2, 3}));
}

TEST_F(OsMesaBackendTest, ACompileErrorGivesNoProgramAndTheGlLogWithItsLine) {
  constexpr const char* kBrokenVertexShader = R"(#version 330 core
in vec3 vertex;
void main() { gl_Position = vec4(undeclaredThing, 1.0); }
)";
  const ProgramBuild built = backend_->buildProgram({kBrokenVertexShader, kColourFragmentShader, {"fcolor"}});
  EXPECT_FALSE(built.program.has_value());
  EXPECT_THAT(built.vertexLog, HasSubstr("error"));
  EXPECT_THAT(built.vertexLog, HasSubstr("0:3("));
  EXPECT_THAT(built.vertexLog, HasSubstr("undeclaredThing"));
  EXPECT_EQ(built.fragmentLog, "");
}

TEST_F(OsMesaBackendTest, CapturingAVaryingTheShaderDoesNotWriteIsALinkError) {
  const ProgramBuild built =
      backend_->buildProgram({kPassThroughVertexShader, kUniformColourFragmentShader, {"fcolor"}});
  EXPECT_FALSE(built.program.has_value());
  EXPECT_THAT(built.linkLog, HasSubstr("fcolor"));
}

TEST_F(OsMesaBackendTest, RejectsProgramsItDidNotBuildOrHasReleased) {
  const ProgramId program = build({kPassThroughVertexShader, kUniformColourFragmentShader, {}});
  backend_->releaseProgram(program);
  const Result<Capture> captured = backend_->capture(program, DrawBatch{});
  ASSERT_FALSE(captured.ok());
  EXPECT_THAT(captured.diagnostics()[0].message, HasSubstr("was not built by this GL backend"));
}

TEST_F(OsMesaBackendTest, RejectsAttributeDataOfTheWrongLength) {
  const ProgramId program = build({kTintVertexShader, kColourFragmentShader, {"fcolor"}});
  DrawBatch batch;
  batch.vertexCount = 3;
  batch.attributes = {{"vertex", 3, {1, 2, 3, 4, 5, 6}}};
  const Result<Capture> captured = backend_->capture(program, batch);
  ASSERT_FALSE(captured.ok());
  EXPECT_EQ(captured.diagnostics()[0].message,
            "attribute vertex has 6 floats, but 3 vertices of 3 components need 9");
}

TEST_F(OsMesaBackendTest, RendersAFullScreenRectangleOverTheClearColour) {
  const ProgramId program = build({kPassThroughVertexShader, kUniformColourFragmentShader, {}});
  const glm::vec4 red{1, 0, 0, 1};
  const std::vector<DrawBatch> batches = {rectangle(-1, -1, 1, 1, 0, red)};
  const Result<Image> image = backend_->render(program, batches, {64, 48, {0, 0, 1, 1}});
  ASSERT_TRUE(image.ok()) << image.diagnostics().front().message;
  ASSERT_EQ(image->width, 64);
  ASSERT_EQ(image->height, 48);
  ASSERT_EQ(image->rgba.size(), 4u * 64 * 48);
  for (int row = 0; row < 48; ++row) {
    for (int column = 0; column < 64; ++column)
      ASSERT_EQ(pixel(*image, column, row), red) << column << "," << row;
  }
}

TEST_F(OsMesaBackendTest, RowZeroOfTheImageIsTheTop) {
  const ProgramId program = build({kPassThroughVertexShader, kUniformColourFragmentShader, {}});
  const glm::vec4 red{1, 0, 0, 1};
  const glm::vec4 clear{0.2f, 0.4f, 0.6f, 1.0f};
  const std::vector<DrawBatch> upperHalf = {rectangle(-1, 0, 1, 1, 0, red)};  // clip-space y up
  const Result<Image> image = backend_->render(program, upperHalf, {32, 32, clear});
  ASSERT_TRUE(image.ok()) << image.diagnostics().front().message;
  for (int column : {0, 15, 31}) {
    expectColour(*image, column, 0, red);
    expectColour(*image, column, 15, red);
    expectColour(*image, column, 16, clear);
    expectColour(*image, column, 31, clear);
  }
}

TEST_F(OsMesaBackendTest, TestsDepthAcrossBatchesAndDrawsUnindexedBatches) {
  const ProgramId program = build({kPassThroughVertexShader, kUniformColourFragmentShader, {}});
  const glm::vec4 near{0, 1, 0, 1};
  const glm::vec4 far{1, 0, 1, 1};
  DrawBatch unindexedFar = rectangle(-1, -1, 1, 1, 0.5f, far);  // as six vertices, no indices
  unindexedFar.vertexCount = 6;
  unindexedFar.attributes[0].data =
      flatten({{-1, -1, 0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f}, {-1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}});
  unindexedFar.triangles.clear();
  const std::vector<DrawBatch> batches = {rectangle(-1, -1, 0, 1, -0.5f, near), unindexedFar};
  const Result<Image> image = backend_->render(program, batches, {16, 16, {0, 0, 0, 1}});
  ASSERT_TRUE(image.ok()) << image.diagnostics().front().message;
  expectColour(*image, 2, 8, near);  // the near left half, drawn first, survives the far batch
  expectColour(*image, 13, 8, far);
}

TEST_F(OsMesaBackendTest, RendersColourComputedPerFragment) {
  // Per-fragment: the colour depends on the interpolated position, so it changes inside one triangle.
  constexpr const char* kPositionVertexShader = R"(#version 330 core
in vec3 vertex;
out vec2 ndc;
void main() {
  ndc = vertex.xy;
  gl_Position = vec4(vertex, 1.0);
}
)";
  constexpr const char* kStepFragmentShader = R"(#version 330 core
in vec2 ndc;
uniform vec3 lightColour;
out vec4 fragColor;
void main() { fragColor = vec4(lightColour * step(0.0, ndc.x), 1.0); }
)";
  const ProgramId program = build({kPositionVertexShader, kStepFragmentShader, {}});
  DrawBatch triangle;
  triangle.vertexCount = 3;
  triangle.attributes = {{"vertex", 3, flatten({{-1, -1, 0}, {3, -1, 0}, {-1, 3, 0}})}};
  triangle.uniforms = {{"lightColour", glm::vec3(0.2f, 0.6f, 1.0f)}};
  const Result<Image> image = backend_->render(program, std::vector<DrawBatch>{triangle}, {32, 32, {}});
  ASSERT_TRUE(image.ok()) << image.diagnostics().front().message;
  expectColour(*image, 3, 10, {0, 0, 0, 1});
  expectColour(*image, 28, 10, {0.2f, 0.6f, 1.0f, 1});
}

TEST_F(OsMesaBackendTest, RejectsImageSizesOutOfRangeAndBadIndices) {
  const ProgramId program = build({kPassThroughVertexShader, kUniformColourFragmentShader, {}});
  const std::vector<DrawBatch> batches = {rectangle(-1, -1, 1, 1, 0, {1, 1, 1, 1})};
  for (const RenderTarget& target :
       {RenderTarget{0, 16, {}}, RenderTarget{16, -1, {}}, RenderTarget{513, 16, {}}}) {
    const Result<Image> image = backend_->render(program, batches, target);
    ASSERT_FALSE(image.ok());
    EXPECT_THAT(image.diagnostics()[0].message, HasSubstr("width and height must be 1 to 512"));
  }
  std::vector<DrawBatch> badIndices = batches;
  badIndices[0].triangles[4] = 4;
  const Result<Image> image = backend_->render(program, badIndices, {16, 16, {}});
  ASSERT_FALSE(image.ok());
  EXPECT_EQ(image.diagnostics()[0].message, "draw batch 0 uses vertex 4 but has only 4 vertices");
}

TEST(OsMesaBackend, TwoBackendsOnOneThreadKeepTheirOwnPrograms) {
  Result<std::unique_ptr<GlBackend>> first = createOsMesaBackend();
  Result<std::unique_ptr<GlBackend>> second = createOsMesaBackend();
  ASSERT_TRUE(first.ok() && second.ok());
  const ProgramBuild built = (*first)->buildProgram({kTintVertexShader, kColourFragmentShader, {"fcolor"}});
  ASSERT_TRUE(built.program.has_value()) << built.vertexLog << built.linkLog;
  ASSERT_TRUE((*second)->buildProgram({kTintVertexShader, kColourFragmentShader, {"fcolor"}}).program);
  DrawBatch batch;
  batch.vertexCount = 1;
  batch.attributes = {{"vertex", 3, {1, 2, 3}}};
  batch.uniforms = {{"M", glm::mat4(1.0f)}, {"tint", glm::vec3(2)}};
  const Result<Capture> captured = (*first)->capture(*built.program, batch);
  ASSERT_TRUE(captured.ok()) << captured.diagnostics().front().message;
  EXPECT_EQ(captured->varyings[0].values, (std::vector<float>{2, 4, 6}));
}

}  // namespace
}  // namespace grader::gl
