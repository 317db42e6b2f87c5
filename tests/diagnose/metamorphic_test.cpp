#include "grader/diagnose/metamorphic.h"
#include "grader/diagnose/terms.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

namespace grader::diagnose {
namespace {

using model::FaultId;

class Metamorphic : public testing::Test {
 protected:
  std::vector<VertexOutputs> studentWith(const model::FaultSet& faults) const {
    model::ReferenceSettings settings = correct;
    settings.faults = faults;
    return model::simulateShader(scene, scenarios, settings);
  }

  /// "id: explanation" of every check that does not hold.
  std::vector<std::string> violated(const std::vector<VertexOutputs>& student) const {
    std::vector<std::string> out;
    for (const MetamorphicCheck& c : metamorphicChecks(scene, scenarios, student, correct, rubric.tolerances))
      if (c.applicable && !c.holds) out.push_back(c.id + ": " + c.explanation);
    return out;
  }

  rubric::Rubric rubric = *rubric::builtInRubric("lab-3.1-phong");
  scene::HarnessScene scene = scene::makeHarnessScene();
  std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
};

TEST_F(Metamorphic, EveryRelationHoldsForACorrectShader) {
  EXPECT_THAT(violated(studentWith({})), testing::IsEmpty());
  for (const MetamorphicCheck& c : metamorphicChecks(scene, scenarios, studentWith({}), correct, rubric.tolerances))
    EXPECT_TRUE(c.applicable) << c.id;
}

TEST_F(Metamorphic, ALightThatFollowsTheCameraBreaksCameraInvariance) {
  EXPECT_THAT(violated(studentWith({FaultId::LightNotInEyeSpace})),
              testing::Contains("scene-light-ignores-camera: your diffuse shading changes when only the camera moves: "
                                "your light or your normals are not in eye space (SCO)"));
}

TEST_F(Metamorphic, NoAmbientTermShowsUnderABlackLight) {
  EXPECT_THAT(violated(studentWith({FaultId::NoAmbient})),
              testing::ElementsAre("black-light-leaves-ambient: with a black light your shader gives black "
                                   "everywhere: the ambient term (llumAmbient * matamb) is missing"));
}

TEST_F(Metamorphic, AHardCodedLightColourStillLightsUnderABlackLight) {
  EXPECT_THAT(violated(studentWith({FaultId::LightColourIgnored})),
              testing::ElementsAre(testing::StartsWith("black-light-leaves-ambient: with a black light your shader "
                                                       "does not give the ambient term alone")));
}

TEST_F(Metamorphic, ShadingThatDoesNotScaleWithTheLightColourIsNotLinear) {
  std::vector<VertexOutputs> student = studentWith({});
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    if (scenarios[s].id == "light-colour-warm") student[s] = student[0];  // as if the colour were not multiplied
  EXPECT_THAT(violated(student), testing::ElementsAre(testing::StartsWith("linear-in-light-colour: your diffuse and "
                                                                          "specular terms do not scale")));
}

TEST_F(Metamorphic, AHardCodedLightPositionDoesNotMatter) {
  std::vector<VertexOutputs> student = studentWith({});
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    if (scenarios[s].hasTag("light-position") && !scenarios[s].hasTag("lambert")) student[s] = student[0];
  EXPECT_THAT(violated(student), testing::Contains("light-position-matters: your shading does not change when the "
                                                   "light moves: the light position is hard-coded or not used"));
}

TEST_F(Metamorphic, ChecksOnLightValuesTheShaderHoldsAsConstantsDoNotApply) {
  correct.constants.colour = glm::dvec3(0.8);
  for (const MetamorphicCheck& c : metamorphicChecks(scene, scenarios, studentWith({}), correct, rubric.tolerances)) {
    if (c.id == "linear-in-light-colour" || c.id == "black-light-leaves-ambient") {
      EXPECT_FALSE(c.applicable) << c.id;
    }
  }
}

/// "ambient right, diffuse wrong, specular right".
std::string termsOf(const std::vector<TermCheck>& terms) {
  std::string out;
  for (const TermCheck& t : terms) out += (out.empty() ? "" : ", ") + t.term + " " + termVerdictName(t.verdict);
  return out;
}

TEST_F(Metamorphic, TheTermsAreJudgedOneByOne) {
  const auto split = [&](const model::FaultSet& faults) {
    return termsOf(splitTerms(scene, scenarios, studentWith(faults), correct, rubric.tolerances));
  };
  EXPECT_EQ(split({}), "ambient right, diffuse right, specular right");
  EXPECT_EQ(split({FaultId::NoAmbient}), "ambient wrong, diffuse right, specular right");
  EXPECT_EQ(split({FaultId::NoSpecular}), "ambient right, diffuse right, specular wrong");
  EXPECT_EQ(split({FaultId::ReflectWrongSign}), "ambient right, diffuse right, specular wrong");
  EXPECT_EQ(split({FaultId::NegativeDiffuse}), "ambient right, diffuse wrong, specular right");
}

}  // namespace
}  // namespace grader::diagnose
