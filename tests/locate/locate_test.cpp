#include "grader/locate/locate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "tests/unprivileged.h"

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
  void touch(const std::string& relative) { write(relative, "void main() {}\n"); }
  void write(const std::string& relative, const std::string& content) {
    fs::create_directories((root / relative).parent_path());
    std::ofstream(root / relative, std::ios::binary) << content;
  }
  /// A Qt widget source whose line `line` loads `shader` the way the lab's skeleton does.
  static std::string widgetLoading(const std::string& shader, int line = 3) {
    std::string source = "#include \"MyGLWidget.h\"\n";
    for (int i = 2; i < line; ++i) source += "\n";
    return source + "  vs.compileSourceFile(\"" + shader + "\");\n";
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

/// findVertexShader run as a user the permissions apply to (tests/unprivileged.h): what it answered, as text.
std::string findUnprivileged(const fs::path& submission, const std::vector<std::string>& globs) {
  const fs::path report = submission.parent_path() / (submission.filename().string() + "-report.txt");
  const int code = testing_support::runUnprivileged([&] {
    const Location location = findVertexShader(submission, globs);
    std::ofstream out(report);
    if (location.unreadable)
      out << "unreadable: " << faultOriginName(location.unreadable->origin) << ": " << location.unreadable->forInstructor
          << " | " << location.unreadable->forStudent;
    else if (location.shader)
      out << "found: " << location.shader->displayPath;
    else
      out << "not found";
    return 0;
  });
  EXPECT_EQ(code, 0);
  std::ifstream in(report);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text;
}

TEST_F(LocateTest, AnUnreadableFolderIsNeverSkippedIntoAnotherShader) {
  touch("Lab3/shaders/basicLlumShader.vert");
  touch("old/stale.vert");
  testing_support::handOver(root);
  fs::permissions(root / "Lab3/shaders", fs::perms::none);
  const std::string answer = findUnprivileged(root, globs);
  fs::permissions(root / "Lab3/shaders", fs::perms::owner_all);
  EXPECT_THAT(answer, HasSubstr("unreadable: instructor: cannot read " + (root / "Lab3/shaders/").string() +
                                " (Permission denied): the grader reads all of a submission to choose the shader"));
  EXPECT_THAT(answer, HasSubstr("| the grader could not read all of your files ('Lab3/shaders/'): this is a problem "
                                "of the grading machine, not of your work"));
}

TEST_F(LocateTest, AnUnreadableCandidateOrProjectSourceIsNeverSkipped) {
  touch("Lab3/shaders/basicLlumShader.vert");
  write("Lab3/MyGLWidget.cpp", widgetLoading("shaders/basicLlumShader.vert"));
  testing_support::handOver(root);
  for (const char* unreadable : {"Lab3/shaders/basicLlumShader.vert", "Lab3/MyGLWidget.cpp"}) {
    fs::permissions(root / unreadable, fs::perms::none);
    const std::string answer = findUnprivileged(root, globs);
    fs::permissions(root / unreadable, fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
    EXPECT_THAT(answer, HasSubstr("unreadable: instructor: cannot read " + (root / unreadable).string())) << unreadable;
  }
  // A file the locator never reads does not matter.
  write("Lab3/build/moc_x.o", "object");
  testing_support::handOver(root);
  fs::permissions(root / "Lab3/build/moc_x.o", fs::perms::none);
  EXPECT_EQ(findUnprivileged(root, globs), "found: Lab3/shaders/basicLlumShader.vert");
}

TEST_F(LocateTest, AnUnreadableSubmissionIsNotMissing) {
  touch("Lab3/shaders/basicLlumShader.vert");
  testing_support::handOver(root);
  fs::permissions(root, fs::perms::none);
  const std::string answer = findUnprivileged(root, globs);
  fs::permissions(root, fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  EXPECT_THAT(answer, HasSubstr("unreadable: instructor: cannot read " + root.string()));
}

// --- What the project's sources name ---------------------------------------------------------------------

TEST(ShaderReferences, FindsLoadCallsAndVertLiteralsButNotComments) {
  const std::vector<ShaderReference> found = shaderReferencesInCpp(R"(#include "MyGLWidget.h"
void MyGLWidget::carregaShaders() {
  // program->addShaderFromSourceFile(QOpenGLShader::Vertex, "shaders/old.vert");
  /* fs.compileSourceFile("shaders/older.vert");
     "shaders/oldest.vert" */
  fs.compileSourceFile(":/shaders/basicLlumShader.frag");
  program->addShaderFromSourceFile(QOpenGLShader::Vertex,
                                   "./shaders/basicLlumShader.vert");
  QString backup = "backup\\lambert.vert";
  char quote = '"'; int thousand = 1'000;
  qDebug() << "done" << R"x(raw/"phong".vert)x";
})");
  ASSERT_EQ(found.size(), 4u);
  EXPECT_EQ(found[0].kind, ShaderReference::Kind::LoadCall);
  EXPECT_EQ(found[0].name, ":/shaders/basicLlumShader.frag");
  EXPECT_EQ(found[0].line, 6);
  EXPECT_EQ(found[1].kind, ShaderReference::Kind::LoadCall);
  EXPECT_EQ(found[1].name, "./shaders/basicLlumShader.vert");
  EXPECT_EQ(found[1].line, 8);
  EXPECT_EQ(found[2].kind, ShaderReference::Kind::Literal);
  EXPECT_EQ(found[2].name, "backup\\lambert.vert");
  EXPECT_EQ(found[2].line, 9);
  EXPECT_EQ(found[3].name, "raw/\"phong\".vert");
  EXPECT_EQ(found[3].line, 11);
}

TEST(ShaderReferences, ReadsTheFileEntriesOfAQtResourceFile) {
  const std::vector<ShaderReference> found = shaderReferencesInQrc(R"(<RCC>
    <qresource prefix="/">
        <file>shaders/basicLlumShader.vert</file>
        <file alias="f.frag"> shaders/basicLlumShader.frag </file>
    </qresource>
</RCC>
)");
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].kind, ShaderReference::Kind::QrcEntry);
  EXPECT_EQ(found[0].name, "shaders/basicLlumShader.vert");
  EXPECT_EQ(found[0].line, 3);
  EXPECT_EQ(found[1].name, "shaders/basicLlumShader.frag");
  EXPECT_EQ(found[1].line, 4);
}

// Rule 1: the rubric's globs first.
TEST_F(LocateTest, TheFirstGlobBeatsWhatTheSourcesLoad) {
  write("Lab 3/MyGLWidget.cpp", widgetLoading("shaders/phong.vert"));
  touch("Lab 3/shaders/phong.vert");
  touch("Lab 3/lab3 final/shaders/basicLlumShader.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab 3/lab3 final/shaders/basicLlumShader.vert");
  EXPECT_TRUE(r->notes.empty());
}

// Rule 2: among the glob's matches, the one the project loads.
TEST_F(LocateTest, PrefersTheShaderTheProjectLoadsOverAShallowerCopy) {
  write("Lab 3/lab3 final/MyGLWidget.cpp", widgetLoading("./shaders/basicLlumShader.vert", 42));
  write("Lab 3/lab3 final/MyGLWidget.h", "class MyGLWidget;\n");
  write("Lab 3/lab3 final/moc_MyGLWidget.cpp", "static const char data[] = \"MyGLWidget\";\n");
  write("Lab 3/lab3 final/MyGLWidget.o", std::string("\177ELF\0\0shaders/x.vert", 20));
  write("Lab 3/lab3 final/lab3", std::string("\177ELF\0\0", 6));
  touch("Lab 3/lab3 final/shaders/basicLlumShader.vert");
  touch("Lab 3/shaders/basicLlumShader.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab 3/lab3 final/shaders/basicLlumShader.vert");
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_EQ(r->notes[0].severity, Severity::Note);
  EXPECT_EQ(r->notes[0].message,
            "graded Lab 3/lab3 final/shaders/basicLlumShader.vert: Lab 3/lab3 final/MyGLWidget.cpp loads it "
            "(line 42); not graded: Lab 3/shaders/basicLlumShader.vert");
}

TEST_F(LocateTest, AResourcePathNamesTheShaderByItsTrailingParts) {
  write("Lab3/MyGLWidget.cpp", widgetLoading(":/shaders/phong.vert"));
  write("Lab3/shaders.qrc",
        "<RCC><qresource prefix=\"/\">\n<file>shaders/lambert.vert</file>\n"
        "<file>shaders/phong.vert</file>\n</qresource></RCC>\n");
  touch("Lab3/shaders/lambert.vert");
  touch("Lab3/shaders/phong.vert");
  Result<LocatedShader> r = locateVertexShader(root, {"**/*.vert"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/shaders/phong.vert") << "the loading call beats the .qrc listing both";
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_EQ(r->notes[0].message,
            "graded Lab3/shaders/phong.vert: Lab3/MyGLWidget.cpp loads it (line 3); not graded: "
            "Lab3/shaders/lambert.vert");
}

TEST_F(LocateTest, AQrcEntryNamesTheShaderWhenNothingLoadsIt) {
  write("Lab3/resources.qrc",
        "<RCC>\n<qresource prefix=\"/\">\n<file>glsl/phong.vert</file>\n</qresource></RCC>\n");
  touch("Lab3/glsl/lambert.vert");
  touch("Lab3/glsl/phong.vert");
  Result<LocatedShader> r = locateVertexShader(root, {"**/*.vert"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/glsl/phong.vert");
  EXPECT_THAT(r->notes[0].message, HasSubstr("Lab3/resources.qrc lists it (line 3)"));
}

TEST_F(LocateTest, ACommentedOutLoadDoesNotCount) {
  write("Lab3/MyGLWidget.cpp",
        "void MyGLWidget::carregaShaders() {\n"
        "  // vs.compileSourceFile(\"shaders/lambert.vert\");\n"
        "  vs.compileSourceFile(\"shaders/phong.vert\");\n}\n");
  touch("Lab3/shaders/lambert.vert");
  touch("Lab3/shaders/phong.vert");
  Result<LocatedShader> r = locateVertexShader(root, {"**/*.vert"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/shaders/phong.vert");
}

TEST_F(LocateTest, AnAbsolutePathFromTheStudentsMachineNamesTheShader) {
  write("Lab 3/MyGLWidget.cpp", widgetLoading("C:\\\\Users\\\\anna\\\\Lab 3\\\\shaders\\\\phong.vert"));
  touch("Lab 3/shaders/lambert.vert");
  touch("Lab 3/shaders/phong.vert");
  Result<LocatedShader> r = locateVertexShader(root, {"**/*.vert"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab 3/shaders/phong.vert");
}

TEST_F(LocateTest, SourcesOverOneMebibyteOrInBuildFoldersAreNotRead) {
  write("Lab3/generated.cpp", std::string(1 << 20, ' ') + widgetLoading("shaders/phong.vert"));
  write("build-lab3-Desktop-Debug/qrc_shaders.cpp", widgetLoading("../Lab3/shaders/phong.vert"));
  touch("Lab3/shaders/lambert.vert");
  touch("Lab3/shaders/phong.vert");
  Result<LocatedShader> r = locateVertexShader(root, {"**/*.vert"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/shaders/lambert.vert");
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_EQ(r->notes[0].message,
            "graded Lab3/shaders/lambert.vert: the first alphabetically of the shallowest files matching "
            "'**/*.vert'; not graded: Lab3/shaders/phong.vert");
}

// Rule 3: outside build clutter, then the shallowest, then alphabetical.
TEST_F(LocateTest, BuildClutterLosesToTheProjectEvenWhenShallower) {
  touch("build-lab3-Desktop_Qt_5_15-Debug/shaders/basicLlumShader.vert");
  touch("Lab 3/lab3/Debug/shaders/basicLlumShader.vert");
  touch(".git/shaders/basicLlumShader.vert");
  touch("Lab 3/lab3/shaders/basicLlumShader.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab 3/lab3/shaders/basicLlumShader.vert");
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_EQ(
      r->notes[0].message,
      "graded Lab 3/lab3/shaders/basicLlumShader.vert: the others lie in build or tool folders; not graded: "
      ".git/shaders/basicLlumShader.vert, build-lab3-Desktop_Qt_5_15-Debug/shaders/basicLlumShader.vert, "
      "Lab 3/lab3/Debug/shaders/basicLlumShader.vert");
}

TEST_F(LocateTest, AShaderOnlyInABuildFolderIsStillFound) {
  touch("Lab3/build/shaders/basicLlumShader.vert");
  write("Lab3/build/moc_MyGLWidget.cpp", "");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Lab3/build/shaders/basicLlumShader.vert");
  EXPECT_TRUE(r->notes.empty());
}

// Rule 4: the note lists what was not graded, at most ten of them.
TEST_F(LocateTest, ManyExercisesAreListedUpToTen) {
  for (int i = 1; i <= 13; ++i)
    touch("Exercici " + std::to_string(100 + i) + "/shaders/basicLlumShader.vert");
  Result<LocatedShader> r = locateVertexShader(root, globs);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->displayPath, "Exercici 101/shaders/basicLlumShader.vert");
  EXPECT_THAT(r->notes[0].message,
              HasSubstr("not graded: Exercici 102/shaders/basicLlumShader.vert, Exercici 103/"));
  EXPECT_THAT(r->notes[0].message, HasSubstr("Exercici 111/shaders/basicLlumShader.vert and 2 more"));
}

}  // namespace
}  // namespace grader::locate
