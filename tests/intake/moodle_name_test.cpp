#include "grader/intake/moodle_name.h"

#include <gtest/gtest.h>

namespace grader::intake {
namespace {

TEST(MoodleName, ParsesAStudentsFolder) {
  const std::optional<MoodleName> name = parseMoodleName("Núria Vidal Roca_12345_assignsubmission_file_");
  ASSERT_TRUE(name);
  EXPECT_EQ(name->fullName, "Núria Vidal Roca");
  EXPECT_EQ(name->participantNumber, "12345");
  EXPECT_EQ(name->plugin, "file");
  EXPECT_EQ(name->fileName, "");
}

TEST(MoodleName, ParsesAFlatFileAndTheOnlineText) {
  const std::optional<MoodleName> file =
      parseMoodleName("Anna Puig_23456_assignsubmission_file_lab3 final.zip");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->fileName, "lab3 final.zip");
  const std::optional<MoodleName> text = parseMoodleName("Anna Puig_23456_assignsubmission_onlinetext_");
  ASSERT_TRUE(text);
  EXPECT_EQ(text->plugin, "onlinetext");
}

TEST(MoodleName, KeepsUnderscoresAndDigitsOfTheFullName) {
  const std::optional<MoodleName> name = parseMoodleName("Joan_Mar 2_777_assignsubmission_file_");
  ASSERT_TRUE(name);
  EXPECT_EQ(name->fullName, "Joan_Mar 2");
  EXPECT_EQ(name->participantNumber, "777");
}

TEST(MoodleName, NamesBlindMarkingParticipantsByNumber) {
  const std::optional<MoodleName> name = parseMoodleName("Participant_4242_assignsubmission_file_");
  ASSERT_TRUE(name);
  EXPECT_EQ(name->fullName, "Participant 4242");
}

TEST(MoodleName, RejectsOtherNames) {
  EXPECT_FALSE(parseMoodleName("anna"));
  EXPECT_FALSE(parseMoodleName("lab3.zip"));
  EXPECT_FALSE(parseMoodleName("Anna_x12_assignsubmission_file_"));
  EXPECT_FALSE(parseMoodleName("_12345_assignsubmission_file_"));
  EXPECT_FALSE(parseMoodleName("Anna_12345_assignsubmission_"));
}

}  // namespace
}  // namespace grader::intake
