// Golden tests of the program path: `grader check --format json` on every student project of
// tests/program/students/, against <student>/expected.json: the verdict, every criterion's pass/fail and
// points, the program criteria's explanations, the errors with their file:line and the notes about the
// project. The rubric is tests/program/lab-3.1-program-test.toml, or the one expected.json names ("rubric",
// relative to tests/program/). GRADER_UPDATE_GOLDENS=1 rewrites the expectations from the current output, on
// purpose (keeping the rubric).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/e2e/cli_runner.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kStudents = fs::path(GRADER_SOURCE_DIR) / "tests/program/students";
const fs::path kRubrics = fs::path(GRADER_SOURCE_DIR) / "tests/program";
constexpr const char* kDefaultRubric = "lab-3.1-program-test.toml";

std::vector<std::string> studentNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kStudents))
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

json outcomeOf(const json& report, int exitCode) {
  json criteria = json::object();
  for (const json& c : report.at("criteria")) {
    json entry = {{"passed", c.at("passed")}, {"points", c.at("points")}};
    if (c.at("check") == "program") entry["why"] = c.at("explanation");
    criteria[c.at("id").get<std::string>()] = entry;
  }
  json errors = json::array();
  json projectNotes = json::array();
  for (const json& d : report.at("diagnostics")) {
    const std::string where = d.at("file").get<std::string>() + ":" + d.at("line").dump() + ": " + d.at("message").get<std::string>();
    if (d.at("severity") == "error") errors.push_back(where);
    // Notes on the project file: a main() the grader wrote, the project it chose.
    if (d.at("severity") == "note" && d.at("file").get<std::string>().ends_with(".pro")) projectNotes.push_back(where);
  }
  json out = {{"exitCode", exitCode}, {"verdict", report.at("verdict")}, {"summary", report.at("summary")},
              {"points", report.at("points")}, {"criteria", criteria}, {"errors", errors}, {"shader", report.at("shader")}};
  if (!projectNotes.empty()) out["projectNotes"] = projectNotes;
  return out;
}

class ProgramGolden : public testing::TestWithParam<std::string> {};

TEST_P(ProgramGolden, MatchesTheExpectedOutcome) {
  const fs::path student = kStudents / GetParam();
  const fs::path expectedFile = student / "expected.json";
  json expected = json::object();
  if (std::ifstream in(expectedFile); in) expected = json::parse(in);
  const std::string rubric = expected.value("rubric", std::string(kDefaultRubric));
  const CliRun run = runGrader("check " + shellQuote(student.string()) + " --rubric " + shellQuote((kRubrics / rubric).string()) +
                               " --format json");
  const json report = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << run.out << run.err;
  json actual = outcomeOf(report, run.exitCode);
  if (rubric != kDefaultRubric) actual["rubric"] = rubric;
  if (std::getenv("GRADER_UPDATE_GOLDENS") != nullptr) {
    std::ofstream(expectedFile) << actual.dump(2) << "\n";
    GTEST_SKIP() << "rewrote " << expectedFile;
  }
  ASSERT_FALSE(expected.empty()) << "no " << expectedFile << " (GRADER_UPDATE_GOLDENS=1 writes it)";
  EXPECT_EQ(actual, expected) << "got:\n" << actual.dump(2);
}

INSTANTIATE_TEST_SUITE_P(Students, ProgramGolden, testing::ValuesIn(studentNames()),
                         [](const testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace grader::e2e
