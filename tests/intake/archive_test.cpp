#include "grader/intake/archive.h"

#include <gtest/gtest.h>

namespace grader::intake {
namespace {

TEST(ArchiveName, KnowsTheArchiveExtensions) {
  EXPECT_TRUE(isArchiveName("lab3.zip"));
  EXPECT_TRUE(isArchiveName("Lab3.ZIP"));
  EXPECT_TRUE(isArchiveName("lab 3.tar.gz"));
  EXPECT_TRUE(isArchiveName("lab3.tgz"));
  EXPECT_TRUE(isArchiveName("lab3.tar"));
  EXPECT_TRUE(isArchiveName("lab3.7z"));
  EXPECT_FALSE(isArchiveName("basicLlumShader.vert"));
  EXPECT_FALSE(isArchiveName(".zip"));
  EXPECT_EQ(archiveStem("lab 3.tar.gz"), "lab 3");
  EXPECT_EQ(archiveStem("Anna.ZIP"), "Anna");
  EXPECT_EQ(archiveStem("notes.txt"), "notes.txt");
}

TEST(EntryPath, SplitsOnBothSlashesAndDropsDots) {
  const EntryPath path = parseEntryPath("./Lab 3\\shaders//basicLlumShader.vert");
  EXPECT_EQ(path.parts, (std::vector<std::string>{"Lab 3", "shaders", "basicLlumShader.vert"}));
  EXPECT_FALSE(path.absolute);
  EXPECT_FALSE(path.climbs);
}

TEST(EntryPath, SeesAbsolutePathsAndClimbing) {
  EXPECT_TRUE(parseEntryPath("/etc/evil").absolute);
  EXPECT_TRUE(parseEntryPath("\\evil").absolute);
  EXPECT_TRUE(parseEntryPath("C:/evil").absolute);
  EXPECT_TRUE(parseEntryPath("../evil.vert").climbs);
  EXPECT_TRUE(parseEntryPath("lab3/..\\..\\evil.vert").climbs);
  EXPECT_FALSE(parseEntryPath("lab3/..hidden/x").climbs);
}

}  // namespace
}  // namespace grader::intake
