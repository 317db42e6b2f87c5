// The program path's project stage without Qt or a sandbox: which project is built, whose main() runs (the
// student's, wherever the .pro names it, or one the grader writes showing the project's window class), and
// the tree laid out for the build (the skeleton's files over the student's, the grader's sources beside).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "grader/program/compile/build.h"
#include "grader/program/project/project.h"

namespace grader::program {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

using Headers = std::vector<std::pair<std::string, std::string>>;

const char* const kGlWidget =
    "#include <QOpenGLWidget>\n"
    "class MyGLWidget : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {\n  Q_OBJECT\n public:\n"
    "  MyGLWidget(QWidget *parent = 0);\n protected:\n  void paintGL() override;\n};\n";

TEST(TopLevelWindow, TheFormComesFirst) {
  const Result<TopLevelWindow> w = findTopLevelWindow(
      {{"MyForm.h", "#include \"ui_MyForm.h\"\nclass MyForm : public QWidget {\n  Q_OBJECT\n  Ui::MyForm ui;\n};\n"},
       {"MyGLWidget.h", kGlWidget},
       {"Model/model.h", "class Model {\n public:\n  bool load(const std::string &path);\n};\n"}});
  ASSERT_TRUE(w) << w.diagnostics().front().message;
  EXPECT_EQ(w->className, "MyForm");
  EXPECT_EQ(w->header, "MyForm.h");
}

TEST(TopLevelWindow, AnyNameAndAnyQtWindowClass) {
  const Result<TopLevelWindow> w = findTopLevelWindow(
      {{"gui/Finestra.h", "class MyGLWidget;\nclass Finestra final : public QMainWindow\n{\n  MyGLWidget *gl;\n};\n"},
       {"MyGLWidget.h", kGlWidget}});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->className, "Finestra");
  EXPECT_EQ(w->header, "gui/Finestra.h");
}

TEST(TopLevelWindow, WithoutAFormTheMostDerivedGlWidgetThroughACourseBaseClass) {
  const Result<TopLevelWindow> w = findTopLevelWindow(
      {{"MyGLWidget.h", "#include \"BL3GLWidget.h\"\nclass MyGLWidget : public BL3GLWidget {\n  void iniMaterialTerra() override;\n};\n"}},
      {{"BL3GLWidget.h", "class BL3GLWidget : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {\n"
                         " protected:\n  virtual void iniMaterialTerra();\n};\n"}});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->className, "MyGLWidget");
  EXPECT_FALSE(findTopLevelWindow({}, {{"BL3GLWidget.h", "class BL3GLWidget : public QOpenGLWidget {};\n"}}))
      << "a course class is never the window shown";
}

TEST(TopLevelWindow, SeveralFormsTheOneWhoseUiHoldsTheGlWidget) {
  const Result<TopLevelWindow> w = findTopLevelWindow(
      {{"About.h", "class About : public QDialog {\n};\n"},
       {"MyForm.h", "#include \"ui_Form.h\"\nclass MyForm : public QWidget {\n  Ui::Form ui;\n};\n"},
       {"Form.ui", "<ui version=\"4.0\"><class>Form</class><widget class=\"MyGLWidget\" name=\"w\"/></ui>"},
       {"MyGLWidget.h", kGlWidget}});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->className, "MyForm");
}

TEST(TopLevelWindow, CommentsAbstractClassesAndEnumsAreNoWindows) {
  const Result<TopLevelWindow> w = findTopLevelWindow(
      {{"Base.h", "// class Old : public QWidget {};\nclass Base : public QOpenGLWidget {\n  virtual void f() = 0;\n};\n"
                  "enum class Mode : int { A, B };\n"},
       {"MyGLWidget.h", "class MyGLWidget : public Base {\n  void f() override;\n};\n"}});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->className, "MyGLWidget");
}

TEST(TopLevelWindow, AmbiguityIsNamedNotGuessed) {
  const Result<TopLevelWindow> two = findTopLevelWindow(
      {{"A.h", "class FormA : public QWidget {};\n"}, {"B.h", "class FormB : public QMainWindow {};\n"}});
  ASSERT_FALSE(two);
  EXPECT_THAT(two.diagnostics().front().message, HasSubstr("several window classes it could show (FormA, FormB)"));
  EXPECT_THAT(two.diagnostics().front().hint, HasSubstr("main.cpp"));
  const Result<TopLevelWindow> none = findTopLevelWindow({{"model.h", "class Model {};\n"}});
  ASSERT_FALSE(none);
  EXPECT_THAT(none.diagnostics().front().message, HasSubstr("no window class"));
}

class ProjectFolder : public testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/grader-project-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    root_ = pattern;
    fs::create_directories(root_ / "skeleton" / "Model");
    write("skeleton/Model/model.h", "class Model {};\n");
    write("skeleton/BL3GLWidget.h", "class BL3GLWidget : public QOpenGLWidget {};\n");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  void write(const std::string& path, const std::string& text) {
    fs::create_directories((root_ / path).parent_path());
    std::ofstream(root_ / path) << text;
  }
  std::string read(const fs::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }
  fs::path root_;
};

TEST_F(ProjectFolder, TheStudentsMainIsKeptWhereverThePronamesIt) {
  write("s/Lab3/Lab3.pro", "SOURCES = $$PWD/src/main.cpp MyGLWidget.cpp\n");
  write("s/Lab3/src/main.cpp", "// int main() in a comment first\nint main(int argc, char **argv) { return 0; }\n");
  const Result<StudentProject> p = findStudentProject(root_ / "s", root_ / "skeleton");
  ASSERT_TRUE(p) << p.diagnostics().front().message;
  EXPECT_EQ(p->mainSource, "src/main.cpp");
  EXPECT_FALSE(p->generatedMainShows);
  EXPECT_EQ(p->folder, "Lab3");
}

TEST_F(ProjectFolder, AMainTheProNamesThroughAVariableIsStillTheStudents) {
  write("s/Lab3.pro", "SRC = src\nSOURCES += $$SRC/main.cpp\n");
  write("s/src/main.cpp", "int main() { return 0; }\n");
  const Result<StudentProject> p = findStudentProject(root_ / "s", root_ / "skeleton");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->mainSource, "src/main.cpp");
}

TEST_F(ProjectFolder, WithoutAMainTheGraderWritesOneWhereTheProExpectsIt) {
  write("s/Lab3.pro", "SOURCES += main.cpp MyForm.cpp MyGLWidget.cpp\n");
  write("s/MyForm.h", "class MyForm : public QWidget {\n  Ui::MyForm ui;\n};\n");
  write("s/MyGLWidget.h", "class MyGLWidget : public BL3GLWidget {};\n");
  const Result<StudentProject> p = findStudentProject(root_ / "s", root_ / "skeleton");
  ASSERT_TRUE(p) << p.diagnostics().front().message;
  ASSERT_TRUE(p->generatedMainShows);
  EXPECT_EQ(p->generatedMainShows->className, "MyForm");
  EXPECT_EQ(p->generatedMainPath, "main.cpp");
  ASSERT_EQ(p->notes.size(), 1u);
  EXPECT_EQ(formatDiagnostic(p->notes.front()),
            "Lab3.pro: note: the project has no main() (main.cpp is missing): the grader ran it with a main() of its own "
            "that shows MyForm (MyForm.h)\n  hint: hand in the whole project, main.cpp included");

  fs::create_directories(root_ / "work");
  write("gl_spy.so", "spy");
  const Result<BuildTree> tree = layOutBuildTree(*p, root_ / "skeleton", "// harness\n", root_ / "gl_spy.so", root_ / "work");
  ASSERT_TRUE(tree) << tree.diagnostics().front().message;
  EXPECT_EQ(tree->graderSources, std::vector<std::string>{kHarnessSourceInside});
  EXPECT_EQ(read(root_ / "work/grader/grader_harness.cpp"), "// harness\n");
  const std::string main = read(tree->projectDir / "main.cpp");
  EXPECT_THAT(main, HasSubstr("#include \"/work/src/MyForm.h\""));
  EXPECT_THAT(main, HasSubstr("MyForm window;\n  window.show();"));
  EXPECT_TRUE(fs::exists(tree->projectDir / "BL3GLWidget.h")) << "the course's base class, beside the .pro";
}

TEST_F(ProjectFolder, AProjectWithoutMainInItsSourcesGetsTheGradersMainAsOneMoreSource) {
  write("s/Lab3.pro", "SOURCES += MyGLWidget.cpp\n");
  write("s/MyGLWidget.h", "class MyGLWidget : public BL3GLWidget {};\n");
  const Result<StudentProject> p = findStudentProject(root_ / "s", root_ / "skeleton");
  ASSERT_TRUE(p);
  ASSERT_TRUE(p->generatedMainShows);
  EXPECT_EQ(p->generatedMainShows->className, "MyGLWidget") << "the skeleton's base class makes it a GL widget";
  EXPECT_EQ(p->generatedMainPath, "");
  write("gl_spy.so", "spy");
  const Result<BuildTree> tree = layOutBuildTree(*p, root_ / "skeleton", "// harness\n", root_ / "gl_spy.so", root_ / "work");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->graderSources, (std::vector<std::string>{kHarnessSourceInside, "/work/grader/grader_main.cpp"}));
  EXPECT_THAT(read(root_ / "work/grader/grader_main.cpp"), HasSubstr("MyGLWidget window;"));
}

TEST_F(ProjectFolder, NoMainAndNoWindowIsTheStudentsToFix) {
  write("s/Lab3.pro", "SOURCES += main.cpp\n");
  write("s/util.h", "struct Util {};\n");
  const Result<StudentProject> p = findStudentProject(root_ / "s", root_ / "skeleton");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.diagnostics().front().where.file, "Lab3.pro");
  EXPECT_THAT(p.diagnostics().front().message, HasSubstr("no main()"));
}

TEST(BuildLog, AnErrorInTheGradersOwnSourceIsTheGradersProblem) {
  BuildTree tree;
  tree.insideProjectDir = "/work/src";
  tree.displayPrefixes = {{"/work/src/", ""}};
  const Diagnostics d = parseBuildLog(
      "/work/grader/grader_harness.cpp:12:3: error: 'QOpenGLWidget' was not declared in this scope\n"
      "MyGLWidget.cpp:4:1: error: expected ';'\n",
      tree);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_TRUE(inGraderSource(d[0]));
  EXPECT_THAT(d[0].hint, HasSubstr("a problem of the grader"));
  EXPECT_FALSE(inGraderSource(d[1]));
}

}  // namespace
}  // namespace grader::program
