#include "grader/diagnose/fault_matching.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "grader/diagnose/constant_material.h"
#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

namespace grader::diagnose {
namespace {

using model::FaultId;
using model::FaultSet;

/// A student whose shader is the model with `faults`, in float precision as a GL would give it.
class FaultMatchingTest : public testing::Test {
 protected:
  std::vector<VertexOutputs> studentWith(const FaultSet& faults) const {
    model::ReferenceSettings settings = correct;
    settings.faults = faults;
    return model::simulateShader(scene, scenarios, settings);
  }

  Diagnosis diagnose(const FaultSet& faults) const {
    return matchFaults(scene, scenarios, studentWith(faults), correct, rubric.tolerances);
  }

  static std::vector<std::string> keys(const OutputDiagnosis& d) {
    std::vector<std::string> out;
    for (const FaultMatch& m : d.matches) {
      std::string key;
      for (FaultId f : m.faults.list()) key += (key.empty() ? "" : "+") + std::string(model::faultKey(f));
      out.push_back(key.empty() ? "none" : key);
    }
    return out;
  }

  rubric::Rubric rubric = *rubric::builtInRubric("lab-3.1-phong");
  scene::HarnessScene scene = scene::makeHarnessScene();
  std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
};

TEST_F(FaultMatchingTest, ACorrectShaderHasNoFault) {
  const Diagnosis d = diagnose({});
  EXPECT_TRUE(d.colour.correct());
  EXPECT_TRUE(d.position.correct());
  EXPECT_THAT(keys(d.colour), testing::ElementsAre("none"));
}

/// Faults of the error model that are the same function of the inputs, so no scenario can tell them apart:
/// dot(reflect(L, N), V) = dot(reflect(-L, N), -V), and normal * inverse(transpose(M)) = inverse(M) * normal.
/// The diagnosis names both.
const std::set<std::vector<std::string>> kIdentical{
    {"reflect-wrong-sign", "v-reversed"},
    {"normal-matrix-inverse-only", "normal-row-vector"},
};

TEST_F(FaultMatchingTest, EverySingleFaultIsRecognisedByTheDefaultScenarios) {
  for (FaultId fault : applicableFaults(correct)) {
    const Diagnosis d = diagnose({fault});
    const OutputDiagnosis& output = model::affectsPositionOnly(fault) ? d.position : d.colour;
    const OutputDiagnosis& other = model::affectsPositionOnly(fault) ? d.colour : d.position;
    EXPECT_FALSE(output.correct()) << model::faultKey(fault) << " is invisible in every scenario";
    EXPECT_THAT(keys(output), testing::Contains(std::string(model::faultKey(fault)))) << model::faultKey(fault);
    std::vector<std::string> found = keys(output);
    std::sort(found.begin(), found.end());
    EXPECT_TRUE(found.size() == 1 || kIdentical.count(found) == 1)
        << model::faultKey(fault) << " is confused with " << testing::PrintToString(found);
    EXPECT_TRUE(other.correct()) << model::faultKey(fault);
  }
}

TEST_F(FaultMatchingTest, PairsAreRecognised) {
  const Diagnosis d = diagnose({FaultId::NoAmbient, FaultId::LNotNormalised});
  EXPECT_THAT(keys(d.colour), testing::Contains("l-not-normalised+no-ambient"));
  const Diagnosis both = diagnose({FaultId::NormalMatrixNoInverseTranspose, FaultId::PositionWithoutProjection});
  EXPECT_THAT(keys(both.colour), testing::ElementsAre("normal-matrix-no-inverse-transpose"));
  EXPECT_THAT(keys(both.position), testing::ElementsAre("position-without-proj"));
}

TEST_F(FaultMatchingTest, OutputsNoFaultExplainsAreSaidToBeUnexplained) {
  std::vector<VertexOutputs> student = studentWith({});
  for (VertexOutputs& o : student)
    for (std::size_t v = 0; v < o.size(); v += 3) o.colour[v] = glm::dvec3(0.5, 0.1, 0.9);  // noise
  const Diagnosis d = matchFaults(scene, scenarios, student, correct, rubric.tolerances);
  EXPECT_FALSE(d.colour.explained());
  EXPECT_TRUE(d.position.correct());
}

TEST_F(FaultMatchingTest, OneConstantMaterialForEveryObjectIsFoundWithItsValue) {
  // A shader that ignores the material attributes (constants of its own): no fault explains it with the objects'
  // materials; one material fitted to its colours does, and that material is the shader's.
  for (const Material& constant : {Material{{0.1, 0.1, 0.1}, {0.5, 0.5, 0.9}, {0.8, 0.8, 0.8}, 20.0},
                                   Material{{0.3, 0.0, 0.0}, {0.9, 0.2, 0.1}, {0.0, 0.0, 0.0}, 0.0},
                                   Material{{0.0, 0.2, 0.1}, {0.2, 0.7, 0.3}, {1.0, 1.0, 1.0}, 96.0}}) {
    model::ReferenceSettings shader = correct;
    shader.faults = FaultSet{FaultId::MaterialsConstant};
    shader.constantMaterial = constant;
    const std::vector<VertexOutputs> student = model::simulateShader(scene, scenarios, shader);
    const Diagnosis d = matchFaults(scene, scenarios, student, correct, rubric.tolerances);
    EXPECT_THAT(keys(d.colour), testing::ElementsAre("materials-constant")) << constant.shininess;
    ASSERT_TRUE(d.constantMaterial);
    EXPECT_NEAR(d.constantMaterial->diffuse.x, constant.diffuse.x, 1e-3);
    EXPECT_NEAR(d.constantMaterial->ambient.y, constant.ambient.y, 1e-3);
    if (constant.specular.x > 0.0) {
      EXPECT_NEAR(d.constantMaterial->specular.z, constant.specular.z, 1e-2);
      EXPECT_NEAR(d.constantMaterial->shininess, constant.shininess, 0.05 * constant.shininess);
    }
  }
}

TEST_F(FaultMatchingTest, TheObjectsOwnMaterialsAreNotOneConstantMaterial) {
  // A correct shader's colours (the objects' materials differ) and a faulty one's: no single material fits.
  EXPECT_FALSE(estimateConstantMaterial(scene, scenarios, studentWith({}), correct));
  EXPECT_FALSE(estimateConstantMaterial(scene, scenarios, studentWith({FaultId::NoAmbient}), correct));
  EXPECT_FALSE(diagnose({FaultId::NoAmbient}).constantMaterial);
  // Black, or one flat colour: no lit material.
  for (const glm::dvec3 flat : {glm::dvec3(0.0), glm::dvec3(0.6, 0.3, 0.1)}) {
    std::vector<VertexOutputs> student = studentWith({});
    for (VertexOutputs& o : student)
      for (glm::dvec3& c : o.colour) c = flat;
    EXPECT_FALSE(estimateConstantMaterial(scene, scenarios, student, correct)) << flat.x;
    EXPECT_FALSE(matchFaults(scene, scenarios, student, correct, rubric.tolerances).constantMaterial) << flat.x;
  }
}

TEST_F(FaultMatchingTest, ALambertRubricDoesNotTrySpecularFaults) {
  rubric::Rubric lambert = *rubric::builtInRubric("lab-3.1-lambert");
  const std::vector<FaultId> faults = applicableFaults(rubric::referenceSettings(lambert, {}));
  EXPECT_THAT(faults, testing::Not(testing::Contains(FaultId::NoSpecular)));
  EXPECT_THAT(faults, testing::Contains(FaultId::NoAmbient));
}

}  // namespace
}  // namespace grader::diagnose
