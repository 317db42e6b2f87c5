// The hostile-input corpus (corpus.h) through the real CLI: each case with `grader check PATH --timeout T
// --format json`, T its processor-time budget, then the whole corpus as one class (`grader grade`). Whatever the
// input, the grader must end with a clear verdict: exit code 0, 1 or 2, never a signal, never an "internal
// error". The tests assert verdicts and messages, never speed: a time bound here is only a hang guard, far
// above the budget the case runs under; bench/hostile_bench reports each case's time. A case marked `// BUG:`
// expects what a user SHOULD see and is skipped (after the no-crash, no-hang checks) until the grader is fixed.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grader/sandbox/worker_process.h"
#include "tests/e2e/cli_runner.h"
#include "tests/hostile/corpus.h"

namespace grader::hostile {
namespace {

namespace fs = std::filesystem;
using e2e::CliRun;
using e2e::runGrader;
using e2e::shellQuote;
using nlohmann::json;
using testing::AnyOf;
using testing::HasSubstr;
using testing::Not;

/// Sanitizer builds run the grader and its worker several times slower (our code only: Mesa's and glslang's
/// are not instrumented); their hang guards are this much longer.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSanitizerSlowdown = 3.0;
#else
constexpr double kSanitizerSlowdown = 1.0;
#endif

/// A hang guard for a run under `budgetSeconds` of processor time: above the grader's own wall-clock guard for
/// that budget (which a starved machine may reach: the job is then the machine's fault, not a hang), plus the
/// start-up and report of a worker, times the sanitizer slowdown.
constexpr double kStartAllowanceSeconds = 30.0;
double hangGuardSeconds(double budgetSeconds) {
  return kSanitizerSlowdown * (sandbox::wallGuardSeconds(budgetSeconds) + kStartAllowanceSeconds);
}

std::string budgetOption(int seconds) { return " --timeout " + std::to_string(seconds); }

/// Everything of a `grader-result/1` document the student reads: the summary, the diagnostics and their
/// hints, the criteria's and the checks' explanations; one per line.
std::string studentVisibleText(const json& report) {
  std::string text = report.value("summary", "") + "\n";
  for (const char* list : {"diagnostics", "criteria", "checks"}) {
    if (!report.contains(list)) continue;
    for (const json& item : report.at(list)) {
      for (const char* field : {"message", "hint", "explanation"}) {
        if (item.contains(field) && item.at(field).is_string())
          text += item.at(field).get<std::string>() + "\n";
      }
    }
  }
  return text;
}

/// The grader ran to its end: no signal, no exec failure (127), no usage error (3), no crash text.
void expectCleanEnd(const CliRun& run) {
  EXPECT_THAT(run.exitCode, AnyOf(0, 1, 2)) << "the grader was killed by a signal or did not start\n"
                                            << run.err;
  for (const char* crashText : {"internal error", "terminate called", "Segmentation fault", "Aborted",
                                "stack trace", "#0 ", "AddressSanitizer"}) {
    EXPECT_THAT(run.err, Not(HasSubstr(crashText))) << run.err;
  }
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class HostileCheck : public testing::TestWithParam<HostileCase> {};

TEST_P(HostileCheck, EndsWithItsVerdict) {
  const HostileCase& c = GetParam();
  TempFolder dir(c.name);
  const fs::path checked = makeStudent(c, dir.path() / c.name);

  const auto start = std::chrono::steady_clock::now();
  const CliRun run =
      runGrader("check " + shellQuote(checked.string()) + budgetOption(c.timeoutSeconds) + " --format json");
  const double seconds = secondsSince(start);

  // Whatever the shader: no crash, no hang, a report.
  expectCleanEnd(run);
  EXPECT_LT(seconds, hangGuardSeconds(c.timeoutSeconds)) << "the grader hung";
  const json report = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "not JSON:\n" << run.out.substr(0, 2000);
  ASSERT_TRUE(report.contains("verdict")) << run.out.substr(0, 2000);
  const std::string verdict = report.at("verdict").get<std::string>();
  const std::string seen = studentVisibleText(report);
  RecordProperty("verdict", verdict);

  if (!c.bug.empty()) {
    GTEST_SKIP() << "BUG: " << c.bug << "\n  today: exit " << run.exitCode << ", verdict " << verdict << ": "
                 << report.value("summary", "");
  }
  EXPECT_EQ(verdict, c.verdict) << seen;
  EXPECT_EQ(run.exitCode, c.exitCode);
  EXPECT_THAT(seen, HasSubstr(c.message));
  if (!c.mustNotSee.empty()) {
    EXPECT_THAT(seen, Not(HasSubstr(c.mustNotSee)));
  }
}

std::string testName(const testing::TestParamInfo<HostileCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name) ch = ch == '-' ? '_' : ch;
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileCheck, testing::ValuesIn(hostileCases()), testName);

// The human report, as a student reads it in a terminal.

CliRun checkAsText(const HostileCase& c, const fs::path& student) {
  return runGrader("check " + shellQuote(makeStudent(c, student).string()) + budgetOption(c.timeoutSeconds));
}

TEST(HostileText, AnEmptyFileSaysSo) {
  TempFolder dir("text-empty");
  const CliRun run = checkAsText(caseNamed("empty"), dir.path() / "empty");
  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_THAT(
      run.out,
      HasSubstr("verdict: invalid-shader: basicLlumShader.vert is empty: there is no shader to grade"));
  EXPECT_THAT(run.out, HasSubstr("score: 0 / 10"));
}

TEST(HostileText, AHangingShaderIsStoppedAndNamed) {
  TempFolder dir("text-hang");
  const auto start = std::chrono::steady_clock::now();
  const CliRun run = checkAsText(caseNamed("big-local-array"), dir.path() / "hang");
  EXPECT_LT(secondsSince(start), hangGuardSeconds(kHangTimeoutSeconds)) << "the grader hung";
  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.out,
              HasSubstr("verdict: timed-out: your shader used more than 2 s of processor time while the GL ran "
                        "it: look for loops that run very long, huge local arrays or macros that expand without "
                        "end"));
}

TEST(HostileText, ACrashOfTheGlCompilerIsNamed) {
  TempFolder dir("text-crash");
  const CliRun run = checkAsText(caseNamed("expression-20000-terms"), dir.path() / "crash");
  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.out,
              HasSubstr("verdict: crashed: the GL compiler crashed on your shader while the GL compiled it"));
}

TEST(HostileText, AVeryLongLineIsShownShortened) {
  TempFolder dir("text-long-line");
  const CliRun run = checkAsText(caseNamed("long-line"), dir.path() / "long");
  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_THAT(run.out, HasSubstr("long-line"));
  std::size_t longest = 0;
  std::istringstream lines(run.out);
  for (std::string line; std::getline(lines, line);) longest = std::max(longest, line.size());
  // The excerpt under the error is a window of the 500000-character line, not the line.
  EXPECT_LT(longest, 300u);
  EXPECT_LT(run.out.size(), 20000u);
}

// The whole corpus as one class, beside two correct students.

TEST(HostileClass, EveryHostileStudentGetsItsVerdictAndTheCorrectOnesFullMarks) {
  TempFolder dir("class");
  const fs::path classFolder = dir.path() / "class";
  const std::vector<HostileCase> cases = hostileCases();
  for (const HostileCase& c : cases) makeStudent(c, classFolder / c.name);
  for (const char* correct : {"correct-a", "correct-b"}) {
    fs::create_directories(classFolder / correct / "shaders");
    fs::copy_file(correctShaderPath(), classFolder / correct / "shaders" / "basicLlumShader.vert");
  }
  const fs::path out = dir.path() / "out";

  // What the run may legitimately take: every student that can time out uses its budget twice (the retry), the
  // others well under a second each; the guard is the grader's own for that much processor time.
  double budgets = 0.0;
  for (const HostileCase& c : cases)
    budgets += c.verdict == "timed-out" || c.cappedLoop ? 2.0 * kClassTimeoutSeconds : 1.0;
  const auto start = std::chrono::steady_clock::now();
  const CliRun run = runGrader("grade " + shellQuote(classFolder.string()) + " --out " + shellQuote(out.string()) +
                               budgetOption(kClassTimeoutSeconds) + " --workers 2");
  EXPECT_LT(secondsSince(start), hangGuardSeconds(budgets)) << "the grader hung";

  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 2) << "some students could not be graded (timed out, crashed, no shader)";

  const std::string gradebook = readFile(out / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("\ncorrect-a,correct-a,10.00,10.00,now,"));
  EXPECT_THAT(gradebook, HasSubstr("\ncorrect-b,correct-b,10.00,10.00,now,"));

  const json results = json::parse(readFile(out / "results.json"), nullptr, false);
  ASSERT_FALSE(results.is_discarded());
  std::map<std::string, std::vector<std::string>> verdicts;  // student id -> every verdict recorded for it
  for (const json& student : results.at("students"))
    verdicts[student.at("id").get<std::string>()].push_back(student.at("verdict").get<std::string>());
  EXPECT_EQ(verdicts.size(), cases.size() + 2);
  const std::string timedOutInClass = timedOutMessage(kClassTimeoutSeconds, "");
  for (const HostileCase& c : cases) {
    ASSERT_EQ(verdicts[c.name].size(), 1u) << c.name << " must be graded exactly once";
    const std::string& verdict = verdicts[c.name][0];
    // A case with a bug is expected to change verdict once fixed; the others must agree with `grader check`,
    // but for a capped loop, whose few seconds of processor time may reach the class's budget.
    if (c.bug.empty()) {
      EXPECT_TRUE(verdict == c.verdict || (c.cappedLoop && verdict == "timed-out")) << c.name << ": " << verdict;
    }
    // The retry rule: a student is timed out only after a second run, alone on an idle worker, timed out too.
    if (verdict == "timed-out") {
      const std::string report = readFile(out / "students" / c.name / "report.txt");
      EXPECT_THAT(report, HasSubstr(timedOutInClass)) << c.name;
      EXPECT_THAT(report, HasSubstr("(it was run twice, the second time alone on an idle worker)")) << c.name;
    }
  }
  EXPECT_EQ(verdicts["correct-a"], std::vector<std::string>{"passed"});
  EXPECT_EQ(verdicts["correct-b"], std::vector<std::string>{"passed"});

  // In a class, a link or a FIFO is refused by intake, and the report says which and why.
  EXPECT_THAT(readFile(out / "students" / "symlink-to-etc-passwd" / "report.txt"),
              HasSubstr("ignored the symbolic link 'shaders/basicLlumShader.vert' -> '/etc/passwd'"));
  EXPECT_THAT(readFile(out / "students" / "fifo" / "report.txt"),
              HasSubstr("it is not a regular file (a device file, FIFO or socket)"));
  EXPECT_THAT(readFile(out / "students" / "macro-bomb" / "report.txt"),
              HasSubstr(timedOutMessage(kClassTimeoutSeconds, "glslang checked it")));
}

}  // namespace
}  // namespace grader::hostile
