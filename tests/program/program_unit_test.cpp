// The program path without Qt or a sandbox: the rubric's [program] section, the build log parser, and the
// judge on made-up observations (what the GL spy would log).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "grader/program/compile/build.h"
#include "grader/program/judge/judge.h"
#include "grader/rubric/load.h"

namespace grader::program {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kRubricPath = std::string(GRADER_SOURCE_DIR) + "/rubrics/lab-3.1-program.toml";

rubric::Rubric programRubric() {
  Result<rubric::Rubric> r = rubric::loadRubricFile(kRubricPath);
  EXPECT_TRUE(r) << (r ? "" : formatDiagnostic(r.diagnostics().front()));
  return r ? *r : rubric::Rubric{};
}

std::string withProgram(const std::string& program) {
  std::ifstream in(kRubricPath);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  return text.substr(0, text.find("\n[program]") + 1) + program;
}

TEST(ProgramSection, TheShippedRubricReads) {
  const rubric::Rubric r = programRubric();
  ASSERT_TRUE(r.program);
  EXPECT_EQ(r.program->criteria.size(), 7u);
  EXPECT_EQ(r.program->total, 10.0);
  EXPECT_TRUE(fs::is_directory(r.program->skeleton / "Model"));
  EXPECT_EQ(r.program->cameraKeys, std::vector<std::string>{"Left"});
}

TEST(ProgramSection, BadValuesAreNamedWithTheirLine) {
  const Result<rubric::Rubric> r = rubric::parseRubric(
      withProgram("[program]\nskeleton = \"no/such/folder\"\ntotal = 1\nlight_minus_x_key = \"Ctrl\"\ncolour = 1\n"
                  "[[program.criteria]]\nid = \"x\"\ncheck = \"teleports\"\npoints = 2\n"),
      "/tmp/r.toml");
  ASSERT_FALSE(r);
  std::vector<std::string> messages;
  for (const Diagnostic& d : r.diagnostics()) messages.push_back(formatDiagnostic(d));
  EXPECT_THAT(messages, testing::Contains(HasSubstr("'program.skeleton' names /tmp/no/such/folder, which is not a folder")));
  EXPECT_THAT(messages, testing::Contains(HasSubstr("'program.light_minus_x_key' is \"Ctrl\"")));
  EXPECT_THAT(messages, testing::Contains(HasSubstr("unknown key 'program.colour'")));
  EXPECT_THAT(messages, testing::Contains(HasSubstr("program criterion 'x' has check \"teleports\"")));
}

TEST(ProgramSection, PointsMustAddUp) {
  const Result<rubric::Rubric> r = rubric::parseRubric(
      withProgram("[program]\nskeleton = \"" + std::string(GRADER_SOURCE_DIR) + "/rubrics/skeletons/lab-3.1\"\ntotal = 3\n"
                  "[[program.criteria]]\nid = \"b\"\ncheck = \"builds\"\npoints = 2\n"),
      "/tmp/r.toml");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.diagnostics().front().message, HasSubstr("add up to 2, but program.total is 3"));
}

TEST(Material, BluePlasticAndItsClassicMistakes) {
  const rubric::MaterialSpec spec;
  EXPECT_EQ(materialProblem(spec, {0, 0, 0.2}, {0, 0, 0.8}, {1, 1, 1}, 100), "");
  EXPECT_EQ(materialProblem(spec, {0.1, 0.1, 0.1}, {0.1, 0.1, 0.7}, {0.8, 0.8, 0.8}, 50), "") << "a grey ambient is fine";
  EXPECT_THAT(materialProblem(spec, {0, 0, 0.2}, {0, 0, 0.8}, {0, 0, 0}, 100), HasSubstr("specular is 0: plastic has a white specular highlight"));
  EXPECT_THAT(materialProblem(spec, {0, 0, 0.2}, {0, 0, 0.8}, {0, 0, 1}, 100), HasSubstr("is tinted: plastic's highlight is white"));
  EXPECT_THAT(materialProblem(spec, {0.2, 0, 0.2}, {0, 0, 0.8}, {1, 1, 1}, 100), HasSubstr("(it is purple, the skeleton's)"));
  EXPECT_THAT(materialProblem(spec, {0, 0, 0.2}, {0.8, 0, 0.8}, {1, 1, 1}, 100), HasSubstr("is not blue"));
  EXPECT_THAT(materialProblem(spec, {0, 0, 0.2}, {0, 0, 0.8}, {1, 1, 1}, 0), HasSubstr("shininess is 0"));
}

/// A made-up run: the light uniform in each phase, the view matrix translated by `viewX` after the camera key.
ProgramObservation observation(const std::vector<glm::dvec3>& lights, double cameraAngle = 0.3) {
  ProgramObservation o;
  o.events.done = true;
  LoadedProgram p;
  p.id = 3;
  p.vertexSource = "#version 330 core\nuniform vec3 posFocus;\nvoid main() {}\n";
  o.programs.push_back(p);
  const char* marks[] = {"grab:initial", "grab:after-minus-x", "grab:after-plus-x", "grab:after-camera"};
  for (int i = 0; i < 4; ++i) {
    DrawObservation d;
    d.program = 3;
    d.vertices = 12;
    const glm::dvec3 l = lights[static_cast<std::size_t>(i)];
    d.uniforms.push_back({"posFocus", "vec3", true, {l.x, l.y, l.z}});
    d.uniforms.push_back({"colFocus", "vec3", true, {0.8, 0.8, 0.8}});
    const double a = i == 3 ? cameraAngle : 0.0;
    // A rotation about Y by a, then a translation to z = -6: column-major.
    d.uniforms.push_back({"view", "mat4", true, {std::cos(a), 0, std::sin(a), 0, 0, 1, 0, 0, -std::sin(a), 0, std::cos(a), 0, 0, 0, -6, 1}});
    d.attributes.push_back({"vertex", true, true, false, {{-2, -1, 2}, {2, -1, 2}, {-2, -1, -2}, {2, -1, -2}}, {3, 3, 3, 3}});
    d.attributes.push_back({"matamb", true, true, false, {{0, 0, 0.2}}, {12}});
    d.attributes.push_back({"matdiff", true, true, false, {{0, 0, 0.8}}, {12}});
    d.attributes.push_back({"matspec", true, true, false, {{1, 1, 1}}, {12}});
    d.attributes.push_back({"matshin", true, true, false, {{100}}, {12}});
    o.phases.push_back({marks[i], {d}});
  }
  return o;
}

std::map<std::string, score::CriterionResult> judge(const ProgramObservation& o, LightConvention convention) {
  const rubric::Rubric r = programRubric();
  JudgeContext context{r, {"#version 330 core\r\nuniform vec3 posFocus;\r\nvoid main() {}\r\n"}, {}, std::nullopt, LightConvention::Unknown};
  Diagnostics notes;
  std::map<std::string, score::CriterionResult> out;
  for (score::CriterionResult& c : judgeProgram(o, context, convention, notes)) out[c.id] = c;
  return out;
}

TEST(Judge, ACorrectProgramPassesEverything) {
  const auto r = judge(observation({{1, 0, 1}, {0.5, 0, 1}, {1.5, 0, 1}, {1.5, 0, 1}}), LightConvention::World);
  for (const auto& [id, c] : r) EXPECT_TRUE(c.passed) << id << ": " << c.explanation;
}

TEST(Judge, SwappedKeysAreNamed) {
  const auto r = judge(observation({{1, 0, 1}, {1.5, 0, 1}, {0.5, 0, 1}, {0.5, 0, 1}}), LightConvention::World);
  EXPECT_FALSE(r.at("keys-k-l").passed);
  EXPECT_THAT(r.at("keys-k-l").explanation, HasSubstr("K and L are swapped"));
}

TEST(Judge, AnEyeSpaceLightComputedOnceMovesWithTheCamera) {
  // posFocus = view * (1, 0, 1) with the first camera, never recomputed.
  const glm::dvec3 sco(1, 0, -5);
  const auto r = judge(observation({sco, sco - glm::dvec3(0.5, 0, 0), sco + glm::dvec3(0.5, 0, 0), sco + glm::dvec3(0.5, 0, 0)}),
                       LightConvention::Eye);
  EXPECT_TRUE(r.at("light-101").passed) << r.at("light-101").explanation;
  EXPECT_TRUE(r.at("keys-k-l").passed) << r.at("keys-k-l").explanation;
  EXPECT_FALSE(r.at("scene-light-program").passed);
  EXPECT_THAT(r.at("scene-light-program").explanation, HasSubstr("when the camera moved the light moved with it"));
}

TEST(Judge, WhenUnsureEitherReadingPasses) {
  const glm::dvec3 sco(1, 0, -5);
  const auto r = judge(observation({sco, sco, sco, sco}), LightConvention::Unknown);
  EXPECT_TRUE(r.at("light-101").passed) << "read as eye space, it is at (1, 0, 1)";
}

TEST(Judge, AConstantLightIsNoUniform) {
  ProgramObservation o = observation({{1, 0, 1}, {1, 0, 1}, {1, 0, 1}, {1, 0, 1}});
  for (Phase& p : o.phases)
    for (DrawObservation& d : p.draws) d.uniforms.erase(d.uniforms.begin());
  const auto r = judge(o, LightConvention::World);
  EXPECT_FALSE(r.at("light-uniforms-set").passed);
  EXPECT_THAT(r.at("light-uniforms-set").explanation, HasSubstr("posFocus is not a uniform of the shader the program loaded"));
}

TEST(BuildLog, ErrorsInTheStudentsTerms) {
  BuildTree tree;
  tree.insideProjectDir = "/work/src/n1/Lab3";
  tree.displayPrefixes = {{"/work/src/n1/Lab3/", "Lab3/"}, {"/work/src/n1/", ""}};
  tree.courseFiles = {"Model"};
  const std::string log =
      "g++ -c ...\n"
      "MyGLWidget.cpp: In member function 'void MyGLWidget::paintGL()':\n"
      "MyGLWidget.cpp:42:3: error: 'espec' was not declared in this scope\n"
      "MyGLWidget.cpp:40:7: warning: unused variable 'x'\n"
      "/work/src/n1/Lab3/Model/model.h:12:1: error: expected ';' after class definition\n"
      "/usr/bin/ld: MyGLWidget.o: in function `f': undefined reference to `MyGLWidget::creaBuffers()'\n"
      "make: *** No rule to make target 'Extra.cpp', needed by 'Extra.o'.  Stop.\n";
  const Diagnostics d = parseBuildLog(log, tree);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(formatDiagnostic(d[0]).substr(0, 66), "MyGLWidget.cpp:42:3: error: 'espec' was not declared in this scope");
  EXPECT_EQ(d[1].where.file, "Lab3/Model/model.h");
  EXPECT_THAT(d[1].hint, HasSubstr("course file"));
  EXPECT_THAT(d[2].message, HasSubstr("undefined reference to `MyGLWidget::creaBuffers()'"));
  EXPECT_THAT(d[3].message, HasSubstr("No rule to make target 'Extra.cpp'"));
}

}  // namespace
}  // namespace grader::program
