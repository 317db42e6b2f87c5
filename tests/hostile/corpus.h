#pragma once
// The hostile-input corpus: shaders built to hang, crash or confuse the grader, and what a student must see for
// each. Shared by the tests (tests/hostile/hostile_test.cpp: verdicts and messages, never speed) and the
// benchmark (bench/hostile_bench.cpp: each case's time, as medians). tests/hostile/README.md holds the table.
//
// Budgets, not speeds. A case is graded under a processor-time budget it cannot be near: the cases expected to
// time out need many times kHangTimeoutSeconds of processor time (measured alone on the build machine: 13 s and
// more), every other case needs a small fraction of kRoomyTimeoutSeconds (3 s at most). Processor time is what
// the grader's budget counts, so the machine's load changes no verdict.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace grader::hostile {

/// The budget of the cases that must time out, and of every other case (`grader check --timeout`).
constexpr int kHangTimeoutSeconds = 2;
constexpr int kRoomyTimeoutSeconds = 20;
/// The budget of the whole corpus graded as one class (one --timeout for every student): the capped loops
/// (1.5 to 3.5 s) may reach it, and then get timed-out as rightly as passed.
constexpr int kClassTimeoutSeconds = 4;

/// Writes (or links, or leaves out) a case's file at `shader`: <student folder>/shaders/basicLlumShader.vert,
/// the folder shaders/ existing.
using MakeSubmission = std::function<void(const std::filesystem::path& shader)>;

/// What `grader check` is given: the shader file itself, or the student's folder (the shader is located).
enum class Checked { Shader, Folder };

struct HostileCase {
  std::string name = "";  ///< kebab-case, as in the README table; the test name has '_' for '-'
  MakeSubmission make = nullptr;
  Checked checked = Checked::Shader;
  int timeoutSeconds = kRoomyTimeoutSeconds;  ///< the processor-time budget `check` runs it under
  std::string verdict = "";
  int exitCode = 0;
  /// A substring of what the student sees (summary, diagnostics, hints, explanations).
  std::string message = "";
  std::string mustNotSee = "";  ///< text the student must not see (empty: nothing)
  std::string bug = "";  ///< non-empty: a grader bug; the expectation above is what the user SHOULD see
  /// An llvmpipe-capped loop (~65535 iterations per invocation): it ends, after a few seconds of processor
  /// time, so under a budget of that order (the class test's) timed-out is as right as its verdict.
  bool cappedLoop = false;
};

/// Test output names a case by its name, not its bytes.
void PrintTo(const HostileCase& hostileCase, std::ostream* out);

/// Every case of the corpus, in the README table's order.
std::vector<HostileCase> hostileCases();
const HostileCase& caseNamed(const std::string& name);

/// What a student whose shader used up `seconds` of processor time while `step` reads.
std::string timedOutMessage(int seconds, const std::string& step);

/// The correct sample shader every case that needs an otherwise valid shader starts from.
std::filesystem::path correctShaderPath();

/// Makes `hostileCase`'s student folder `student`, with its file at shaders/basicLlumShader.vert; returns the
/// path `grader check` is given.
std::filesystem::path makeStudent(const HostileCase& hostileCase, const std::filesystem::path& student);

std::string readFile(const std::filesystem::path& file);

/// A folder of its own under the temporary folder, removed at the end.
class TempFolder {
 public:
  explicit TempFolder(const std::string& purpose);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace grader::hostile
