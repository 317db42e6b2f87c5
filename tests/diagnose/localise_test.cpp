#include "grader/diagnose/localise.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grader/diagnose/terms.h"
#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

namespace grader::diagnose {
namespace {

using testing::HasSubstr;

/// A student whose specular term is the reference's times `k` (outside the error model).
class Localise : public testing::Test {
 protected:
  std::vector<VertexOutputs> scaledSpecular(double k) const {
    std::vector<VertexOutputs> out;
    for (const Scenario& s : scenarios) {
      VertexOutputs o;
      for (const model::ShadedVertex& v : model::shadeScenario(scene, s, correct)) {
        o.colour.push_back(v.ambient + v.diffuse + k * v.specular);
        o.clipPosition.push_back(v.clipPosition);
      }
      out.push_back(std::move(o));
    }
    return out;
  }

  rubric::Rubric rubric = *rubric::builtInRubric("lab-3.1-phong");
  scene::HarnessScene scene = scene::makeHarnessScene();
  std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  model::ReferenceSettings correct = rubric::referenceSettings(rubric, {});
};

TEST_F(Localise, ATermTwiceAsStrongIsSaidToBeSoInEveryLanguage) {
  const std::vector<VertexOutputs> student = scaledSpecular(2.0);
  const std::vector<TermCheck> terms = splitTerms(scene, scenarios, student, correct, rubric.tolerances);
  const std::optional<Localisation> l = localise(scene, scenarios, student, correct, terms, {"base", "camera-close"});
  ASSERT_TRUE(l.has_value());
  ASSERT_EQ(l->terms.size(), 1u);
  EXPECT_EQ(l->terms[0].term, "specular");
  EXPECT_TRUE(l->terms[0].isScale);
  EXPECT_NEAR(l->terms[0].strength, 2.0, 0.05);
  EXPECT_EQ(describe(*l, Language::English),
            "Your specular term is about twice as strong as expected. It shows in the scenarios base, camera-close.");
  EXPECT_THAT(describe(*l, Language::Catalan), HasSubstr("El teu terme especular és unes dues vegades més fort"));
  EXPECT_THAT(describe(*l, Language::Spanish), HasSubstr("Tu término especular es unas dos veces más fuerte"));
}

TEST_F(Localise, AWeakerTermIsAShareAndManyScenariosAreCounted) {
  const std::vector<VertexOutputs> student = scaledSpecular(0.5);
  const std::vector<TermCheck> terms = splitTerms(scene, scenarios, student, correct, rubric.tolerances);
  std::vector<std::string> all;
  for (const Scenario& s : scenarios) all.push_back(s.id);
  const std::optional<Localisation> l = localise(scene, scenarios, student, correct, terms, all);
  ASSERT_TRUE(l.has_value());
  EXPECT_THAT(describe(*l, Language::English), HasSubstr("Your specular term is only about 50% of what is expected."));
  EXPECT_THAT(describe(*l, Language::English),
              HasSubstr("It shows in " + std::to_string(all.size()) + " of the " + std::to_string(all.size()) +
                        " scenarios (" + all[0] + ", " + all[1] + ", " + all[2] + ", " + all[3] + ", ...)."));
}

// Every sentence of every language formats (a placeholder too many or too few would throw at a student's report).
TEST(LocaliseWording, EveryKindOfMismatchIsWordedInEveryLanguage) {
  const std::vector<TermMismatch> kinds{
      {"specular", 0.4, 2.0, true, 1.0, 1.0},    // twice as strong
      {"ambient", 0.4, 3.2, true, 0.0, 1.0},     // 3.2 times
      {"ambient", 0.4, 0.5, true, 0.0, 1.0},     // 50 %
      {"specular", 0.4, 1.0, false, 1.9, 1.0},   // wider
      {"specular", 0.4, 1.0, false, 0.4, 1.0},   // narrower
      {"diffuse", 0.4, 1.0, false, 0.0, 0.5},    // fades faster
      {"diffuse", 0.4, 1.0, false, 0.0, 1.6},    // fades more slowly
      {"diffuse", 0.42, 1.0, false, 0.0, 1.0},   // does not match
  };
  for (const Language language : {Language::English, Language::Catalan, Language::Spanish})
    for (const TermMismatch& kind : kinds) {
      Localisation l;
      l.terms = {kind};
      l.scenarios = {"a", "b", "c", "d", "e"};
      l.scenariosChecked = 30;
      std::string text;
      EXPECT_NO_THROW(text = describe(l, language)) << languageCode(language) << " " << kind.term;
      EXPECT_THAT(text, HasSubstr("30")) << text;
      EXPECT_THAT(text, testing::Not(HasSubstr("{"))) << text;
    }
  Localisation weaker;
  weaker.terms = {{"diffuse", 0.42, 1.0, false, 0.0, 1.0}};
  EXPECT_EQ(describe(weaker, Language::English),
            "Your diffuse term does not match the expected one (it agrees on 42% of the vertices).");
}

TEST_F(Localise, NothingToSayWhenEveryTermIsRight) {
  const std::vector<VertexOutputs> student = scaledSpecular(1.0);
  const std::vector<TermCheck> terms = splitTerms(scene, scenarios, student, correct, rubric.tolerances);
  EXPECT_FALSE(localise(scene, scenarios, student, correct, terms, {}).has_value());
}

}  // namespace
}  // namespace grader::diagnose
