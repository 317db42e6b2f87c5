#include "grader/score/score.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace grader::score {
namespace {

using rubric::Criterion;
using rubric::CriterionCheck;
using testing::HasSubstr;

/// A scene of one two-vertex object, four scenarios (two of them "lambert", one camera-invariant to
/// scenario 2), and student outputs the test sets per scenario.
class ScoreTest : public testing::Test {
 protected:
  ScoreTest() {
    scene::HarnessObject object;
    object.name = "ellipsoid";
    object.mesh.positions = {{0, 0, 0}, {1, 0, 0}};
    object.mesh.normals = {{0, 1, 0}, {0, 1, 0}};
    scene.objects.push_back(object);
    for (const char* id : {"base", "light-left", "lambert-base", "lambert-camera"}) {
      Scenario s;
      s.id = id;
      s.description = std::string("the ") + id + " scenario";
      s.tags = {std::string(id).rfind("lambert", 0) == 0 ? "lambert" : "other"};
      scenarios.push_back(s);
    }
    scenarios[3].cameraInvariantTo = 2;
    student.assign(4, VertexOutputs{{{0.5, 0.5, 0.5}, {0.2, 0.2, 0.2}}, {{0, 0, 0, 1}, {1, 0, 0, 1}}});
  }

  /// Compares the student's outputs against `expected` (same for every scenario) and scores `criteria`.
  Score scoreAgainst(const VertexOutputs& expected, std::vector<Criterion> criteria) {
    comparisons.clear();
    for (const VertexOutputs& s : student) comparisons.push_back(compare::compareOutputs(s, expected, {}));
    rubric::Rubric r;
    r.criteria = std::move(criteria);
    return scoreRun(r, scene, {scenarios, student, comparisons});
  }

  static Criterion colour(double points, rubric::Credit credit, std::vector<std::string> tags = {"*"}) {
    Criterion c;
    c.id = "colour";
    c.title = "Colour";
    c.check = CriterionCheck::Colour;
    c.points = points;
    c.credit = credit;
    c.scenarioTags = std::move(tags);
    return c;
  }

  scene::HarnessScene scene;
  std::vector<Scenario> scenarios;
  std::vector<VertexOutputs> student;
  std::vector<compare::ScenarioComparison> comparisons;
  const VertexOutputs reference_{{{0.5, 0.5, 0.5}, {0.2, 0.2, 0.2}}, {{0, 0, 0, 1}, {1, 0, 0, 1}}};
};

TEST_F(ScoreTest, AMatchingShaderGetsEveryPoint) {
  const Score s = scoreAgainst(reference_, {colour(3, rubric::Credit::AllOrNothing)});
  EXPECT_EQ(s.points, 3.0);
  EXPECT_TRUE(s.passedAll());
  EXPECT_EQ(s.criteria[0].scenariosChecked, 4u);
  EXPECT_FALSE(s.criteria[0].worst);
}

TEST_F(ScoreTest, ProportionalCreditRoundsDownToAQuarter) {
  student[1].colour[1] = glm::dvec3(0.9);  // light-left fails: 3 of 4 match
  const Score s = scoreAgainst(reference_, {colour(3, rubric::Credit::Proportional)});
  EXPECT_EQ(s.criteria[0].points, 2.25);
  EXPECT_FALSE(s.criteria[0].passed);
  ASSERT_TRUE(s.criteria[0].worst);
  EXPECT_EQ(s.criteria[0].worst->scenarioId, "light-left");
  EXPECT_EQ(s.criteria[0].worst->object, "ellipsoid");
  EXPECT_NEAR(s.criteria[0].worst->error, 0.7, 1e-12);
  EXPECT_THAT(s.criteria[0].explanation,
              HasSubstr("matches the reference in 3 of 4 scenarios; worst: light-left (the light-left scenario), "
                        "colour off by 0.7 on the ellipsoid, 50.0% of vertices within tolerance"));
}

TEST_F(ScoreTest, AllOrNothingGivesNothingForOneFailure) {
  student[1].colour[1] = glm::dvec3(0.9);
  EXPECT_EQ(scoreAgainst(reference_, {colour(3, rubric::Credit::AllOrNothing)}).points, 0.0);
}

TEST_F(ScoreTest, TagsSelectScenarios) {
  student[0].colour[0] = glm::dvec3(0.0);  // base fails, but the criterion looks at lambert scenarios only
  const Score s = scoreAgainst(reference_, {colour(3, rubric::Credit::AllOrNothing, {"lambert"})});
  EXPECT_EQ(s.criteria[0].scenariosChecked, 2u);
  EXPECT_TRUE(s.criteria[0].passed);
  Criterion excluding = colour(3, rubric::Credit::AllOrNothing);
  excluding.excludeTags = {"lambert"};
  EXPECT_EQ(scoreAgainst(reference_, {excluding}).criteria[0].scenariosChecked, 2u);
}

TEST_F(ScoreTest, CameraInvarianceComparesTheStudentWithItself) {
  Criterion invariance;
  invariance.id = "scene-light";
  invariance.check = CriterionCheck::CameraInvariance;
  invariance.points = 2;
  // Wrong against the reference everywhere, but the same in both camera positions: passes.
  for (VertexOutputs& o : student) o.colour[0] = glm::dvec3(0.1);
  EXPECT_EQ(scoreAgainst(reference_, {invariance}).points, 2.0);
  // The shading changes when only the camera moved: fails, pointing at that scenario.
  student[3].colour[0] = glm::dvec3(0.3);
  const Score s = scoreAgainst(reference_, {invariance});
  EXPECT_EQ(s.points, 0.0);
  EXPECT_THAT(s.criteria[0].explanation, HasSubstr("your diffuse shading changes when only the camera moves"));
  EXPECT_EQ(s.criteria[0].worst->scenarioId, "lambert-camera");
}

TEST_F(ScoreTest, PositionCriterionLooksAtGlPositionOnly) {
  Criterion position;
  position.id = "position";
  position.check = CriterionCheck::Position;
  position.points = 1;
  for (VertexOutputs& o : student) o.colour[0] = glm::dvec3(0.9);
  EXPECT_EQ(scoreAgainst(reference_, {position}).points, 1.0);
  for (VertexOutputs& o : student) o.clipPosition[1] = {1, 0, 0, 2};
  EXPECT_EQ(scoreAgainst(reference_, {position}).points, 0.0);
}

TEST_F(ScoreTest, DeductionsGiveExplicitPartialCreditForADiagnosedFault) {
  student[1].colour[1] = glm::dvec3(0.9);  // fails a scenario...
  diagnose::Diagnosis diagnosis;           // ...and the diagnosis says why
  diagnosis.colour.matches = {{model::FaultSet{model::FaultId::LNotNormalised}, 0.0}};
  diagnosis.position.matches = {{model::FaultSet{}, 0.0}};
  Criterion c = colour(3, rubric::Credit::AllOrNothing);
  c.deductions = {{model::FaultId::LNotNormalised, 1.0}, {model::FaultId::NoAmbient, 2.0}};
  comparisons.clear();
  for (const VertexOutputs& o : student) comparisons.push_back(compare::compareOutputs(o, reference_, {}));
  rubric::Rubric r;
  r.criteria = {c};
  const Score s = scoreRun(r, scene, {scenarios, student, comparisons, &diagnosis, nullptr, true});
  EXPECT_EQ(s.points, 2.0);
  ASSERT_EQ(s.criteria[0].deductions.size(), 1u);
  EXPECT_THAT(s.criteria[0].explanation, HasSubstr("graded by the rubric's deductions for the diagnosed faults"));
  EXPECT_EQ(s.criteria[0].deductions[0].first, model::FaultId::LNotNormalised);

  // A diagnosed fault the criterion has no deduction for: the scenario share stands (all-or-nothing: 0).
  diagnosis.colour.matches = {{model::FaultSet{model::FaultId::LReversed}, 0.0}};
  EXPECT_EQ(scoreRun(r, scene, {scenarios, student, comparisons, &diagnosis, nullptr, true}).points, 0.0);
}

TEST_F(ScoreTest, FaultAbsentTermAndLightUniformCriteria) {
  diagnose::Diagnosis diagnosis;
  diagnosis.colour.matches = {{model::FaultSet{model::FaultId::NoAmbient}, 0.0}};
  diagnosis.position.matches = {{model::FaultSet{}, 0.0}};
  const std::vector<diagnose::TermCheck> terms{{"ambient", diagnose::TermVerdict::Wrong, 0.0},
                                               {"diffuse", diagnose::TermVerdict::Right, 1.0}};
  Criterion noAmbient;
  noAmbient.id = "has-ambient";
  noAmbient.check = CriterionCheck::FaultAbsent;
  noAmbient.fault = model::FaultId::NoAmbient;
  noAmbient.points = 1;
  Criterion diffuse;
  diffuse.id = "diffuse";
  diffuse.check = CriterionCheck::Term;
  diffuse.term = "diffuse";
  diffuse.points = 2;
  Criterion uniforms;
  uniforms.id = "uniforms";
  uniforms.check = CriterionCheck::LightUniforms;
  uniforms.points = 1;
  rubric::Rubric r;
  r.criteria = {noAmbient, diffuse, uniforms};
  comparisons.clear();
  for (const VertexOutputs& o : student) comparisons.push_back(compare::compareOutputs(o, reference_, {}));
  const Score s = scoreRun(r, scene, {scenarios, student, comparisons, &diagnosis, &terms, false});
  EXPECT_FALSE(s.criteria[0].passed);
  EXPECT_EQ(s.criteria[0].explanation, "diagnosed: no-ambient");
  EXPECT_TRUE(s.criteria[1].passed);
  EXPECT_EQ(s.criteria[1].explanation, "the diffuse term is right (100.0% of vertices)");
  EXPECT_FALSE(s.criteria[2].passed);
  EXPECT_EQ(s.points, 2.0);
}

TEST(ScoreNotRun, AShaderThatCompiledButLacksItsInterfaceKeepsTheCompilesPoints) {
  rubric::Rubric r;
  r.criteria.resize(3);
  r.criteria[0].check = CriterionCheck::Compiles;
  r.criteria[0].points = 1;
  r.criteria[1].check = CriterionCheck::Interface;
  r.criteria[1].points = 1;
  r.criteria[2].check = CriterionCheck::Colour;
  r.criteria[2].points = 4;
  const Score s = scoreNotRun(r, "no normal", Reached::Compiled);
  EXPECT_EQ(s.points, 1.0);
  EXPECT_TRUE(s.criteria[0].passed);
  EXPECT_FALSE(s.criteria[1].passed);
  EXPECT_EQ(s.criteria[1].explanation, "no normal");
}

TEST(ScoreNotRun, EveryCriterionGetsZeroWithTheReason) {
  rubric::Rubric r;
  r.criteria.resize(2);
  r.criteria[0].points = 1;
  r.criteria[1].points = 4;
  const Score s = scoreNotRun(r, "the shader does not compile");
  EXPECT_EQ(s.points, 0.0);
  EXPECT_EQ(s.maxPoints, 5.0);
  EXPECT_EQ(s.criteria[1].explanation, "the shader does not compile");
  EXPECT_FALSE(s.passedAll());
}

}  // namespace
}  // namespace grader::score
