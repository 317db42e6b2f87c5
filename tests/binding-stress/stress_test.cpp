// The binding stress set through the real CLI: `grader check SHADER --rubric R --format json` for every row of
// expected.tsv, one test per shader. A correct shader must get full marks (verdict passed, points == total); a
// faulty one must lose points (graded, points < total). The failure message shows what a reader needs at once:
// the verdict, the points, every failing criterion with its explanation, the diagnosis and the errors.
//
// Issue 11 (binding by what inputs do) is being built: a shader listed in today.tsv did not get what its label
// deserves when the set was written. Such a test still runs the grader; while the outcome is still wrong it is
// skipped with what the grader says today, and once it is right it FAILS, asking for its today.tsv row to be
// deleted, so the list only shrinks and never hides a shader that works. GRADER_STRESS_IGNORE_TODAY=1 ignores
// today.tsv: every row then asserts its label. README.md holds the table of today's results.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/binding-stress/stress_set.h"
#include "tests/e2e/cli_runner.h"

namespace grader::stress {
namespace {

namespace fs = std::filesystem;
using e2e::CliRun;
using e2e::runGrader;
using e2e::shellQuote;
using nlohmann::json;

/// What `--rubric` gets: a built-in id as it is, a rubric file by its path in the source tree.
std::string rubricArgument(const std::string& rubric) {
  if (rubric.starts_with("builtin:")) return rubric;
  return (fs::path(GRADER_SOURCE_DIR) / rubric).string();
}

std::string number(const json& value) {
  if (!value.is_number()) return value.dump();
  std::ostringstream out;
  out << value.get<double>();
  return out.str();
}

/// The report as a reader of a failed test wants it: verdict and points, the failing criteria, the diagnosis,
/// the errors.
std::string describe(const json& report) {
  std::ostringstream out;
  out << "verdict " << report.value("verdict", "?") << ", " << number(report.at("points")) << "/"
      << number(report.at("maxPoints")) << ": " << report.value("summary", "") << "\n";
  for (const json& c : report.at("criteria")) {
    if (c.at("passed").get<bool>()) continue;
    out << "  FAIL " << c.at("id").get<std::string>() << " " << number(c.at("points")) << "/" << number(c.at("maxPoints"))
        << ": " << c.value("explanation", "") << "\n";
  }
  if (report.contains("diagnosis") && !report.at("diagnosis").is_null()) {
    for (const char* output : {"colour", "position"}) {
      const json& d = report.at("diagnosis").at(output);
      if (d.at("correct").get<bool>()) continue;
      out << "  diagnosis (" << output << "): ";
      if (!d.at("explained").get<bool>()) out << "no fault of the catalogue explains it";
      for (const json& m : d.at("matches")) {
        out << "{";
        for (const json& f : m.at("faults"))
          out << " " << f.at("id").get<std::string>() << (f.at("line").is_null() ? "" : ":" + f.at("line").dump());
        out << " }";
      }
      out << "\n";
    }
  }
  for (const json& d : report.at("diagnostics")) {
    const bool hasLine = d.at("line").is_number() && d.at("line").get<int>() > 0;
    out << "  " << d.value("severity", "") << (hasLine ? " line " + number(d.at("line")) : std::string()) << ": "
        << d.value("message", "") << "\n";
  }
  return out.str();
}

/// The criteria that did not pass, by id ("position, specular").
std::string failingCriteria(const json& report) {
  std::string ids;
  for (const json& c : report.at("criteria"))
    if (!c.at("passed").get<bool>()) ids += (ids.empty() ? "" : ", ") + c.at("id").get<std::string>();
  return ids;
}

/// The diagnosis in one line: the fault ids of every explanation ("l-not-normalised | no-ambient"), "unexplained"
/// when no fault set explains the outputs, empty when the outputs are right or there was no diagnosis.
std::string diagnosisLine(const json& report) {
  if (!report.contains("diagnosis") || report.at("diagnosis").is_null()) return "";
  std::string line;
  for (const char* output : {"colour", "position"}) {
    const json& d = report.at("diagnosis").at(output);
    if (d.at("correct").get<bool>()) continue;
    std::string sets;
    for (const json& m : d.at("matches")) {
      std::string ids;
      for (const json& f : m.at("faults")) ids += (ids.empty() ? "" : "+") + f.at("id").get<std::string>();
      sets += (sets.empty() ? "" : " | ") + ids;
    }
    line += (line.empty() ? "" : "; ") + (d.at("explained").get<bool>() ? sets : std::string("unexplained"));
  }
  return line;
}

class StressCheck : public testing::TestWithParam<StressShader> {};

TEST_P(StressCheck, GetsWhatItsLabelDeserves) {
  const StressShader& shader = GetParam();
  const CliRun run = runGrader("check " + shellQuote((stressFolder() / shader.path).string()) + " --rubric " +
                               shellQuote(rubricArgument(shader.rubric)) + " --format json");
  const json report = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "exit " << run.exitCode << ", not JSON:\n"
                                      << run.out.substr(0, 2000) << run.err.substr(0, 2000);
  ASSERT_TRUE(report.contains("verdict") && report.contains("points") && report.contains("maxPoints"))
      << run.out.substr(0, 2000);
  const std::string verdict = report.at("verdict").get<std::string>();
  const double points = report.at("points").get<double>();
  const double total = report.at("maxPoints").get<double>();
  RecordProperty("verdict", verdict);
  RecordProperty("points", number(report.at("points")) + "/" + number(report.at("maxPoints")));
  RecordProperty("failing", failingCriteria(report));
  RecordProperty("diagnosis", diagnosisLine(report));
  RecordProperty("summary", report.value("summary", ""));

  const std::string header = shader.path + " (" + shader.style + ", rubric " + shader.rubric + ")";
  // A faulty shader compiles (every file of the set does) and is graded: its points are the student's own.
  const bool warnedOfTheNames = std::any_of(report.at("diagnostics").begin(), report.at("diagnostics").end(), [](const json& d) {
    return d.value("severity", "") == "warning" && d.value("message", "").find("mixed up") != std::string::npos;
  });
  const bool deserved = shader.correct         ? verdict == "passed" && points == total
                        : shader.namesDisagree ? verdict == "passed" && points == total && warnedOfTheNames
                                               : report.value("graded", false) && verdict != "compile-error" && points < total;
  const char* ignoreToday = std::getenv("GRADER_STRESS_IGNORE_TODAY");
  if (!shader.today.empty() && !(ignoreToday && std::string(ignoreToday) == "1")) {
    if (!deserved) GTEST_SKIP() << "open (issue 11, today.tsv): " << header << " gets\n" << describe(report);
    ADD_FAILURE() << header << " now gets what its label deserves (" << verdict << ", " << number(report.at("points"))
                  << "/" << number(report.at("maxPoints")) << "): delete its row in tests/binding-stress/today.tsv";
    return;
  }
  if (shader.correct) {
    EXPECT_TRUE(deserved) << header << " is correct and must get full marks; it got\n" << describe(report);
  } else if (shader.namesDisagree) {
    EXPECT_TRUE(deserved) << header << " uses its variables as a correct shader would, against what their names say ("
                          << shader.mistakes << "): it must get full marks and a warning that the names say "
                          << "otherwise; it got\n" << describe(report);
  } else {
    EXPECT_TRUE(deserved) << header << " has " << shader.mistakes << " and must lose points; it got\n" << describe(report);
  }
}

std::string nameOfParam(const testing::TestParamInfo<StressShader>& param) { return testNameOf(param.param); }

INSTANTIATE_TEST_SUITE_P(StressSet, StressCheck, testing::ValuesIn(stressShaders()),
                         nameOfParam);

// The set's shape, as issue 11 and its task ask for it.
TEST(StressSetShape, HoldsEnoughDistinctShadersInTheirFolders) {
  const std::vector<StressShader> shaders = stressShaders();
  int correct = 0, faulty = 0;
  std::set<std::string> styles;    // of correct shaders: each a style of its own
  std::set<std::string> variants;  // of faulty ones: a style and its mistakes
  for (const StressShader& s : shaders) {
    if (s.correct) EXPECT_TRUE(styles.insert(s.style).second) << "two correct shaders have the style '" << s.style << "'";
    else EXPECT_TRUE(variants.insert(s.style + " / " + s.mistakes).second) << "two faulty shaders are '" << s.style << "' with " << s.mistakes;
    if (s.path.starts_with("correct/")) {
      ++correct;
      EXPECT_TRUE(s.correct) << s.path;
      EXPECT_EQ(s.rubric, "builtin:lab-3.1-phong") << s.path << ": correct/ is graded with the default rubric";
    } else if (s.path.starts_with("faulty/")) {
      ++faulty;
      EXPECT_FALSE(s.correct) << s.path;
    } else if (s.path.starts_with("correct-other-rubrics/")) {
      // correct-other-rubrics/<rubric id>/: graded with rubrics/<rubric id>.toml.
      const std::string id = fs::path(s.path).parent_path().filename().string();
      EXPECT_TRUE(s.correct) << s.path;
      EXPECT_EQ(s.rubric, "rubrics/" + id + ".toml") << s.path;
    } else {
      ADD_FAILURE() << s.path << " is in no folder of the set";
    }
  }
  EXPECT_GE(correct, 70);
  EXPECT_GE(faulty, 25);
}

}  // namespace
}  // namespace grader::stress
