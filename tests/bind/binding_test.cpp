#include "grader/bind/binding.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grader/rubric/load.h"

namespace grader::bind {
namespace {

using rubric::Role;
using testing::HasSubstr;

InterfaceVariable var(std::string name, GlslType type, int line, bool live = true) {
  return {std::move(name), type, glslTypeName(type), line, live, {}};
}

/// The interface of the lab's skeleton, as the validate stage reflects it.
ShaderInterface labInterface() {
  ShaderInterface s;
  s.inputs = {var("vertex", GlslType::Vec3, 3),  var("normal", GlslType::Vec3, 4),
              var("matamb", GlslType::Vec3, 6),  var("matdiff", GlslType::Vec3, 7),
              var("matspec", GlslType::Vec3, 8), var("matshin", GlslType::Float, 9)};
  s.uniforms = {var("proj", GlslType::Mat4, 11),     var("view", GlslType::Mat4, 12),
                var("TG", GlslType::Mat4, 13),       var("posFocus", GlslType::Vec3, 15),
                var("colFocus", GlslType::Vec3, 16), var("llumAmbient", GlslType::Vec3, 17)};
  s.outputs = {var("fcolor", GlslType::Vec3, 19)};
  return s;
}

std::vector<rubric::RoleSpec> labRoles() { return rubric::builtInRubric("lab-3.1-phong")->roles; }

TEST(Binding, BindsTheLabSkeleton) {
  Result<Binding> b = bindInterface(labInterface(), labRoles(), "a.vert");
  ASSERT_TRUE(b.ok()) << formatDiagnostic(b.diagnostics().front());
  EXPECT_EQ(b->of(Role::Normal).name, "normal");
  EXPECT_EQ(b->of(Role::Normal).kind, BindingKind::Attribute);
  EXPECT_EQ(b->of(Role::Model).kind, BindingKind::Uniform);
  EXPECT_EQ(b->of(Role::OutputColour).kind, BindingKind::Output);
  EXPECT_TRUE(b->extraUniforms.empty());
  EXPECT_TRUE(b->notes.empty());
  EXPECT_FALSE(b->lightConstants().position);
}

TEST(Binding, AcceptsAliasesVec4LightAndCapitalisedMatrices) {
  ShaderInterface s = labInterface();
  s.inputs[1].name = "N";
  s.uniforms[0].name = "Proj";
  s.uniforms[3] = var("posFocus", GlslType::Vec4, 15);
  s.uniforms[4].name = "colorFocus";
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok()) << formatDiagnostic(b.diagnostics().front());
  EXPECT_EQ(b->of(Role::Normal).name, "N");
  EXPECT_EQ(b->of(Role::Projection).name, "Proj");
  EXPECT_EQ(b->of(Role::LightPosition).type, GlslType::Vec4);
  EXPECT_EQ(b->of(Role::LightColour).name, "colorFocus");
}

TEST(Binding, MatchesNamesIgnoringCaseWhenNoExactNameExists) {
  ShaderInterface s = labInterface();
  s.uniforms[2].name = "tg";
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->of(Role::Model).name, "tg");
}

TEST(Binding, ReadsLightConstantsFromTheShader) {
  ShaderInterface s = labInterface();
  s.uniforms.resize(3);  // proj, view, TG only
  s.constants = {{"colFocus", GlslType::Vec3, {0.8, 0.8, 0.8}, 16, false, {}},
                 {"llumAmbient", GlslType::Vec3, {0.2, 0.2, 0.2}, 17, false, {}},
                 {"posFocus", GlslType::Vec3, {1, 0, 1}, 18, true, {}}};
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok()) << formatDiagnostic(b.diagnostics().front());
  EXPECT_EQ(b->of(Role::AmbientLight).kind, BindingKind::Constant);
  EXPECT_EQ(b->of(Role::AmbientLight).evidence, Evidence::Name);
  const model::LightConstants c = b->lightConstants();
  ASSERT_TRUE(c.position && c.colour && c.ambient);
  EXPECT_EQ(*c.position, glm::dvec3(1, 0, 1));
  EXPECT_EQ(*c.ambient, glm::dvec3(0.2));
  EXPECT_FALSE(b->lightFromUniforms());
  addBindingNotes(*b, "a.vert", {});
  ASSERT_EQ(b->notes.size(), 3u);  // in role order: position, colour, ambient
  EXPECT_EQ(b->notes[1].message,
            "the light colour is 'colFocus' = vec3(0.8) in your shader, not a uniform the program sets: the harness "
            "cannot change it, so the scenarios that change the light's colour were graded with your value");
  EXPECT_EQ(b->notes[1].where.line, 16);
}

TEST(Binding, ANameOutsideTheListsIsLeftOpenForTheExperiment) {
  ShaderInterface s = labInterface();
  s.inputs[1].name = "nor";        // the normal
  s.uniforms[0].name = "PM";       // proj
  s.uniforms[5].name = "amb_light";  // llumAmbient
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok()) << formatDiagnostic(b.diagnostics().front());
  EXPECT_EQ(b->of(Role::Normal).kind, BindingKind::Absent);
  EXPECT_THAT(b->open.inputs, testing::ElementsAre("nor"));
  EXPECT_THAT(b->open.uniforms, testing::UnorderedElementsAre("PM", "amb_light"));
  EXPECT_THAT(b->open.roles, testing::IsSupersetOf({Role::Normal, Role::Projection, Role::AmbientLight}));
  EXPECT_TRUE(b->open.outputs.empty());  // fcolor is named
}

TEST(Binding, TheShadersConstantsAreCandidatesForTheLightRoles) {
  ShaderInterface s = labInterface();
  s.uniforms.resize(5);  // no llumAmbient: the shader writes vec3(0.2) * matamb
  s.codeConstants = {{GlslType::Vec3, {0.2, 0.2, 0.2}, 40, {}}, {GlslType::Float, {1.0}, 41, {}}};
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok()) << formatDiagnostic(b.diagnostics().front());
  EXPECT_THAT(b->open.roles, testing::Contains(Role::AmbientLight));
  ASSERT_EQ(b->constants.size(), 2u);
  EXPECT_EQ(b->constants[0].line, 40);
  bindConstant(*b, Role::AmbientLight, b->constants[0], Evidence::Experiment);
  EXPECT_EQ(*b->lightConstants().ambient, glm::dvec3(0.2));
  EXPECT_THAT(b->open.roles, testing::Not(testing::Contains(Role::AmbientLight)));
}

TEST(Binding, ANormalNothingCanPlayIsAnErrorSayingWhatTheShaderHas) {
  ShaderInterface s = labInterface();
  s.inputs.erase(s.inputs.begin() + 1);  // no normal at all
  Result<Binding> b = bindInterface(s, labRoles(), "shaders/basicLlumShader.vert");
  ASSERT_FALSE(b.ok());
  ASSERT_EQ(b.diagnostics().size(), 1u);
  EXPECT_EQ(b.diagnostics()[0].message,
            "your shader reads no vertex normal: the harness looks for a second `in vec3` (or vec4) besides the "
            "position, and the shader's inputs are: in vec3 vertex, in vec3 matamb, in vec3 matdiff, in vec3 matspec, "
            "in float matshin");
  EXPECT_EQ(b.diagnostics()[0].where.file, "shaders/basicLlumShader.vert");
  // The hint sends the student to code that works with their own program: nothing to declare that the C++
  // would not set.
  EXPECT_THAT(b.diagnostics()[0].hint, HasSubstr("N = normalize(NormalMatrix * normal)"));
}

TEST(Binding, ANormalDeclaredButNeverReadIsAnError) {
  ShaderInterface s = labInterface();
  s.inputs[1].live = false;
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.diagnostics()[0].message,
            "your shader declares the vertex normal 'normal' but never reads it: lighting needs the normal at every "
            "vertex");
  EXPECT_EQ(b.diagnostics()[0].where.line, 4);
}

TEST(Binding, NoOutputColourIsAnErrorSayingWhatTheShaderHas) {
  ShaderInterface s = labInterface();
  s.outputs = {var("brightness", GlslType::Float, 19)};
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.diagnostics()[0].message,
            "your shader writes no output colour: the harness looks for an `out vec3` (or vec4) that main() sets, and "
            "the shader's outputs are: out float brightness");
}

TEST(Binding, AnOutputUnderAnotherNameIsACandidate) {
  ShaderInterface s = labInterface();
  s.outputs = {var("vColor", GlslType::Vec4, 19), var("unused", GlslType::Vec3, 20, false)};
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_THAT(b->open.outputs, testing::ElementsAre("vColor"));
}

TEST(Binding, AMissingMaterialIsNoInterfaceError) {
  ShaderInterface s = labInterface();
  s.inputs.resize(4);  // no matspec, matshin
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->of(Role::MaterialSpecular).kind, BindingKind::Absent);
}

TEST(Binding, ANamedVariableOfAWrongTypeIsSaidAndLeftOpen) {
  ShaderInterface s = labInterface();
  s.uniforms[3] = var("posFocus", GlslType::Float, 15);
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->of(Role::LightPosition).kind, BindingKind::Absent);
  ASSERT_FALSE(b->notes.empty());
  EXPECT_EQ(b->notes[0].message,
            "'posFocus' is a float, so the harness cannot give it the light position (a vec3 or vec4)");
  EXPECT_EQ(b->notes[0].where.line, 15);
  EXPECT_THAT(b->open.uniforms, testing::Contains("posFocus"));
}

TEST(Binding, AFloatLightColourIsAGreyLight) {
  ShaderInterface s = labInterface();
  s.uniforms[5] = var("llumAmbient", GlslType::Float, 17);  // uniform float llumAmbient; the program sends 0.2
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->of(Role::AmbientLight).kind, BindingKind::Uniform);
  EXPECT_TRUE(b->lightConstants().greyAmbient);
  EXPECT_FALSE(b->lightConstants().greyColour);
  addBindingNotes(*b, "a.vert", {});
  ASSERT_FALSE(b->notes.empty());
  EXPECT_THAT(b->notes.back().message, HasSubstr("'llumAmbient' (the ambient light colour) is one float, a grey light"));
  EXPECT_EQ(b->notes.back().where.line, 17);
}

TEST(Binding, AUniformArrayIsBoundByItsNameThroughItsFirstElement) {
  ShaderInterface s = labInterface();
  s.uniforms[3] = {"posFocus[0]", GlslType::Vec3, "vec3[1]", 15, true, {}};
  s.uniforms[4] = {"colFocus[0]", GlslType::Vec3, "vec3[1]", 16, true, {}};
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->of(Role::LightPosition).name, "posFocus[0]");
  EXPECT_EQ(b->of(Role::LightPosition).evidence, Evidence::Name);
  EXPECT_EQ(b->of(Role::LightColour).name, "colFocus[0]");
  EXPECT_GT(nameHint(Role::LightPosition, "lightPos[0]"), 0.9);
}

TEST(Binding, AnExperimentAgainstWhatANamePlainlySaysIsGradedWithAWarning) {
  ShaderInterface s = labInterface();
  s.uniforms[4].name = "lightIntensity";    // used as the ambient light
  s.uniforms[5].name = "ambientIntensity";  // used as the light colour
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  bindVariable(*b, s, Role::AmbientLight, "lightIntensity", Evidence::Experiment);
  bindVariable(*b, s, Role::LightColour, "ambientIntensity", Evidence::Experiment);
  addBindingNotes(*b, "a.vert", {});
  std::vector<std::string> warnings;
  for (const Diagnostic& d : b->notes)
    if (d.severity == Severity::Warning) warnings.push_back(d.message);
  EXPECT_THAT(warnings, testing::Contains(HasSubstr("'lightIntensity' is used as the ambient light colour")));
  EXPECT_THAT(warnings, testing::Contains(HasSubstr("its name says the light colour")));
  EXPECT_THAT(warnings, testing::Contains(HasSubstr("'ambientIntensity' is used as the light colour")));

  // Names that agree with the experiment, or say nothing, warn of nothing.
  ShaderInterface agreeing = labInterface();
  agreeing.uniforms[4].name = "lightIntensity";
  agreeing.uniforms[5].name = "u2";
  Result<Binding> fine = bindInterface(agreeing, labRoles(), "a.vert");
  ASSERT_TRUE(fine.ok());
  bindVariable(*fine, agreeing, Role::LightColour, "lightIntensity", Evidence::Experiment);
  bindVariable(*fine, agreeing, Role::AmbientLight, "u2", Evidence::Experiment);
  addBindingNotes(*fine, "a.vert", {});
  for (const Diagnostic& d : fine->notes) EXPECT_NE(d.severity, Severity::Warning) << d.message;
}

TEST(Binding, ExtraUniformsAndUnusedRolesAreReported) {
  ShaderInterface s = labInterface();
  s.uniforms.push_back(var("stripes", GlslType::Int, 20));
  s.uniforms[4].live = false;  // colFocus declared, never used
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b->extraUniforms.size(), 1u);
  EXPECT_EQ(b->extraUniforms[0].name, "stripes");
  EXPECT_TRUE(b->open.uniforms.empty());  // a toggle is not a role
  addBindingNotes(*b, "a.vert", {});
  std::vector<std::string> messages;
  for (const Diagnostic& d : b->notes) messages.push_back(d.message);
  EXPECT_THAT(messages, testing::Contains("'colFocus' (the light colour) is declared but never used"));
  EXPECT_THAT(messages,
              testing::Contains("uniform 'stripes' is no role of the lab's interface: the harness sets it to 0"));
}

TEST(NameHint, KnowsTheWordsOfThisCourseAndOthers) {
  EXPECT_GT(nameHint(Role::LightPosition, "lightPos"), 0.7);
  EXPECT_GT(nameHint(Role::LightPosition, "posicioFocusLlum"), 0.7);
  EXPECT_GT(nameHint(Role::LightPositionEye, "posFocusSCO"), 0.7);
  EXPECT_EQ(nameHint(Role::LightPosition, "posFocusSCO"), 0.3);  // a light, but the name says eye space
  EXPECT_GT(nameHint(Role::AmbientLight, "Ia"), 0.7);
  EXPECT_EQ(nameHint(Role::AmbientLight, "matamb"), 0.0);
  EXPECT_GT(nameHint(Role::Projection, "PM"), 0.7);
  EXPECT_GT(nameHint(Role::NormalMatrix, "normalMatrix"), 0.7);
  EXPECT_EQ(nameHint(Role::View, "viewPos"), 0.0);
}

TEST(Binding, BindsAnotherCoursesNamesWithMaterialsAsUniformsAndTheCamera) {
  ShaderInterface s;
  s.inputs = {var("aPos", GlslType::Vec3, 2), var("aNormal", GlslType::Vec3, 3)};
  s.uniforms = {var("model", GlslType::Mat4, 5),          var("view", GlslType::Mat4, 6),
                var("projection", GlslType::Mat4, 7),     var("lightPos", GlslType::Vec3, 8),
                var("lightColor", GlslType::Vec3, 9),     var("ambientLight", GlslType::Vec3, 10),
                var("viewPos", GlslType::Vec3, 11),       var("materialAmbient", GlslType::Vec3, 12),
                var("materialDiffuse", GlslType::Vec3, 13)};
  s.outputs = {var("LightingColor", GlslType::Vec3, 4)};
  Result<rubric::Rubric> generic =
      rubric::loadRubricFile(std::string(GRADER_SOURCE_DIR) + "/rubrics/generic-world-space.toml");
  ASSERT_TRUE(generic.ok()) << formatDiagnostic(generic.diagnostics().front());
  Result<Binding> b = bindInterface(s, generic->roles, "gouraud.vs");
  ASSERT_TRUE(b.ok()) << formatDiagnostic(b.diagnostics().front());
  EXPECT_EQ(b->of(Role::MaterialDiffuse).kind, BindingKind::Uniform);
  EXPECT_EQ(b->of(Role::CameraPosition).name, "viewPos");
  EXPECT_EQ(b->of(Role::MaterialSpecular).kind, BindingKind::Absent);  // optional there
  EXPECT_TRUE(b->extraUniforms.empty());
}

TEST(Binding, ALabRubricNeedsNoCameraPosition) {
  Result<Binding> b = bindInterface(labInterface(), labRoles(), "a.vert");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->of(Role::CameraPosition).kind, BindingKind::Absent);
}

TEST(Binding, ExtraUniformsTakeTheRubricsValues) {
  ShaderInterface s = labInterface();
  s.uniforms.push_back(var("stripes", GlslType::Int, 20));
  s.uniforms.push_back(var("tint", GlslType::Vec3, 21));
  Result<Binding> b = bindInterface(s, labRoles(), "a.vert", {{"stripes", {4}}, {"tint", {1, 0, 0}}});
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b->extraUniforms.size(), 2u);
  EXPECT_EQ(b->extraUniforms[0].value, std::vector<double>{4});
  addBindingNotes(*b, "a.vert", {});
  EXPECT_TRUE(b->notes.empty());  // no "set to 0" note: the rubric says what they are
  Result<Binding> wrong = bindInterface(s, labRoles(), "a.vert", {{"tint", {1, 0}}});
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.diagnostics()[0].message, "uniform 'tint' is a vec3, but the rubric gives it 2 number(s)");
}

}  // namespace
}  // namespace grader::bind
