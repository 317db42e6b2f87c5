#include "grader/intake/submission_hash.h"

#include <gtest/gtest.h>

#include "tests/intake/archive_builder.h"

namespace grader::intake {
namespace {

namespace fs = std::filesystem;
using fixtures::TempFolder;
using fixtures::writeFile;

TEST(HashBytes, IsXxh3With128BitsInLowercaseHex) {
  EXPECT_EQ(hashBytes(""), "99aa06d3014798d86001c324468d497f");  // XXH3-128 of no bytes (xxhsum -H2)
  EXPECT_EQ(hashBytes("abc").size(), 32u);
  EXPECT_NE(hashBytes("abc"), hashBytes("abd"));
}

TEST(HashSubmissionFolder, SameFilesInTwoPlacesHashTheSame) {
  TempFolder temp("hash");
  for (const char* where : {"a", "b/deeper"}) {
    writeFile(temp.path() / where / "Lab 3/shaders/basicLlumShader.vert", "void main() {}\n");
    writeFile(temp.path() / where / "Lab 3/MyGLWidget.cpp", "// Núria\n");
  }
  EXPECT_EQ(hashSubmissionFolder(temp.path() / "a"), hashSubmissionFolder(temp.path() / "b/deeper"));
  EXPECT_EQ(hashSubmissionFolder(temp.path() / "a").size(), 32u);
}

TEST(HashSubmissionFolder, OneByteChangedChangesTheHash) {
  TempFolder temp("hash");
  writeFile(temp.path() / "a/x.vert", "void main() {}\n");
  writeFile(temp.path() / "b/x.vert", "void main() {}\r");
  EXPECT_NE(hashSubmissionFolder(temp.path() / "a"), hashSubmissionFolder(temp.path() / "b"));
}

TEST(HashSubmissionFolder, ARenamedFileChangesTheHash) {
  TempFolder temp("hash");
  writeFile(temp.path() / "a/x.vert", "same");
  writeFile(temp.path() / "b/y.vert", "same");
  EXPECT_NE(hashSubmissionFolder(temp.path() / "a"), hashSubmissionFolder(temp.path() / "b"));
}

TEST(HashSubmissionFolder, DoesNotDependOnTheOrderFilesWereWritten) {
  TempFolder temp("hash");
  writeFile(temp.path() / "a/z.cpp", "z");
  writeFile(temp.path() / "a/m/a.h", "a");
  writeFile(temp.path() / "a/b.vert", "b");
  writeFile(temp.path() / "b/b.vert", "b");
  writeFile(temp.path() / "b/m/a.h", "a");
  writeFile(temp.path() / "b/z.cpp", "z");
  EXPECT_EQ(hashSubmissionFolder(temp.path() / "a"), hashSubmissionFolder(temp.path() / "b"));
}

TEST(HashSubmissionFolder, ContentCannotMoveBetweenFilesUnnoticed) {
  TempFolder temp("hash");
  writeFile(temp.path() / "a/x", "ab");
  writeFile(temp.path() / "a/y", "");
  writeFile(temp.path() / "b/x", "a");
  writeFile(temp.path() / "b/y", "b");
  EXPECT_NE(hashSubmissionFolder(temp.path() / "a"), hashSubmissionFolder(temp.path() / "b"));
}

TEST(HashSubmissionFolder, DoesNotFollowSymbolicLinks) {
  TempFolder temp("hash");
  writeFile(temp.path() / "outside/secret.txt", "secret");
  writeFile(temp.path() / "a/x.vert", "v");
  writeFile(temp.path() / "b/x.vert", "v");
  fs::create_directory_symlink(temp.path() / "outside", temp.path() / "b/linked");
  fs::create_symlink(temp.path() / "outside/secret.txt", temp.path() / "b/secret.txt");
  EXPECT_EQ(hashSubmissionFolder(temp.path() / "a"), hashSubmissionFolder(temp.path() / "b"));
}

}  // namespace
}  // namespace grader::intake
