// `grader grade` on a class of program students (tests/program/students/), as an instructor runs it: one
// gradebook record per student with the grade `check` gives, the same gradebook after a kill and --resume,
// the HTML report with the frames grabbed from the student's program, and a machine without the program
// path's tools (a PATH without them): the shader still graded, the program criteria "could not run" and why,
// the grade left empty. Labelled "program": it builds and runs Qt programs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "grader/pipeline/grade_program.h"
#include "grader/rubric/load.h"
#include "tests/e2e/browser.h"
#include "tests/e2e/cli_runner.h"
#include "tests/intake/archive_builder.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using intake::fixtures::readFile;
using nlohmann::json;
using testing::HasSubstr;

const fs::path kProgramTests = fs::path(GRADER_SOURCE_DIR) / "tests/program";
const fs::path kRubric = kProgramTests / "lab-3.1-program-test.toml";
const std::vector<std::string> kStudents = {"build-error", "correct", "keys-swapped", "wrong-blue-plastic"};

std::size_t lineCount(const fs::path& file) {
  std::ifstream in(file);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(in, line)) lines += line.empty() ? 0 : 1;
  return lines;
}

/// "21", "19.5": a grade as the gradebook writes it.
std::string gradeText(double points) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", points);  // the gradebook's two decimals
  return text;
}

class ProgramClass : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root = new intake::fixtures::TempFolder("program-batch");
    fs::create_directories(classFolder());
    for (const std::string& s : kStudents)
      fs::copy(kProgramTests / "students" / s, classFolder() / s, fs::copy_options::recursive);
    wholeRun = new CliRun(runGrader(grade("whole")));
  }
  static void TearDownTestSuite() {
    delete wholeRun;
    delete root;
  }
  static fs::path classFolder() { return root->path() / "class"; }
  static fs::path out(const std::string& name) { return root->path() / name; }
  static std::string grade(const std::string& outName, const std::string& more = "") {
    return "grade " + shellQuote(classFolder().string()) + " --rubric " + shellQuote(kRubric.string()) + " -q --out " +
           shellQuote(out(outName).string()) + " " + more;
  }

  static intake::fixtures::TempFolder* root;
  static CliRun* wholeRun;
};
intake::fixtures::TempFolder* ProgramClass::root = nullptr;
CliRun* ProgramClass::wholeRun = nullptr;

TEST_F(ProgramClass, EveryStudentHasOneRecordWithTheGradeCheckGives) {
  ASSERT_EQ(wholeRun->exitCode, 0) << wholeRun->err;
  const std::string gradebook = readFile(out("whole") / "gradebook.csv");
  EXPECT_EQ(lineCount(out("whole") / "gradebook.csv"), kStudents.size() + 1);
  EXPECT_EQ(lineCount(out("whole") / "journal.jsonl"), kStudents.size());
  for (const std::string& s : kStudents) {
    // The golden test's `check` of the same project, with the same rubric.
    std::ifstream in(kProgramTests / "students" / s / "expected.json");
    const json expected = json::parse(in);
    EXPECT_THAT(gradebook, HasSubstr("\n" + s + "," + s + "," + gradeText(expected.at("points").get<double>()) + ",21.00,"))
        << gradebook;
    const json report = json::parse(readFile(out("whole") / "students" / s / "report.json"));
    EXPECT_EQ(report.at("verdict"), expected.at("verdict")) << s;
  }
  EXPECT_THAT(readFile(out("whole") / "students" / "wrong-blue-plastic" / "report.txt"), HasSubstr("blue-plastic"));
  EXPECT_THAT(readFile(out("whole") / "students" / "build-error" / "report.txt"), HasSubstr("MyGLWidget.cpp:149"));
  EXPECT_THAT(wholeRun->out, HasSubstr("4 submissions: 1 passed, 3 failed, 0 could not be graded"));
}

TEST_F(ProgramClass, AKilledRunResumedEndsWithTheGradebookOfAnUninterruptedOne) {
  ASSERT_EQ(wholeRun->exitCode, 0);
  const std::string command = std::string(GRADER_EXE) + " " + grade("killed", "--workers 1") + " 2>/dev/null";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // SIGKILL as soon as one student is journaled: the next one's program is being built or run.
  const fs::path journal = out("killed") / "journal.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(900);
  while (lineCount(journal) < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t journaled = lineCount(journal);
  ASSERT_GE(journaled, 1u);
  ASSERT_LT(journaled, kStudents.size()) << "the run finished before it could be killed";
  EXPECT_FALSE(fs::exists(out("killed") / "gradebook.csv"));

  const CliRun resumed = runGrader(grade("killed", "--resume"));
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(readFile(out("killed") / "gradebook.csv"), readFile(out("whole") / "gradebook.csv"));
  EXPECT_EQ(readFile(out("killed") / "results.json"), readFile(out("whole") / "results.json"));
  for (const std::string& s : kStudents)
    EXPECT_EQ(readFile(out("killed") / "students" / s / "report.json"), readFile(out("whole") / "students" / s / "report.json")) << s;
  // Nothing lost, nothing twice: one journal line per student.
  EXPECT_EQ(lineCount(journal), kStudents.size());
  EXPECT_THAT(readFile(out("killed") / "run-manifest.json"), HasSubstr("\"resumed\": " + std::to_string(journaled)));
}

TEST_F(ProgramClass, TheHtmlReportShowsTheFramesGrabbedFromTheProgram) {
  ASSERT_EQ(wholeRun->exitCode, 0);
  const fs::path page = out("whole") / "students" / "correct" / "report.html";
  const std::string html = readFile(page);
  EXPECT_THAT(html, HasSubstr("<h2>Your program</h2>"));
  for (const char* caption : {"as the program starts", "after K (the light towards -X)", "after L twice (the light towards +X)",
                              "after the camera moved"})
    EXPECT_THAT(html, HasSubstr("alt=\"your program " + std::string(caption) + "\"")) << caption;
  EXPECT_THAT(html, HasSubstr("<img src=\"data:image/png;base64,iVBORw0KGgo"));
  const Screenshot shot = screenshot(page, root->path(), 2400);
  expectNoConsoleError(shot);
  ASSERT_TRUE(shot.image.initialized()) << "no screenshot";
  // The program's clear colour (0.5, 0.7, 1.0), which only its frames hold: four frames at 256 x 256.
  EXPECT_GT(countPixels(shot.image,
                        [](float r, float g, float b) {
                          return std::abs(r - 0.5f) < 0.02f && std::abs(g - 0.7f) < 0.02f && std::abs(b - 1.0f) < 0.02f;
                        }),
            4u * 10000u);
  // A program that did not build has no frames, and says why.
  const std::string buildError = readFile(out("whole") / "students" / "build-error" / "report.html");
  EXPECT_THAT(buildError, HasSubstr("<h2>Your program</h2>"));
  EXPECT_THAT(buildError, testing::Not(HasSubstr("alt=\"your program")));
}

/// PATH set to `value` for this object's life (the grader looks for the program path's tools on its PATH).
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) : saved_(std::getenv("PATH") != nullptr ? std::getenv("PATH") : "") {
    ::setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() { ::setenv("PATH", saved_.c_str(), 1); }
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;

 private:
  std::string saved_;
};

TEST(ProgramTools, WithoutThemTheShaderIsGradedAndTheGradeIsLeftEmpty) {
  const intake::fixtures::TempFolder root("program-no-tools");
  fs::create_directories(root.path() / "class");
  fs::copy(kProgramTests / "students" / "correct", root.path() / "class" / "correct", fs::copy_options::recursive);
  fs::create_directories(root.path() / "empty-bin");
  CliRun run;
  {
    // Qt, make, g++ and Xvfb are installed on this machine; the grader is shown a PATH without them.
    const ScopedPath path((root.path() / "empty-bin").string());
    run = runGrader("grade " + shellQuote((root.path() / "class").string()) + " --rubric " + shellQuote(kRubric.string()) +
                    " -q --no-html --out " + shellQuote((root.path() / "out").string()));
  }
  EXPECT_EQ(run.exitCode, 2) << "a submission could not be graded: " << run.err;
  // The grade is empty, never 0.
  EXPECT_THAT(readFile(root.path() / "out" / "gradebook.csv"), HasSubstr("\ncorrect,correct,,21.00,"));
  const json report = json::parse(readFile(root.path() / "out" / "students" / "correct" / "report.json"));
  EXPECT_EQ(report.at("verdict"), "internal-error");
  EXPECT_EQ(report.at("graded"), false);
  EXPECT_THAT(report.at("summary").get<std::string>(),
              HasSubstr("the program criteria could not run: this machine lacks what the program criteria need: Qt 5 "
                        "(qmake and its headers: qtbase5-dev), Xvfb (xvfb), make and g++ (build-essential)"));
  // The shader was graded all the same, as the program would have loaded it.
  std::size_t shaderCriteria = 0;
  for (const json& c : report.at("criteria")) {
    if (c.at("check") == "program") {
      EXPECT_FALSE(c.at("passed").get<bool>());
      EXPECT_THAT(c.at("explanation").get<std::string>(), HasSubstr("could not run: this machine lacks"));
    } else {
      ++shaderCriteria;
      EXPECT_TRUE(c.at("passed").get<bool>()) << c.dump();
    }
  }
  EXPECT_EQ(shaderCriteria, 6u);
  EXPECT_EQ(report.at("shader"), "shaders/basicLlumShader.vert");
}

TEST(ProgramJournalKey, ChangesWithTheSkeletonAndNamesTheTools) {
  const intake::fixtures::TempFolder root("program-journal-key");
  fs::copy(fs::path(GRADER_SOURCE_DIR) / "rubrics/skeletons/lab-3.1", root.path() / "skeleton", fs::copy_options::recursive);
  std::string text = readFile(kRubric);
  const std::string from = "skeleton = \"../../rubrics/skeletons/lab-3.1\"";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "skeleton = \"skeleton\"");
  intake::fixtures::writeFile(root.path() / "rubric.toml", text);
  // The spy beside the grader, as the grader finds it (this test is elsewhere).
  ::setenv("GRADER_GL_SPY", GRADER_GL_SPY_PATH, 1);
  const auto stamp = [&] {
    Result<rubric::Rubric> r = rubric::loadRubricFile((root.path() / "rubric.toml").string());
    EXPECT_TRUE(r);
    return pipeline::programJournalStamp(pipeline::makeGradingSetup(*r, ""));
  };
  const std::string before = stamp();
  EXPECT_THAT(before, HasSubstr("tools ok (Qt 5.15"));
  EXPECT_THAT(before, HasSubstr("bubblewrap"));
  EXPECT_EQ(stamp(), before) << "the same inputs, the same key";
  std::ofstream(root.path() / "skeleton" / "Model" / "model.h", std::ios::app) << "// the course fixed its loader\n";
  EXPECT_NE(stamp(), before) << "a changed course file grades every student again";
}

}  // namespace
}  // namespace grader::e2e
