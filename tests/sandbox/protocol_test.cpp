#include "grader/sandbox/protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

namespace grader::sandbox {
namespace {

using testing::HasSubstr;

TEST(Protocol, RequestsRoundTrip) {
  const scene::HarnessScene scene = scene::makeHarnessScene();
  WorkerRequest request;
  request.shaderFile = "/tmp/x/shaders/a.vert";
  request.displayPath = "shaders/a.vert";
  request.roles = rubric::builtInRubric("lab-3.1-phong")->roles;
  request.uniforms = {{"stripes", {4.0}}, {"tint", {1.0, 0.5, 0.0}}};
  request.scenarios = scene::defaultScenarios(scene, {{1, 2, 3}, {0.8, 0.7, 0.6}, {0.1, 0.2, 0.3}}, LightSpace::World);

  Result<WorkerRequest> back = decodeRequest(encodeRequest(request));
  ASSERT_TRUE(back.ok()) << back.diagnostics().front().message;
  EXPECT_EQ(back->shaderFile, request.shaderFile);
  ASSERT_EQ(back->roles.size(), request.roles.size());
  EXPECT_EQ(back->roles[1].names, request.roles[1].names);
  EXPECT_EQ(back->roles[4].required, request.roles[4].required);
  ASSERT_EQ(back->uniforms.size(), 2u);
  EXPECT_EQ(back->uniforms[1].value, (std::vector<double>{1.0, 0.5, 0.0}));
  ASSERT_EQ(back->scenarios.size(), request.scenarios.size());
  for (std::size_t s = 0; s < request.scenarios.size(); ++s) {
    EXPECT_EQ(back->scenarios[s].view, request.scenarios[s].view);  // exactly: doubles survive JSON
    EXPECT_EQ(back->scenarios[s].light.colour, request.scenarios[s].light.colour);
    EXPECT_EQ(back->scenarios[s].objects[1].model, request.scenarios[s].objects[1].model);
    EXPECT_EQ(back->scenarios[s].objects[0].material.shininess, request.scenarios[s].objects[0].material.shininess);
  }
}

TEST(Protocol, AMalformedRequestIsAnError) {
  EXPECT_FALSE(decodeRequest("{").ok());
  EXPECT_FALSE(decodeRequest(R"({"shaderFile": 3})").ok());
}

WorkerResult sampleResult() {
  WorkerResult r;
  r.status = WorkerStatus::Ok;
  r.diagnostics = {{Severity::Warning, {"a.vert", 3, 7}, "unused", "remove it"}};
  r.interface.uniforms = {{"posFocus", GlslType::Vec4, "vec4", 12, true, {}}};
  r.interface.constants = {{"llumAmbient", GlslType::Vec3, {0.2, 0.2, 0.2}, 9, false, {}}};
  bind::Binding b;
  for (rubric::Role role : rubric::allRoles()) b.roles.push_back({role, bind::BindingKind::Absent, "", GlslType::Other, true, {}, 0, {}, {}});
  b.roles[static_cast<std::size_t>(rubric::Role::AmbientLight)] = {rubric::Role::AmbientLight, bind::BindingKind::Constant,
                                                                   "llumAmbient", GlslType::Vec3, true, {0.2, 0.2, 0.2}, 9, {}, {}};
  b.extraUniforms = {{"stripes", GlslType::Int, 14, {4.0}, true, {}}};
  b.normalMatrixSpace = bind::NormalMatrixSpace::World;
  r.binding = b;
  r.glDescription = "4.5 (Core Profile) Mesa";
  r.outputs = {VertexOutputs{{{0.1, 0.2, 0.3}, {1.5, -0.5, 0.0}}, {{1, 2, 3, 4}, {5, 6, 7, 8}}}};
  r.varyings = {{"normalSCO", 20, VaryingMeaning::WorldNormal, true}, {"fmatdiff", 22, VaryingMeaning::Other, false}};
  return r;
}

/// A request of `scenarios` scenarios (only their count and ids matter to a response).
WorkerRequest requestOf(std::size_t scenarios) {
  WorkerRequest request;
  for (std::size_t s = 0; s < scenarios; ++s) {
    Scenario scenario;
    scenario.id = "s" + std::to_string(s);
    request.scenarios.push_back(scenario);
  }
  return request;
}

std::string responseOf(const WorkerResult& r) {
  return encodeFrame(FrameKind::Stage, "validate") + encodeFrame(FrameKind::Stage, "gl-draw") +
         encodeFrame(FrameKind::Outputs, encodeOutputs(r.outputs)) + encodeFrame(FrameKind::Result, encodeResult(r));
}

TEST(Protocol, ResponsesRoundTrip) {
  const WorkerResult r = sampleResult();
  std::string stage;
  Result<WorkerResult> back = decodeResponse(responseOf(r), requestOf(1), 2, stage);
  ASSERT_TRUE(back.ok()) << back.diagnostics().front().message;
  EXPECT_EQ(stage, "gl-draw");
  EXPECT_EQ(back->status, WorkerStatus::Ok);
  EXPECT_EQ(back->diagnostics[0].where.column, 7);
  EXPECT_EQ(back->interface.uniforms[0].type, GlslType::Vec4);
  ASSERT_TRUE(back->binding);
  EXPECT_EQ(*back->binding->lightConstants().ambient, glm::dvec3(0.2));  // constants travel as doubles
  EXPECT_EQ(back->binding->extraUniforms[0].name, "stripes");
  EXPECT_EQ(back->binding->extraUniforms[0].value, std::vector<double>{4.0});
  EXPECT_EQ(back->binding->normalMatrixSpace, bind::NormalMatrixSpace::World);  // what the pictures are drawn with
  ASSERT_EQ(back->outputs.size(), 1u);
  EXPECT_EQ(back->outputs[0].colour[1], glm::dvec3(1.5, -0.5, 0.0));
  EXPECT_EQ(back->outputs[0].clipPosition[1], glm::dvec4(5, 6, 7, 8));
  ASSERT_EQ(back->varyings.size(), 2u);
  EXPECT_EQ(back->varyings[0].meaning, VaryingMeaning::WorldNormal);
  EXPECT_EQ(back->varyings[0].line, 20);
  EXPECT_TRUE(back->varyings[0].readByFragment);
  EXPECT_EQ(back->varyings[1].name, "fmatdiff");
  EXPECT_FALSE(back->varyings[1].readByFragment);
}

TEST(Protocol, TruncatedOrMissizedResponsesAreErrorsThatKeepTheLastStage) {
  const std::string full = responseOf(sampleResult());
  std::string stage;
  Result<WorkerResult> truncated = decodeResponse(full.substr(0, full.size() - 10), requestOf(1), 2, stage);
  ASSERT_FALSE(truncated.ok());
  EXPECT_THAT(truncated.diagnostics()[0].message, HasSubstr("ends inside a frame"));
  EXPECT_EQ(stage, "gl-draw");
  EXPECT_FALSE(decodeResponse(full, requestOf(1), 3, stage).ok());  // the outputs hold 2 vertices, not 3
  EXPECT_FALSE(decodeResponse(encodeFrame(FrameKind::Stage, "validate"), requestOf(1), 2, stage).ok());
}

TEST(Protocol, AVaryingOfUnknownMeaningIsAMalformedResult) {
  std::string result = encodeResult(sampleResult());
  const std::size_t at = result.find("world-normal");
  ASSERT_NE(at, std::string::npos);
  result.replace(at, 12, "world-normaX");
  const std::string response = encodeFrame(FrameKind::Outputs, encodeOutputs(sampleResult().outputs)) +
                               encodeFrame(FrameKind::Result, result);
  std::string stage;
  const Result<WorkerResult> back = decodeResponse(response, requestOf(1), 2, stage);
  ASSERT_FALSE(back.ok());
  EXPECT_THAT(back.diagnostics()[0].message, HasSubstr("unknown meaning"));
}

TEST(Protocol, PictureJobsRoundTrip) {
  // A picture job: the graded result's binding travels in the request; the answer is two pictures of 2x2 pixels.
  WorkerRequest request = requestOf(2);
  request.pictureBinding = sampleResult().binding;
  request.pictureSize = 2;
  Result<WorkerRequest> asked = decodeRequest(encodeRequest(request));
  ASSERT_TRUE(asked.ok()) << asked.diagnostics().front().message;
  ASSERT_TRUE(asked->pictureBinding);
  EXPECT_EQ(asked->pictureBinding->extraUniforms[0].name, "stripes");
  EXPECT_EQ(asked->pictureSize, 2);

  WorkerResult r;
  r.status = WorkerStatus::Ok;
  for (int s = 0; s < 2; ++s) {
    PixelPicture p{"s" + std::to_string(s), 2, {}, {}};
    for (int i = 0; i < 12; ++i) p.colour.push_back(static_cast<float>(s * 100 + i));
    for (int i = 0; i < 16; ++i) p.surface.push_back(static_cast<float>(-s * 100 - i));
    r.pictures.push_back(p);
  }
  const std::string response = encodeFrame(FrameKind::Pictures, encodePictures(r.pictures)) +
                               encodeFrame(FrameKind::Result, encodeResult(r));
  std::string stage;
  Result<WorkerResult> back = decodeResponse(response, request, 2, stage);
  ASSERT_TRUE(back.ok()) << back.diagnostics().front().message;
  ASSERT_EQ(back->pictures.size(), 2u);
  EXPECT_EQ(back->pictures[1].scenarioId, "s1");
  EXPECT_EQ(back->pictures[1].colour[11], 111.0f);
  EXPECT_EQ(back->pictures[1].surface[15], -115.0f);
  EXPECT_EQ(back->pictures[0].surface[0], 0.0f);
  // Missized pictures, or a frame of the other kind of job, are the worker's failure.
  EXPECT_FALSE(decodeResponse(response, requestOf(2), 2, stage).ok());
  EXPECT_FALSE(decodeResponse(responseOf(sampleResult()), request, 2, stage).ok());
  request.pictureSize = 3;
  EXPECT_FALSE(decodeResponse(response, request, 2, stage).ok());
  request.pictureSize = 0;
  EXPECT_FALSE(decodeRequest(encodeRequest(request)).ok());
}

}  // namespace
}  // namespace grader::sandbox
