// The hostile-input corpus: shaders built to hang, crash or confuse the grader, each run through the real CLI
// (`grader check PATH --timeout 2 --format json`) with the verdict, the message the student sees and a time
// bound measured on the 2-core build machine; then the whole corpus as one class (`grader grade`).
// Whatever the input, the grader must end with a clear verdict: exit code 0, 1 or 2, never a signal, never an
// "internal error". Small cases are files under tests/hostile/cases/; big or binary ones are made at test
// time. tests/hostile/README.md holds the corpus table. A case marked `// BUG:` expects what a user SHOULD
// see and is skipped (after the no-crash, no-hang checks) until the grader is fixed.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "tests/e2e/cli_runner.h"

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

const fs::path kCaseFiles = fs::path(GRADER_SOURCE_DIR) / "tests" / "hostile" / "cases";
/// The correct sample shader: the base of every case that needs an otherwise valid shader.
const fs::path kCorrectShader = fs::path(GRADER_SOURCE_DIR) / "submissions-sample" / "alba-phong-skeleton" /
                                "Lab3-Illuminacio" / "shaders" / "basicLlumShader.vert";

/// The wall-clock limit every case is graded under (`--timeout 2`), and the bounds the cases must end within:
/// a hanging shader is killed at the limit, so 6 s leaves 4 s for the worker's start and the report.
constexpr int kTimeoutSeconds = 2;
constexpr double kHangBoundSeconds = 6.0;
/// Every other case was measured at 0.01 to 0.55 s (two fuzzers sharing the 2 cores); 3 s leaves room.
constexpr double kQuickBoundSeconds = 3.0;

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeFile(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string correctShader() {
  return readFile(kCorrectShader);
}

/// `text` with its one occurrence of `what` replaced; the case generators rely on the sample's exact lines.
std::string replaceOnce(std::string text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos || text.find(what, at + 1) != std::string::npos) {
    ADD_FAILURE() << "the sample shader no longer holds exactly one '" << what << "'";
    return text;
  }
  return text.replace(at, what.size(), with);
}

const std::string kPositionLine = "    gl_Position = proj * view * TG * vec4 (vertex, 1.0);";
const std::string kColourLine = "    fcolor = Phong(NormSCO, L, vertexSCO);\n";

/// The sample with one expression of `terms` terms feeding gl_Position (so the compilers cannot drop it).
std::string hugeExpression(int terms) {
  std::string sum = "vertex.x";
  sum.reserve(static_cast<std::size_t>(terms) * 11);
  for (int i = 1; i < terms; ++i) sum += " + vertex.x";
  return replaceOnce(
      correctShader(), kPositionLine,
      "    float big = " + sum + ";\n    gl_Position = proj * view * TG * vec4 (vertex, 1.0 + 0.0 * big);");
}

std::string randomBytes(unsigned seed, std::size_t count, int lowest) {
  std::mt19937 generator(seed);
  std::uniform_int_distribution<int> byte(lowest, 255);
  std::string bytes(count, '\0');
  for (char& c : bytes) c = static_cast<char>(byte(generator));
  return bytes;
}

/// Makes a case's submission: writes (or links, or leaves out) the file at `shader`, which is
/// <student folder>/shaders/basicLlumShader.vert (the folder shaders/ exists).
using MakeSubmission = std::function<void(const fs::path& shader)>;

MakeSubmission committed(const std::string& caseFile) {
  return [caseFile](const fs::path& shader) { fs::copy_file(kCaseFiles / caseFile, shader); };
}

MakeSubmission generated(std::function<std::string()> bytes) {
  return [bytes = std::move(bytes)](const fs::path& shader) { writeFile(shader, bytes()); };
}

/// What `grader check` is given: the shader file itself, or the student's folder (the shader is located).
enum class Checked { Shader, Folder };

struct HostileCase {
  std::string name = "";  ///< kebab-case, as in the README table; the test name has '_' for '-'
  MakeSubmission make = nullptr;
  Checked checked = Checked::Shader;
  std::string verdict = "";
  int exitCode = 0;
  std::string message =
      "";  ///< a substring of what the student sees (summary, diagnostics, hints, explanations)
  double measuredSeconds = 0;  ///< wall time of `grader check` measured on the build machine (README table)
  double boundSeconds = kQuickBoundSeconds;
  std::string mustNotSee = "";  ///< text the student must not see (empty: nothing)
  std::string bug = "";  ///< non-empty: a grader bug; the expectation above is what the user SHOULD see
  /// The case's time is near the limit: on a loaded machine it is stopped instead (verdict timed-out).
  bool mayTimeOut = false;
};

/// Test output names a case by its name, not its bytes.
void PrintTo(const HostileCase& hostileCase, std::ostream* out) {
  *out << hostileCase.name;
}

const std::string kTimedOutMessage = "took longer than 2 s while the GL ran it";

/// Whether `verdict` is the case's, or the timed-out a case near the limit gets on a loaded machine.
bool isExpectedVerdict(const HostileCase& c, const std::string& verdict) {
  return verdict == c.verdict || (c.mayTimeOut && verdict == "timed-out");
}

std::vector<HostileCase> hostileCases() {
  const std::string passed = "every criterion passed";
  const auto missing = [](const std::string& role, const std::string& file) {
    return HostileCase{.name = file.substr(0, file.size() - 5),
                       .make = committed(file),
                       .verdict = "interface-error",
                       .exitCode = 1,
                       .message = "your shader has no " + role,
                       .measuredSeconds = 0.10};  // measured 0.09 to 0.10 s
  };
  std::vector<HostileCase> cases = {
      // Loops and sizes that hang or crash a compiler.
      // while (TG[3][3] > 0.0): llvmpipe caps a loop at ~65535 iterations per invocation, so the shader
      // ends and passes, in 0.88 s alone; graded beside others (the class test) it took over 2 s: timed out.
      {.name = "infinite-loop",
       .make = committed("infinite-loop.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .measuredSeconds = 0.88,
       .boundSeconds = kHangBoundSeconds,
       .mayTimeOut = true},
      // Mesa drops everything after `while (true)` without a break; the harness's transform-feedback link error
      // ("Transform feedback varying gl_Position undeclared.") is told in the student's terms.
      {.name = "infinite-loop-literal",
       .make = committed("infinite-loop-literal.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "never ends",
       .measuredSeconds = 0.08,
       .mustNotSee = "Transform feedback"},
      {.name = "huge-loop",  // 10^9 iterations with a constant bound: not capped
       .make = committed("huge-loop.vert"),
       .verdict = "timed-out",
       .exitCode = 2,
       .message = kTimedOutMessage,
       .measuredSeconds = 2.02,
       .boundSeconds = kHangBoundSeconds},
      {.name = "fragment-loop",  // a correct .vert beside a .frag looping 10^9 times per pixel: only the
                                 // .vert is graded
       .make =
           [](const fs::path& shader) {
             fs::copy_file(kCorrectShader, shader);
             fs::copy_file(kCaseFiles / "fragment-loop.frag", shader.parent_path() / "basicLlumShader.frag");
           },
       .checked = Checked::Folder,
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .measuredSeconds = 0.38},
      {.name = "big-local-array",
       .make = committed("big-local-array.vert"),
       .verdict = "timed-out",
       .exitCode = 2,
       .message = kTimedOutMessage,
       .measuredSeconds = 2.04,
       .boundSeconds = kHangBoundSeconds},
      {.name = "huge-uniform-array",  // uniform float pad[100000000]
       .make = committed("huge-uniform-array.vert"),
       .verdict = "timed-out",
       .exitCode = 2,
       .message = "took longer than 2 s while the GL compiled it",
       .measuredSeconds = 2.09,
       .boundSeconds = kHangBoundSeconds},
      {.name = "macro-bomb",  // 40 macros, each twice the one before: 2^40 tokens
       .make = committed("macro-bomb.vert"),
       .verdict = "timed-out",
       .exitCode = 2,
       .message = "took longer than 2 s while glslang checked it",
       .measuredSeconds = 2.06,
       .boundSeconds = kHangBoundSeconds},
      {.name = "expression-20000-terms",
       .make = generated([] { return hugeExpression(20000); }),
       .verdict = "crashed",
       .exitCode = 2,
       .message = "the GL compiler crashed on your shader while the GL compiled it",
       .measuredSeconds = 0.24},
      {.name = "expression-65000-terms",
       .make = generated([] { return hugeExpression(65000); }),
       .verdict = "crashed",
       .exitCode = 2,
       .message = "glslang (the shader checker) crashed on your shader",
       .measuredSeconds = 0.26},
      {.name = "parentheses-100000",
       .make = generated([] {
         return replaceOnce(correctShader(), kPositionLine,
                            "    gl_Position = proj * view * TG * vec4 (vertex, " + std::string(100000, '(') +
                                "1.0" + std::string(100000, ')') + ");");
       }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "too deep",
       .measuredSeconds = 0.11},  // glslang's parser runs out of stack ("memory exhausted"): a hint says why
      {.name = "nested-blocks-5000",
       .make = generated([] {
         return replaceOnce(correctShader(), "void main()\n{\n",
                            "void main()\n{\n" + std::string(5000, '{') + std::string(5000, '}') + "\n");
       }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "too deep",
       .measuredSeconds = 0.12},

      // Files that are not shaders.
      {.name = "ten-megabytes",
       .make = generated([] { return correctShader() + "//" + std::string(10 * 1024 * 1024, 'x') + "\n"; }),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is too large to be a shader",
       .measuredSeconds = 0.06,
       .mustNotSee = "(1048577 bytes"},
      {.name = "empty",
       .make = committed("empty.vert"),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is empty: there is no shader to grade",
       .measuredSeconds = 0.07},
      {.name = "whitespace-only",
       .make = generated([] { return std::string("\n\n   \t\n"); }),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "holds only blank lines and spaces",
       .measuredSeconds = 0.06},
      {.name = "version-only",
       .make = committed("version-only.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "Missing entry point",
       .measuredSeconds = 0.10},
      {.name = "elf-binary",
       .make = [](const fs::path& shader) { fs::copy_file("/bin/true", shader); },
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is not a text file (it holds a NUL byte at line 1)",
       .measuredSeconds = 0.06},
      {.name = "random-bytes",
       .make = generated([] { return randomBytes(1, 4096, 0); }),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is not a text file",
       .measuredSeconds = 0.06},
      {.name = "random-bytes-without-nul",  // read as Latin-1, then rejected by glslang
       .make = generated([] { return randomBytes(2, 4096, 1); }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "it was read as Latin-1",
       .measuredSeconds = 0.09},

      // Encodings and line ends: graded normally.
      {.name = "latin1-comments",
       .make = generated(
           [] { return replaceOnce(correctShader(), "focus de llum", "focus de llum (il\xb7lumina\xf3)"); }),
       .verdict = "passed",
       .exitCode = 0,
       .message = "is not UTF-8 text (line 15 holds bytes that are not UTF-8): it was read as Latin-1",
       .measuredSeconds = 0.40},
      {.name = "utf8-bom",
       .make = generated([] { return "\xef\xbb\xbf" + correctShader(); }),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .measuredSeconds = 0.41},
      {.name = "crlf-line-ends",
       .make = generated([] {
         std::string crlf;
         for (char c : correctShader()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
         return crlf;
       }),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .measuredSeconds = 0.40},
      {.name = "one-megabyte-comment",  // 12500 comment lines of 80 bytes, under the 1 MiB limit
       .make = generated([] {
         std::string comment = "/*\n";
         for (int i = 0; i < 12500; ++i) comment += std::string(79, 'c') + "\n";
         return replaceOnce(correctShader(), "#version 330 core\n", "#version 330 core\n" + comment + "*/\n");
       }),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .measuredSeconds = 0.55},
      {.name =
           "long-line",  // 500000 spaces, then an error on the same line (its text report: see HostileText)
       .make = generated([] {
         return replaceOnce(correctShader(), kColourLine,
                            kColourLine + std::string(500000, ' ') + "fcolor = 1;\n");
       }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "cannot convert from ' const int' to ' smooth out 3-component vector of float'",
       .measuredSeconds = 0.12},

      // What GLSL forbids, or glslang does not offer.
      {.name = "recursion",
       .make = committed("recursion.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "Recursion detected",
       .measuredSeconds = 0.10},
      {.name = "include",
       .make = committed("include.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "'#include' : required extension not requested: GL_GOOGLE_include_directive",
       .measuredSeconds = 0.10},
      {.name = "unknown-extension-require",
       .make = committed("unknown-extension-require.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "'#extension' : extension not supported: GL_GRADER_teleport",
       .measuredSeconds = 0.13},
      {.name = "unknown-extension-warn",  // `: warn`: glslang's warning, then graded
       .make = committed("unknown-extension-warn.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = "'#extension' : extension not supported: GL_GRADER_teleport",
       .measuredSeconds = 0.41},
      {.name = "no-main",
       .make = committed("no-main.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "Missing entry point",
       .measuredSeconds = 0.11},
      {.name = "fragment-shader",
       .make = committed("fragment-shader.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "'discard' : not supported in this stage: vertex",
       .measuredSeconds = 0.10},
      {.name = "line-directive-huge",  // #line 2000000000, then an error
       .make = committed("line-directive-huge.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "at line 2000000008",
       .measuredSeconds = 0.11,
       .mustNotSee = "line-directive-huge.vert:2000000008:"},

      // The interface the harness needs (default rubric).
      missing("vertex position input", "missing-vertex.vert"),
      missing("vertex normal input", "missing-normal.vert"),
      missing("ambient material colour input", "missing-matamb.vert"),
      missing("diffuse material colour input", "missing-matdiff.vert"),
      missing("projection matrix uniform", "missing-proj.vert"),
      missing("view matrix uniform", "missing-view.vert"),
      missing("model transform (TG) uniform", "missing-tg.vert"),
      missing("light position", "missing-posfocus.vert"),
      missing("light colour", "missing-colfocus.vert"),
      missing("ambient light colour", "missing-llumambient.vert"),
      missing("output colour", "missing-fcolor.vert"),
      {.name = "light-as-constant",  // const vec3 posFocus: graded with the student's value, as documented
       .make = committed("light-as-constant.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = "the light position is the constant 'posFocus' in your shader",
       .measuredSeconds = 0.39},
      {.name = "wrong-type-tg",
       .make = committed("wrong-type-tg.vert"),
       .verdict = "interface-error",
       .exitCode = 1,
       .message = "'TG' (the model transform (TG) uniform) is a vec3, but the harness needs a mat4",
       .measuredSeconds = 0.09},

      // Outputs that are not numbers, or not written.
      {.name = "nan-colour",  // fcolor = vec3(0.0 / 0.0)
       .make = committed("nan-colour.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "colour is NaN or infinite at 1516 of 1516 vertices",
       .measuredSeconds = 0.32,
       .mustNotSee = "colour off by 0 on"},
      {.name = "infinite-colour",  // fcolor = vec3(1.0 / 0.0)
       .make = committed("infinite-colour.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "colour is NaN or infinite at 1516 of 1516 vertices",
       .measuredSeconds = 0.33},
      {.name = "division-by-zero",  // Phong(...) / (matshin - matshin)
       .make = committed("division-by-zero.vert"),
       .verdict = "failed",
       .exitCode = 1,
       // llvmpipe's division by a zero computed at run time leaves finite values here (the captured colours
       // hold no NaN or infinity): they are graded as colours, clamped like any other.
       .message = "colour off by 1 on the sphere",
       .measuredSeconds = 0.34},
      {.name = "nan-position",  // gl_Position = ... * (0.0 / 0.0)
       .make = committed("nan-position.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "gl_Position is NaN or infinite at 1516 of 1516 vertices",
       .measuredSeconds = 0.34,
       .mustNotSee = "relative error inf"},
      {.name = "no-colour-write",
       .make = committed("no-colour-write.vert"),
       .verdict = "interface-error",
       .exitCode = 1,
       .message = "never sets fcolor",
       .measuredSeconds = 0.11,
       .mustNotSee = "Transform feedback"},
      {.name = "no-position-write",
       .make = committed("no-position-write.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "never sets gl_Position: a vertex shader must write it in main()",
       .measuredSeconds = 0.14},

      // Paths.
      {.name = "symlink-to-etc-passwd",  // shaders/basicLlumShader.vert -> /etc/passwd, the folder is checked
       .make = [](const fs::path& shader) { fs::create_symlink("/etc/passwd", shader); },
       .checked = Checked::Folder,
       .verdict = "no-shader",
       .exitCode = 2,
       .message = "symbolic link",
       .measuredSeconds = 0.04,
       .mustNotSee = "root:"},
      {.name = "fifo",  // a named pipe given as the shader: must not block on open or read
       .make = [](const fs::path& shader) { ASSERT_EQ(::mkfifo(shader.c_str(), 0600), 0); },
       .verdict = "no-shader",
       .exitCode = 2,
       .message = "is neither a file nor a folder",
       .measuredSeconds = 0.01},
      {.name = "nonexistent-path",
       .make = [](const fs::path&) {},
       .verdict = "no-shader",
       .exitCode = 2,
       .message = "no such file or folder: ",
       .measuredSeconds = 0.01},
  };
  return cases;
}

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

/// A folder of its own under the temporary folder, removed at the end.
class TempFolder {
 public:
  explicit TempFolder(const std::string& purpose)
      : path_(fs::temp_directory_path() / ("hostile-" + purpose + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Makes `hostileCase`'s student folder `student`, with its file at shaders/basicLlumShader.vert; returns
/// the path `grader check` is given.
fs::path makeStudent(const HostileCase& hostileCase, const fs::path& student) {
  fs::create_directories(student / "shaders");
  const fs::path shader = student / "shaders" / "basicLlumShader.vert";
  hostileCase.make(shader);
  return hostileCase.checked == Checked::Folder ? student : shader;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class HostileCheck : public testing::TestWithParam<HostileCase> {};

TEST_P(HostileCheck, EndsWithItsVerdictInTime) {
  const HostileCase& c = GetParam();
  TempFolder dir(c.name);
  const fs::path checked = makeStudent(c, dir.path() / c.name);

  const auto start = std::chrono::steady_clock::now();
  const CliRun run = runGrader("check " + shellQuote(checked.string()) + " --timeout " +
                               std::to_string(kTimeoutSeconds) + " --format json");
  const double seconds = secondsSince(start);

  // Whatever the shader: no crash, no hang, a report.
  expectCleanEnd(run);
  EXPECT_LT(seconds, c.boundSeconds) << "measured " << c.measuredSeconds << " s on the build machine";
  const json report = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "not JSON:\n" << run.out.substr(0, 2000);
  ASSERT_TRUE(report.contains("verdict")) << run.out.substr(0, 2000);
  const std::string verdict = report.at("verdict").get<std::string>();
  const std::string seen = studentVisibleText(report);
  RecordProperty("verdict", verdict);
  RecordProperty("seconds", std::to_string(seconds));

  if (!c.bug.empty()) {
    GTEST_SKIP() << "BUG: " << c.bug << "\n  today: exit " << run.exitCode << ", verdict " << verdict << ": "
                 << report.value("summary", "");
  }
  if (c.mayTimeOut && verdict == "timed-out") {
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_THAT(seen, HasSubstr(kTimedOutMessage));
    return;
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

CliRun checkAsText(const fs::path& file) {
  return runGrader("check " + shellQuote(file.string()) + " --timeout " + std::to_string(kTimeoutSeconds));
}

const HostileCase& caseNamed(const std::string& name) {
  static const std::vector<HostileCase> cases = hostileCases();
  for (const HostileCase& c : cases)
    if (c.name == name) return c;
  throw std::runtime_error("no hostile case " + name);
}

TEST(HostileText, AnEmptyFileSaysSo) {
  TempFolder dir("text-empty");
  const CliRun run = checkAsText(makeStudent(caseNamed("empty"), dir.path() / "empty"));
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
  const CliRun run = checkAsText(makeStudent(caseNamed("big-local-array"), dir.path() / "hang"));
  EXPECT_LT(secondsSince(start), kHangBoundSeconds);
  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.out,
              HasSubstr("verdict: timed-out: your shader took longer than 2 s while the GL ran it: look for "
                        "loops that run very long, huge local arrays or macros that expand without end"));
}

TEST(HostileText, ACrashOfTheGlCompilerIsNamed) {
  TempFolder dir("text-crash");
  const CliRun run = checkAsText(makeStudent(caseNamed("expression-20000-terms"), dir.path() / "crash"));
  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.out,
              HasSubstr("verdict: crashed: the GL compiler crashed on your shader while the GL compiled it"));
}

TEST(HostileText, AVeryLongLineIsShownShortened) {
  TempFolder dir("text-long-line");
  const CliRun run = checkAsText(makeStudent(caseNamed("long-line"), dir.path() / "long"));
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
    fs::copy_file(kCorrectShader, classFolder / correct / "shaders" / "basicLlumShader.vert");
  }
  const fs::path out = dir.path() / "out";

  const auto start = std::chrono::steady_clock::now();
  const CliRun run =
      runGrader("grade " + shellQuote(classFolder.string()) + " --out " + shellQuote(out.string()) +
                " --timeout " + std::to_string(kTimeoutSeconds) + " --workers 2");
  const double seconds = secondsSince(start);

  expectCleanEnd(run);
  EXPECT_EQ(run.exitCode, 2) << "some students could not be graded (timed out, crashed, no shader)";
  EXPECT_LT(seconds, 22.0) << "measured 8.5 to 10.8 s for these 54 students on the build machine";
  RecordProperty("seconds", std::to_string(seconds));

  const std::string gradebook = readFile(out / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("\ncorrect-a,correct-a,10.00,10.00,now,"));
  EXPECT_THAT(gradebook, HasSubstr("\ncorrect-b,correct-b,10.00,10.00,now,"));

  const json results = json::parse(readFile(out / "results.json"), nullptr, false);
  ASSERT_FALSE(results.is_discarded());
  std::map<std::string, std::vector<std::string>> verdicts;  // student id -> every verdict recorded for it
  for (const json& student : results.at("students"))
    verdicts[student.at("id").get<std::string>()].push_back(student.at("verdict").get<std::string>());
  EXPECT_EQ(verdicts.size(), cases.size() + 2);
  for (const HostileCase& c : cases) {
    ASSERT_EQ(verdicts[c.name].size(), 1u) << c.name << " must be graded exactly once";
    // A case with a bug is expected to change verdict once fixed (no-colour-write); the others must agree
    // with `grader check`.
    if (c.bug.empty()) {
      EXPECT_TRUE(isExpectedVerdict(c, verdicts[c.name][0])) << c.name << ": " << verdicts[c.name][0];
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
              HasSubstr("took longer than 2 s while glslang checked it"));
}

}  // namespace
}  // namespace grader::hostile
