// Golden tests of the program path: `grader check --format json` with tests/program/lab-3.1-program-test.toml
// on every student project of tests/program/students/, against <student>/expected.json: the verdict, every
// criterion's pass/fail and points, the program criteria's explanations and the errors with their file:line.
// GRADER_UPDATE_GOLDENS=1 rewrites the expectations from the current output, on purpose.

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
const fs::path kRubric = fs::path(GRADER_SOURCE_DIR) / "tests/program/lab-3.1-program-test.toml";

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
  for (const json& d : report.at("diagnostics"))
    if (d.at("severity") == "error")
      errors.push_back(d.at("file").get<std::string>() + ":" + d.at("line").dump() + ": " + d.at("message").get<std::string>());
  return {{"exitCode", exitCode}, {"verdict", report.at("verdict")}, {"summary", report.at("summary")},
          {"points", report.at("points")}, {"criteria", criteria}, {"errors", errors}};
}

class ProgramGolden : public testing::TestWithParam<std::string> {};

TEST_P(ProgramGolden, MatchesTheExpectedOutcome) {
  const fs::path student = kStudents / GetParam();
  const CliRun run = runGrader("check " + shellQuote(student.string()) + " --rubric " + shellQuote(kRubric.string()) +
                               " --format json");
  const json report = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << run.out << run.err;
  const json actual = outcomeOf(report, run.exitCode);
  const fs::path expectedFile = student / "expected.json";
  if (std::getenv("GRADER_UPDATE_GOLDENS") != nullptr) {
    std::ofstream(expectedFile) << actual.dump(2) << "\n";
    GTEST_SKIP() << "rewrote " << expectedFile;
  }
  std::ifstream in(expectedFile);
  ASSERT_TRUE(in) << "no " << expectedFile << " (GRADER_UPDATE_GOLDENS=1 writes it)";
  const json expected = json::parse(in);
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
