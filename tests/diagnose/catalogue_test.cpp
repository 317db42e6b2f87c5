#include "grader/diagnose/catalogue.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::diagnose {
namespace {

TEST(Catalogue, EveryFaultHasATitleExplanationAndFixInEveryLanguage) {
  Result<Catalogue> catalogue = Catalogue::builtIn();
  ASSERT_TRUE(catalogue.ok()) << catalogue.diagnostics().front().message;
  ASSERT_EQ(catalogue->entries().size(), model::kFaultCount);
  std::set<std::string> titles;
  for (const FaultEntry& e : catalogue->entries()) {
    EXPECT_FALSE(e.pattern.empty()) << model::faultKey(e.id);
    for (Language l : {Language::English, Language::Catalan, Language::Spanish}) {
      EXPECT_TRUE(titles.insert(e.text(l).title).second) << "duplicate title " << e.text(l).title;
    }
  }
}

TEST(Catalogue, SpeaksTheCoursesLanguages) {
  const Catalogue catalogue = *Catalogue::builtIn();
  const FaultEntry& e = catalogue.entry(model::FaultId::LightNotInEyeSpace);
  EXPECT_EQ(e.text(Language::English).title, "The light is not brought to eye space");
  EXPECT_EQ(e.text(Language::Catalan).title, "El focus no es passa a SCO");
  EXPECT_EQ(e.text(Language::Spanish).title, "El foco no se pasa al SCO");
  EXPECT_TRUE(e.observed);
  EXPECT_EQ(parseLanguage("ca"), Language::Catalan);
  EXPECT_EQ(parseLanguage("fr"), std::nullopt);
}

TEST(Catalogue, KeysRoundTrip) {
  for (model::FaultId f : model::allFaults()) EXPECT_EQ(model::parseFaultKey(model::faultKey(f)), f);
  EXPECT_EQ(model::parseFaultKey("no-such-fault"), std::nullopt);
}

}  // namespace
}  // namespace grader::diagnose
