// The Gradescope integration end to end: integrations/gradescope/run_autograder against a simulated
// /autograder folder (AUTOGRADER_ROOT in a temporary folder, the grader built here as GRADER), with a sample
// submission, a submission with no shader, and graders that are missing or fail: results.json is always
// there and valid, and says what happened.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "format_checks.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::HasSubstr;

const fs::path kSourceDir = GRADER_SOURCE_DIR;

class Gradescope : public testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("gradescope-" + std::to_string(::getpid()) + "-" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root / "submission");
    fs::create_directories(root / "source");
  }
  void TearDown() override { fs::remove_all(root); }

  /// Runs run_autograder with `grader` as GRADER; its exit code, and results.json parsed (null when absent).
  json runAutograder(const std::string& grader, int& exitCode) {
    const std::string command =
        "AUTOGRADER_ROOT=" + shellQuote(root.string()) + " GRADER=" + shellQuote(grader) +
        " GRADER_RUBRIC= GRADER_ARGS= " +
        shellQuote((kSourceDir / "integrations" / "gradescope" / "run_autograder").string()) + " >" +
        shellQuote((root / "stdout.log").string()) + " 2>&1";
    const int status = std::system(command.c_str());
    exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(root / "results" / "results.json");
    if (!in) return nullptr;
    return json::parse(in);
  }

  std::string log() const {
    std::ifstream in(root / "stdout.log");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  /// A grader stand-in: a shell script with `body`.
  std::string fakeGrader(const std::string& body) {
    const fs::path script = root / "fake-grader";
    std::ofstream(script) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(script, fs::perms::owner_all);
    return script.string();
  }

  fs::path root;
};

TEST_F(Gradescope, GradesASampleSubmission) {
  fs::copy(kSourceDir / "submissions-sample" / "gina-l-not-normalised", root / "submission",
           fs::copy_options::recursive);
  int exitCode = -1;
  const json results = runAutograder(GRADER_EXE, exitCode);
  EXPECT_EQ(exitCode, 0) << log();
  ASSERT_FALSE(results.is_null()) << log();
  expectValidGradescope(results, 5);
  EXPECT_EQ(results.at("extra_data").at("verdict"), "failed");
  EXPECT_EQ(results.at("extra_data").at("graded"), true);
  EXPECT_LT(results.at("score").get<double>(), 10.0);
  EXPECT_THAT(results.at("output").get<std::string>(), HasSubstr("[l-not-normalised]"));
  EXPECT_THAT(results.at("output").get<std::string>(), HasSubstr("shaders/basicLlumShader.vert:63"));
  EXPECT_THAT(log(), HasSubstr("verdict: failed"));  // the text report, in Gradescope's (hidden) stdout
}

TEST_F(Gradescope, ARubricBesideTheSourceIsUsed) {
  fs::copy(kSourceDir / "rubrics" / "examples" / "lab-3.1-lambert" / "dani-lambert", root / "submission",
           fs::copy_options::recursive);
  fs::copy_file(kSourceDir / "rubrics" / "lab-3.1-lambert.toml", root / "source" / "rubric.toml");
  int exitCode = -1;
  const json results = runAutograder(GRADER_EXE, exitCode);
  ASSERT_FALSE(results.is_null()) << log();
  EXPECT_EQ(results.at("extra_data").at("verdict"), "passed") << log();
  EXPECT_EQ(results.at("score"), results.at("extra_data").at("max_score"));
}

TEST_F(Gradescope, ASubmissionWithoutAShaderGetsAResultSayingSo) {
  std::ofstream(root / "submission" / "README.txt") << "forgot the shader\n";
  int exitCode = -1;
  const json results = runAutograder(GRADER_EXE, exitCode);
  EXPECT_EQ(exitCode, 0);
  ASSERT_FALSE(results.is_null()) << log();
  expectValidGradescope(results, 5);
  EXPECT_EQ(results.at("extra_data").at("verdict"), "no-shader");
  EXPECT_EQ(results.at("extra_data").at("graded"), false);
  EXPECT_EQ(results.at("score"), 0);
}

TEST_F(Gradescope, AMissingGraderStillLeavesAValidResults) {
  fs::copy(kSourceDir / "submissions-sample" / "alba-phong-skeleton", root / "submission",
           fs::copy_options::recursive);
  int exitCode = -1;
  const json results = runAutograder((root / "no-such-grader").string(), exitCode);
  EXPECT_EQ(exitCode, 0);
  ASSERT_FALSE(results.is_null()) << log();
  expectValidGradescope(results, 0);
  EXPECT_EQ(results.at("score"), 0);
  EXPECT_THAT(results.at("output").get<std::string>(), HasSubstr("could not grade this submission"));
  EXPECT_THAT(results.at("output").get<std::string>(), HasSubstr("no-such-grader"));
}

TEST_F(Gradescope, AGraderThatCrashesOrWritesGarbageStillLeavesAValidResults) {
  fs::copy(kSourceDir / "submissions-sample" / "alba-phong-skeleton", root / "submission",
           fs::copy_options::recursive);
  for (const std::string& body : {std::string("echo 'grader: internal error: \"boom\"' >&2; kill -SEGV $$"),
                                  std::string("for a; do case \"$a\" in gradescope=*) printf '{\"score\": ' "
                                              ">\"${a#gradescope=}\";; esac; done; exit 1")}) {
    int exitCode = -1;
    const json results = runAutograder(fakeGrader(body), exitCode);
    EXPECT_EQ(exitCode, 0) << body;
    ASSERT_FALSE(results.is_null()) << body << "\n" << log();
    expectValidGradescope(results, 0);
    EXPECT_THAT(results.at("output").get<std::string>(), HasSubstr("the grader failed (exit code")) << body;
  }
}

}  // namespace
}  // namespace grader::e2e
