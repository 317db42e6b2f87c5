#include "grader/locate/locate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace grader::locate {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

TEST(Glob, StarStaysInOneSegmentAndDoubleStarSpansMany) {
  EXPECT_TRUE(globMatch("**/*.vert", "a.vert"));
  EXPECT_TRUE(globMatch("**/*.vert", "Lab 3/shaders/basicLlumShader.vert"));
  EXPECT_TRUE(globMatch("**/shaders/basicLlumShader.vert", "shaders/basicLlumShader.vert"));
  EXPECT_TRUE(globMatch("**/shaders/basicLlumShader.vert", "x/y/shaders/basicLlumShader.vert"));
  EXPECT_FALSE(globMatch("*.vert", "shaders/a.vert"));
  EXPECT_FALSE(globMatch("**/*.vert", "a.frag"));
  EXPECT_TRUE(globMatch("shader?.vert", "shader1.vert"));
  EXPECT_FALSE(globMatch("shader?.vert", "shader12.vert"));
  EXPECT_TRUE(globMatch("**", "anything/at/all"));
}

class LocateTest : public testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("locate-test-" + std::to_string(::getpid()) + "-" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  void touch(const std::string& relative) {
    fs::create_directories((root / relative).parent_path());
    std::ofstream(root / relative) << "void main() {}\n";
  }
  fs::path root;
  const std::vector<std::string> globs{"**/shaders/basicLlumShader.vert", "**/*.vert"};
};

TEST_F(LocateTest, TakesAFileAsItIs) {
  touch("mine.vert");
  Result<LocatedShader> r = locateVertexShader(root / "mine.vert", globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "mine.vert");
}

TEST_F(LocateTest, PrefersTheFirstGlobOverLaterOnes) {
  touch("Lab3/other.vert");
  touch("Lab3 (final)/shaders/basicLlumShader.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3 (final)/shaders/basicLlumShader.vert");
  EXPECT_TRUE(r->notes.empty());
}

TEST_F(LocateTest, AmongSeveralMatchesTakesTheShallowestAndSaysSo) {
  touch("old/backup/shaders/basicLlumShader.vert");
  touch("Lab3/shaders/basicLlumShader.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/shaders/basicLlumShader.vert");
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_THAT(r->notes[0].message, HasSubstr("not graded: old/backup/shaders/basicLlumShader.vert"));
}

TEST_F(LocateTest, IgnoresMacOsMetadata) {
  touch("__MACOSX/Lab3/shaders/basicLlumShader.vert");
  touch("Lab3/shaders/._basicLlumShader.vert");
  touch("Lab3/x.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/x.vert");
}

TEST_F(LocateTest, NoShaderIsAClearError) {
  touch("Lab3/main.cpp");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics()[0].message, "no vertex shader found in " + root.string() +
                                            " (looked for **/shaders/basicLlumShader.vert, **/*.vert)");
}

TEST_F(LocateTest, AMissingPathIsAClearError) {
  Result<LocatedShader> r = locateVertexShader(root / "nope", globs);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics()[0].message, "no such file or folder: " + (root / "nope").string());
}

}  // namespace
}  // namespace grader::locate
