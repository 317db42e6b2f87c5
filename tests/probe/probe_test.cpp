// The probe stage against fake students: a GL backend that runs a "student's program" written in C++. Each
// fake student is the lab's correct Phong shader (the CPU model) under names of its own: it reads its uniforms
// and attributes by those names from each draw, as a GL would, so a wrong assignment of roles gives wrong
// outputs exactly as it would on the real GL. The real harness (run/) builds every draw.

#include "grader/probe/probe.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

namespace grader::probe {
namespace {

using bind::Binding;
using bind::BindingKind;
using bind::Evidence;
using rubric::Role;
using testing::HasSubstr;

/// How a fake student names and uses its inputs. Empty names are unused.
struct StudentNames {
  std::string vertex = "vertex", normal = "normal", ka = "matamb", kd = "matdiff", ks = "matspec", shininess = "matshin";
  std::string proj = "proj", view = "view", model = "TG";
  std::string modelView;            ///< gl_Position = proj * modelView * vertex, and lighting with it
  std::string lightPosition = "posFocus";
  LightSpace lightGivenIn = LightSpace::World;  ///< the space the student's light uniform is in
  std::optional<glm::dvec3> lightPositionConstant;
  std::string lightColour = "colFocus";
  std::optional<glm::dvec3> lightColourConstant;
  std::string ambient = "llumAmbient";
  std::optional<glm::dvec3> ambientConstant;
  bool forgetsAmbient = false;  ///< a mistake: no ambient term
  std::string toggle;           ///< a bool uniform that, when it is toggleBlackWhen, turns the colour black
  bool toggleBlackWhen = true;
  std::string normalMatrix;     ///< a mat3 uniform N = normalMatrix * normal, as the lab's second method
  bool viewAppliedToTheNormalMatrix = false;  ///< a mistake: N = mat3(view) * normalMatrix * normal
  bool litInWorldSpace = false; ///< with normalMatrix: the shader lights in world space (its program sends the
                                ///< normal matrix of TG alone, and the camera in world space in cameraPos)
  std::string output = "fcolor";
};

class FakeStudentBackend : public gl::GlBackend {
 public:
  explicit FakeStudentBackend(StudentNames names) : names_(std::move(names)) {}

  std::string description() const override { return "fake student"; }
  gl::ProgramBuild buildProgram(const gl::ProgramSource& source) override {
    programs_[++nextId_] = source.capturedVaryings;
    return {nextId_, "", "", ""};
  }
  void releaseProgram(gl::ProgramId) override {}
  Result<gl::Image> render(gl::ProgramId, std::span<const gl::DrawBatch>, const gl::RenderTarget&) override {
    return fail("not drawn by the fake");
  }

  Result<gl::Capture> capture(gl::ProgramId program, const gl::DrawBatch& batch) override {
    ++draws;
    const StudentNames& n = names_;
    const auto mat4 = [&](const std::string& name) {
      for (const gl::NamedUniform& u : batch.uniforms)
        if (u.name == name) {
          if (const glm::mat4* m = std::get_if<glm::mat4>(&u.value)) return glm::dmat4(*m);
          return glm::dmat4(0.0);
        }
      return glm::dmat4(0.0);  // a GL uniform never set is 0
    };
    const auto vec3 = [&](const std::string& name) {
      for (const gl::NamedUniform& u : batch.uniforms)
        if (u.name == name) {
          if (const glm::vec3* v = std::get_if<glm::vec3>(&u.value)) return glm::dvec3(*v);
          if (const glm::vec4* v = std::get_if<glm::vec4>(&u.value)) return glm::dvec3(*v);
        }
      return glm::dvec3(0.0);
    };
    const auto mat3 = [&](const std::string& name) {
      for (const gl::NamedUniform& u : batch.uniforms)
        if (u.name == name)
          if (const glm::mat3* m = std::get_if<glm::mat3>(&u.value)) return glm::dmat3(*m);
      return glm::dmat3(0.0);
    };
    const auto flag = [&](const std::string& name) {
      for (const gl::NamedUniform& u : batch.uniforms)
        if (u.name == name)
          if (const int* i = std::get_if<int>(&u.value)) return *i != 0;
      return false;
    };
    const auto attribute = [&](const std::string& name) -> const gl::VertexAttribute* {
      for (const gl::VertexAttribute& a : batch.attributes)
        if (a.name == name) return &a;
      return nullptr;
    };
    const auto at = [&](const std::string& name, int v, int components) {
      glm::dvec3 out(0.0);
      if (const gl::VertexAttribute* a = attribute(name))
        for (int c = 0; c < components; ++c) out[c] = a->data[static_cast<std::size_t>(v * a->components + c)];
      return out;
    };

    Scenario s;
    s.view = n.modelView.empty() ? mat4(n.view) : glm::dmat4(1.0);
    s.projection = mat4(n.proj);
    s.light.position = n.lightPositionConstant ? *n.lightPositionConstant : vec3(n.lightPosition);
    s.light.colour = n.lightColourConstant ? *n.lightColourConstant : vec3(n.lightColour);
    s.light.ambient = n.forgetsAmbient ? glm::dvec3(0.0) : n.ambientConstant ? *n.ambientConstant : vec3(n.ambient);
    ObjectPose pose;
    pose.model = n.modelView.empty() ? mat4(n.model) : mat4(n.modelView);
    pose.material = {at(n.ka, 0, 3), at(n.kd, 0, 3), at(n.ks, 0, 3), at(n.shininess, 0, 1).x};
    model::ReferenceSettings settings;
    // A student whose lighting uses a model-view matrix has no view matrix: its light is given in eye space.
    settings.lightSpace = n.modelView.empty() ? n.lightGivenIn : LightSpace::Eye;

    // A student who lights in world space reads no view matrix in its lighting: only where the camera is.
    // Lighting in a space moved to the camera, without turning, gives it the same colours.
    Scenario lit = s;
    if (n.litInWorldSpace) lit.view = glm::translate(glm::dmat4(1.0), -vec3("cameraPos"));
    gl::Capture capture;
    capture.vertexCount = batch.vertexCount;
    for (const std::string& varying : programs_.at(program)) {
      gl::CapturedVarying out{varying, varying == "gl_Position" ? 4 : 3, {}};
      for (int v = 0; v < batch.vertexCount; ++v) {
        glm::dvec3 normal = at(n.normal, v, 3);
        if (!n.normalMatrix.empty()) {
          // The model brings `normal` to its lighting space with the inverse transpose of view * TG; feed it the
          // object normal that this student's N (normalMatrix * normal) stands for.
          const glm::dmat3 viewed = n.viewAppliedToTheNormalMatrix ? glm::dmat3(s.view) : glm::dmat3(1.0);
          normal = glm::transpose(glm::dmat3(lit.view * pose.model)) * (viewed * mat3(n.normalMatrix) * normal);
        }
        const model::ShadedVertex shaded = model::shadeVertex(at(n.vertex, v, 3), normal, pose, lit, settings);
        const model::ShadedVertex placed = model::shadeVertex(at(n.vertex, v, 3), normal, pose, s, settings);
        if (varying == "gl_Position") {
          for (int c = 0; c < 4; ++c) out.values.push_back(static_cast<float>(placed.clipPosition[c]));
        } else {
          const glm::dvec3 colour = varying == n.output && !(n.toggle.size() && flag(n.toggle) == n.toggleBlackWhen) ? shaded.colour() : glm::dvec3(0.0);
          for (int c = 0; c < 3; ++c) out.values.push_back(static_cast<float>(colour[c]));
        }
      }
      capture.varyings.push_back(std::move(out));
    }
    return capture;
  }

  std::size_t draws = 0;

 private:
  StudentNames names_;
  std::map<gl::ProgramId, std::vector<std::string>> programs_;
  gl::ProgramId nextId_ = 0;
};

InterfaceVariable var(const std::string& name, GlslType type, int line = 1) {
  return {name, type, glslTypeName(type), line, true, {}};
}

/// The interface a shader written with `n` declares (plus `extraConstants` in its code).
ShaderInterface interfaceOf(const StudentNames& n, std::vector<CodeConstant> codeConstants = {}) {
  ShaderInterface s;
  for (const std::string& a : {n.vertex, n.normal, n.ka, n.kd, n.ks})
    if (!a.empty()) s.inputs.push_back(var(a, GlslType::Vec3));
  if (!n.shininess.empty()) s.inputs.push_back(var(n.shininess, GlslType::Float));
  for (const std::string& m : {n.proj, n.view, n.model, n.modelView})
    if (!m.empty() && !(n.modelView.size() && (m == n.view || m == n.model))) s.uniforms.push_back(var(m, GlslType::Mat4));
  if (!n.lightPositionConstant) s.uniforms.push_back(var(n.lightPosition, GlslType::Vec3));
  if (!n.lightColourConstant) s.uniforms.push_back(var(n.lightColour, GlslType::Vec3));
  if (!n.ambientConstant && !n.forgetsAmbient) s.uniforms.push_back(var(n.ambient, GlslType::Vec3));
  if (!n.toggle.empty()) s.uniforms.push_back(var(n.toggle, GlslType::Bool));
  if (!n.normalMatrix.empty()) s.uniforms.push_back(var(n.normalMatrix, GlslType::Mat3));
  if (n.litInWorldSpace) s.uniforms.push_back(var("cameraPos", GlslType::Vec3));
  s.outputs.push_back(var(n.output, GlslType::Vec3));
  s.codeConstants = std::move(codeConstants);
  return s;
}

class ProbeTest : public testing::Test {
 protected:
  void SetUp() override {
    rubric_ = *rubric::builtInRubric(rubric::kDefaultRubricId);
    settings_.rubricLight = rubric_.light;
    base_ = scene::defaultScenarios(scene_, rubric_.light, rubric_.lightSpace).front();
  }

  /// Binds a fake student's shader by name, then settles the rest by experiment on the fake.
  Binding settle(const StudentNames& names, const ShaderInterface& shader) {
    Result<Binding> named = bind::bindInterface(shader, rubric_.roles, "student.vert");
    EXPECT_TRUE(named.ok()) << (named.ok() ? "" : named.diagnostics().front().message);
    backend_ = std::make_unique<FakeStudentBackend>(names);
    const run::ProgramBuildOutcome build = run::buildHarnessProgram(*backend_, "", "student.vert", *named);
    runner_ = std::make_unique<HarnessRunner>(*backend_, *build.program, scene_, settings_.lightSpace);
    Result<Binding> settled = settleBinding(*named, shader, *runner_, scene_, base_, settings_, &report_);
    EXPECT_TRUE(settled.ok());
    return *settled;
  }

  rubric::Rubric rubric_;
  scene::HarnessScene scene_ = scene::makeHarnessScene();
  ProbeSettings settings_;
  Scenario base_;
  std::unique_ptr<FakeStudentBackend> backend_;
  std::unique_ptr<HarnessRunner> runner_;
  ProbeReport report_;
};

TEST_F(ProbeTest, TheSkeletonsNamesNeedNoExperiment) {
  const StudentNames names;
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_FALSE(report_.ran);
  EXPECT_EQ(report_.experiments, 0u);
  EXPECT_EQ(backend_->draws, 0u);
  EXPECT_EQ(b.of(Role::LightPosition).evidence, Evidence::Name);
}

TEST_F(ProbeTest, MatricesUnderOtherNamesAreFoundByWhatTheyDo) {
  StudentNames names;
  names.proj = "PM";
  names.view = "VM";
  names.model = "MM";  // all three outside the rubric's lists
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::Projection).name, "PM");
  EXPECT_EQ(b.of(Role::View).name, "VM");
  EXPECT_EQ(b.of(Role::Model).name, "MM");
  EXPECT_EQ(b.of(Role::View).evidence, Evidence::Experiment);
}

TEST_F(ProbeTest, TheLabsPseudocodeNamesAreFound) {
  StudentNames names;  // uniform vec3 posFocus, Ia, If;
  names.lightColour = "If";
  names.ambient = "Ia";
  names.normal = "N";
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::LightColour).name, "If");
  EXPECT_EQ(b.of(Role::AmbientLight).name, "Ia");
}

TEST_F(ProbeTest, LightUniformsWhoseNamesSayNothingAreFound) {
  StudentNames names;
  names.lightPosition = "u1";
  names.lightColour = "u2";
  names.ambient = "u3";
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::LightPosition).name, "u1");
  EXPECT_EQ(b.of(Role::LightColour).name, "u2");
  EXPECT_EQ(b.of(Role::AmbientLight).name, "u3");
  EXPECT_TRUE(b.lightFromUniforms());
}

TEST_F(ProbeTest, AnAmbientLightWrittenInlineIsTheShadersConstant) {
  StudentNames names;
  names.ambientConstant = glm::dvec3(0.2);
  // The code holds other constants too: 1.0 (vec4(vertex, 1.0)), 0.0, and a decoy colour.
  const Binding b = settle(names, interfaceOf(names, {{GlslType::Float, {1.0}, 30, {}},
                                                      {GlslType::Vec3, {0.5, 0.5, 0.5}, 31, {}},
                                                      {GlslType::Float, {0.2}, 42, {}}}));
  EXPECT_TRUE(report_.explained);
  const bind::RoleBinding& ambient = b.of(Role::AmbientLight);
  EXPECT_EQ(ambient.kind, BindingKind::Constant);
  EXPECT_EQ(ambient.constant, (std::vector<double>{0.2, 0.2, 0.2}));
  EXPECT_EQ(ambient.line, 42);
}

TEST_F(ProbeTest, AConstantLightPositionAndColourAreFound) {
  StudentNames names;
  names.lightPositionConstant = glm::dvec3(3.0, 6.0, 6.0);
  names.lightColourConstant = glm::dvec3(0.8);
  const Binding b = settle(names, interfaceOf(names, {{GlslType::Vec4, {3.0, 6.0, 6.0, 1.0}, 20, {}},
                                                      {GlslType::Vec3, {0.8, 0.8, 0.8}, 21, {}},
                                                      {GlslType::Float, {1.0}, 22, {}}}));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::LightPosition).kind, BindingKind::Constant);
  EXPECT_EQ(b.of(Role::LightPosition).constant, (std::vector<double>{3, 6, 6}));
  EXPECT_EQ(b.of(Role::LightColour).constant, (std::vector<double>{0.8, 0.8, 0.8}));
}

TEST_F(ProbeTest, ALightSentInEyeSpaceUnderAnotherNameIsDrivenInEyeSpace) {
  StudentNames names;
  names.lightPosition = "focusSCOx";  // not in the lists: found by what it does
  names.lightGivenIn = LightSpace::Eye;
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::LightPositionEye).name, "focusSCOx");
  EXPECT_EQ(b.of(Role::LightPosition).kind, BindingKind::Absent);
  EXPECT_TRUE(b.lightFromUniforms());
}

TEST_F(ProbeTest, TheSkeletonsLightNameKeepsTheSkeletonsSpace) {
  StudentNames names;  // posFocus used as if in eye space: the skeleton's program sends it in world space
  names.lightGivenIn = LightSpace::Eye;
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_FALSE(report_.ran);
  EXPECT_EQ(b.of(Role::LightPosition).name, "posFocus");
  EXPECT_EQ(b.of(Role::LightPositionEye).kind, BindingKind::Absent);
}

TEST_F(ProbeTest, ARubricThatFixesTheSpaceDoesNotTryTheEyeSpace) {
  settings_.lightMayBeSentInEyeSpace = false;
  StudentNames names;
  names.lightPosition = "lp";
  names.lightGivenIn = LightSpace::Eye;
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_FALSE(report_.explained);
  EXPECT_EQ(b.of(Role::LightPositionEye).kind, BindingKind::Absent);
}

TEST_F(ProbeTest, AModelViewUniformIsFound) {
  StudentNames names;
  names.modelView = "VTG";
  names.lightGivenIn = LightSpace::Eye;
  names.lightPosition = "lightEye";
  const Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::ModelView).name, "VTG");
  EXPECT_EQ(b.of(Role::LightPositionEye).name, "lightEye");
}

TEST_F(ProbeTest, ANormalMatrixUniformIsSentInEyeSpaceToAShaderThatLightsInEyeSpace) {
  StudentNames names;
  names.normalMatrix = "NormalMatrix";
  Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.normalMatrixSpace, bind::NormalMatrixSpace::Eye);
  EXPECT_EQ(b.of(Role::NormalMatrix).evidence, Evidence::Name);
  bind::addBindingNotes(b, "student.vert", {});
  for (const Diagnostic& d : b.notes) EXPECT_THAT(d.message, testing::Not(HasSubstr("world space")));
}

TEST_F(ProbeTest, ANormalMatrixUniformIsSentInWorldSpaceToAShaderThatLightsInWorldSpace) {
  StudentNames names;
  names.normalMatrix = "normalMatrix";
  names.litInWorldSpace = true;  // its program sends inverse(transpose(mat3(TG))): right for its lighting
  Binding b = settle(names, interfaceOf(names));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.normalMatrixSpace, bind::NormalMatrixSpace::World);
  bind::addBindingNotes(b, "student.vert", {});
  std::string notes;
  for (const Diagnostic& d : b.notes) notes += d.message + "\n";
  EXPECT_THAT(notes, HasSubstr("'normalMatrix' was driven with the world-space normal matrix, "
                               "inverse(transpose(mat3(TG)))"));
}

TEST_F(ProbeTest, TheNormalMatrixSpaceIsAskedOnceTheOtherRolesAreSettled) {
  // The view under a name no list has: it is open (0 in the GL) until the probe finds it, and only then is it
  // asked which space the normal matrix is in.
  StudentNames eyeLit;
  eyeLit.view = "VM";
  eyeLit.normalMatrix = "NormalMatrix";
  Binding eye = settle(eyeLit, interfaceOf(eyeLit));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(eye.of(Role::View).name, "VM");
  EXPECT_EQ(eye.normalMatrixSpace, bind::NormalMatrixSpace::Eye);

  StudentNames worldLit = eyeLit;
  worldLit.litInWorldSpace = true;
  Binding world = settle(worldLit, interfaceOf(worldLit));
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(world.normalMatrixSpace, bind::NormalMatrixSpace::World);
}

TEST_F(ProbeTest, AShaderThatBringsTheNormalMatrixToEyeSpaceItselfGetsTheLabsNormalMatrix) {
  // N = mat3(view) * NormalMatrix * normal would be right with a world-space NormalMatrix, but the shader reads
  // view in its lighting: it is graded with the lab's NormalMatrix, and the fault shows.
  StudentNames names;
  names.normalMatrix = "NormalMatrix";
  names.viewAppliedToTheNormalMatrix = true;
  Binding b = settle(names, interfaceOf(names));
  EXPECT_EQ(b.normalMatrixSpace, bind::NormalMatrixSpace::Eye);
  EXPECT_FALSE(report_.explained);
}

TEST_F(ProbeTest, AWrongShaderIsNotMadeRightByRenaming) {
  StudentNames names;
  names.ambient = "q";
  names.forgetsAmbient = true;  // no ambient term, and a uniform nobody reads
  ShaderInterface shader = interfaceOf(names);
  shader.uniforms.push_back(var("q", GlslType::Vec3));
  const Binding b = settle(names, shader);
  EXPECT_TRUE(report_.ran);
  EXPECT_FALSE(report_.explained);
  EXPECT_EQ(b.of(Role::AmbientLight).kind, BindingKind::Absent);  // graded with the rubric's ambient: the fault shows
}

TEST_F(ProbeTest, AnUnknownOutputIsFoundAmongTheOutputs) {
  StudentNames names;
  names.output = "vertexColour";
  ShaderInterface shader = interfaceOf(names);
  shader.outputs.insert(shader.outputs.begin(), var("debugValue", GlslType::Vec3));
  const Binding b = settle(names, shader);
  EXPECT_TRUE(report_.explained);
  EXPECT_EQ(b.of(Role::OutputColour).name, "vertexColour");
}

TEST_F(ProbeTest, AToggleWhoseOtherValueIsWrongIsGradedInTheRightOneAndSaid) {
  StudentNames names;
  names.toggle = "night";  // night = true turns the colour black
  Binding b = settle(names, interfaceOf(names));
  Result<Diagnostics> notes = settleToggles(b, *runner_, scene_, base_, {base_}, settings_, "student.vert");
  ASSERT_TRUE(notes.ok());
  ASSERT_EQ(notes->size(), 1u);
  EXPECT_EQ(notes->front().severity, Severity::Warning);
  EXPECT_THAT(notes->front().message, HasSubstr("uniform 'night' changes what your shader computes: with night = false "
                                                "it matches the reference and was graded so; with night = true it does not"));
  ASSERT_EQ(b.extraUniforms.size(), 1u);
  EXPECT_EQ(b.extraUniforms.front().value, std::vector<double>{0.0});
  // A rubric scenario that sets it says what it must do: no note.
  Scenario set = base_;
  set.uniforms.push_back({"night", {1.0}});
  Result<Diagnostics> none = settleToggles(b, *runner_, scene_, base_, {base_, set}, settings_, "student.vert");
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->empty());
}

TEST_F(ProbeTest, AToggleIsGradedInTheValueThatComputesTheLabsLighting) {
  StudentNames names;
  names.toggle = "phong";  // phong = false (GL's default) gives black: the program sets it to true
  names.toggleBlackWhen = false;
  Binding b = settle(names, interfaceOf(names));
  Result<Diagnostics> notes = settleToggles(b, *runner_, scene_, base_, {base_}, settings_, "student.vert");
  ASSERT_TRUE(notes.ok());
  ASSERT_EQ(notes->size(), 1u);
  EXPECT_THAT(notes->front().message, HasSubstr("it was graded with phong = true, the value with which it computes "
                                                "the lab's lighting"));
  ASSERT_EQ(b.extraUniforms.size(), 1u);
  EXPECT_EQ(b.extraUniforms.front().value, std::vector<double>{1.0});
}

TEST_F(ProbeTest, AToggleTheRubricGivesAValueKeepsIt) {
  StudentNames names;
  names.toggle = "phong";
  names.toggleBlackWhen = false;
  Binding b = settle(names, interfaceOf(names));
  ASSERT_EQ(b.extraUniforms.size(), 1u);
  b.extraUniforms.front().value = {0.0};  // [interface.uniforms] phong = false
  Result<Diagnostics> notes = settleToggles(b, *runner_, scene_, base_, {base_}, settings_, "student.vert");
  ASSERT_TRUE(notes.ok());
  ASSERT_EQ(notes->size(), 1u);
  EXPECT_THAT(notes->front().message, HasSubstr("it was graded with phong = false, the value the rubric gives it"));
  EXPECT_EQ(b.extraUniforms.front().value, std::vector<double>{0.0});
}

}  // namespace
}  // namespace grader::probe
