#include "tests/hostile/corpus.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <stdexcept>

namespace grader::hostile {
namespace {

namespace fs = std::filesystem;

const fs::path kCaseFiles = fs::path(GRADER_SOURCE_DIR) / "tests" / "hostile" / "cases";
/// The correct sample shader: the base of every case that needs an otherwise valid shader.
const fs::path kCorrectShader = fs::path(GRADER_SOURCE_DIR) / "submissions-sample" / "alba-phong-skeleton" /
                                "Lab3-Illuminacio" / "shaders" / "basicLlumShader.vert";

}  // namespace

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

namespace {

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
    throw std::runtime_error("the sample shader no longer holds exactly one '" + what + "'");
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


MakeSubmission committed(const std::string& caseFile) {
  return [caseFile](const fs::path& shader) { fs::copy_file(kCaseFiles / caseFile, shader); };
}

MakeSubmission generated(std::function<std::string()> bytes) {
  return [bytes = std::move(bytes)](const fs::path& shader) { writeFile(shader, bytes()); };
}



std::string timedOut(const std::string& step) { return timedOutMessage(kHangTimeoutSeconds, step); }

}  // namespace

std::string timedOutMessage(int seconds, const std::string& step) {
  return "used more than " + std::to_string(seconds) + " s of processor time while " + step;
}

fs::path correctShaderPath() { return kCorrectShader; }

void PrintTo(const HostileCase& hostileCase, std::ostream* out) { *out << hostileCase.name; }

std::vector<HostileCase> hostileCases() {
  const std::string passed = "every criterion passed";
  // A role under a name outside the rubric's lists: found by what it does, graded as the correct shader it is.
  const auto renamed = [&passed](const std::string& file) {
    return HostileCase{.name = file.substr(0, file.size() - 5),
                       .make = committed(file),
                       .verdict = "passed",
                       .exitCode = 0,
                       .message = passed};
  };
  std::vector<HostileCase> cases = {
      // Loops and sizes that hang or crash a compiler.
      // while (TG[3][3] > 0.0): llvmpipe caps a loop at ~65535 iterations per invocation, so the shader ends
      // and passes (about 1.5 s of processor time on the build machine).
      {.name = "infinite-loop",
       .make = committed("infinite-loop.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .cappedLoop = true},
      // Mesa drops everything after `while (true)` without a break; the harness's transform-feedback link error
      // ("Transform feedback varying gl_Position undeclared.") is told in the student's terms.
      {.name = "infinite-loop-literal",
       .make = committed("infinite-loop-literal.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "never ends",
       .mustNotSee = "Transform feedback"},
      // 10^9 iterations of sin() with a constant bound: capped too, about 3 s of processor time.
      {.name = "huge-loop",
       .make = committed("huge-loop.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed,
       .cappedLoop = true},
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
       .message = passed},
      // The three that cannot finish under any budget the tests use (measured alone on the build machine with a
      // 120 s budget): LLVM runs out of memory after 43 s of processor time on the local array, the uniform
      // array is still compiling after 45 s, glslang runs out of memory after 13 s of macro expansion.
      {.name = "big-local-array",
       .make = committed("big-local-array.vert"),
       .timeoutSeconds = kHangTimeoutSeconds,
       .verdict = "timed-out",
       .exitCode = 2,
       .message = timedOut("the GL ran it")},
      {.name = "huge-uniform-array",  // uniform float pad[100000000]
       .make = committed("huge-uniform-array.vert"),
       .timeoutSeconds = kHangTimeoutSeconds,
       .verdict = "timed-out",
       .exitCode = 2,
       .message = timedOut("the GL compiled it")},
      {.name = "macro-bomb",  // 40 macros, each twice the one before: 2^40 tokens
       .make = committed("macro-bomb.vert"),
       .timeoutSeconds = kHangTimeoutSeconds,
       .verdict = "timed-out",
       .exitCode = 2,
       .message = timedOut("glslang checked it")},
      {.name = "expression-20000-terms",
       .make = generated([] { return hugeExpression(20000); }),
       .verdict = "crashed",
       .exitCode = 2,
       .message = "the GL compiler crashed on your shader while the GL compiled it"},
      {.name = "expression-65000-terms",
       .make = generated([] { return hugeExpression(65000); }),
       .verdict = "crashed",
       .exitCode = 2,
       .message = "glslang (the shader checker) crashed on your shader"},
      {.name = "parentheses-100000",
       .make = generated([] {
         return replaceOnce(correctShader(), kPositionLine,
                            "    gl_Position = proj * view * TG * vec4 (vertex, " + std::string(100000, '(') +
                                "1.0" + std::string(100000, ')') + ");");
       }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "too deep"},  // glslang's parser runs out of stack ("memory exhausted"): a hint says why
      {.name = "nested-blocks-5000",
       .make = generated([] {
         return replaceOnce(correctShader(), "void main()\n{\n",
                            "void main()\n{\n" + std::string(5000, '{') + std::string(5000, '}') + "\n");
       }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "too deep"},

      // Files that are not shaders.
      {.name = "ten-megabytes",
       .make = generated([] { return correctShader() + "//" + std::string(10 * 1024 * 1024, 'x') + "\n"; }),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is too large to be a shader",
       .mustNotSee = "(1048577 bytes"},
      {.name = "empty",
       .make = committed("empty.vert"),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is empty: there is no shader to grade"},
      {.name = "whitespace-only",
       .make = generated([] { return std::string("\n\n   \t\n"); }),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "holds only blank lines and spaces"},
      {.name = "version-only",
       .make = committed("version-only.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "Missing entry point"},
      {.name = "elf-binary",
       .make = [](const fs::path& shader) { fs::copy_file("/bin/true", shader); },
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is not a text file (it holds a NUL byte at line 1)"},
      {.name = "random-bytes",
       .make = generated([] { return randomBytes(1, 4096, 0); }),
       .verdict = "invalid-shader",
       .exitCode = 1,
       .message = "is not a text file"},
      {.name = "random-bytes-without-nul",  // read as Latin-1, then rejected by glslang
       .make = generated([] { return randomBytes(2, 4096, 1); }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "it was read as Latin-1"},

      // Encodings and line ends: graded normally.
      {.name = "latin1-comments",
       .make = generated(
           [] { return replaceOnce(correctShader(), "focus de llum", "focus de llum (il\xb7lumina\xf3)"); }),
       .verdict = "passed",
       .exitCode = 0,
       .message = "is not UTF-8 text (line 15 holds bytes that are not UTF-8): it was read as Latin-1"},
      {.name = "utf8-bom",
       .make = generated([] { return "\xef\xbb\xbf" + correctShader(); }),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed},
      {.name = "crlf-line-ends",
       .make = generated([] {
         std::string crlf;
         for (char c : correctShader()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
         return crlf;
       }),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed},
      {.name = "one-megabyte-comment",  // 12500 comment lines of 80 bytes, under the 1 MiB limit
       .make = generated([] {
         std::string comment = "/*\n";
         for (int i = 0; i < 12500; ++i) comment += std::string(79, 'c') + "\n";
         return replaceOnce(correctShader(), "#version 330 core\n", "#version 330 core\n" + comment + "*/\n");
       }),
       .verdict = "passed",
       .exitCode = 0,
       .message = passed},
      {.name =
           "long-line",  // 500000 spaces, then an error on the same line (its text report: see HostileText)
       .make = generated([] {
         return replaceOnce(correctShader(), kColourLine,
                            kColourLine + std::string(500000, ' ') + "fcolor = 1;\n");
       }),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "cannot convert from ' const int' to ' smooth out 3-component vector of float'"},

      // What GLSL forbids, or glslang does not offer.
      {.name = "recursion",
       .make = committed("recursion.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "Recursion detected"},
      {.name = "include",
       .make = committed("include.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "'#include' : required extension not requested: GL_GOOGLE_include_directive"},
      {.name = "unknown-extension-require",
       .make = committed("unknown-extension-require.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "'#extension' : extension not supported: GL_GRADER_teleport"},
      {.name = "unknown-extension-warn",  // `: warn`: glslang's warning, then graded
       .make = committed("unknown-extension-warn.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = "'#extension' : extension not supported: GL_GRADER_teleport"},
      {.name = "no-main",
       .make = committed("no-main.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "Missing entry point"},
      {.name = "fragment-shader",
       .make = committed("fragment-shader.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "'discard' : not supported in this stage: vertex"},
      {.name = "line-directive-huge",  // #line 2000000000, then an error
       .make = committed("line-directive-huge.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "at line 2000000008",
       .mustNotSee = "line-directive-huge.vert:2000000008:"},

      // The interface the harness needs (default rubric).
      renamed("renamed-vertex.vert"),
      renamed("renamed-normal.vert"),
      renamed("renamed-matamb.vert"),
      renamed("renamed-matdiff.vert"),
      renamed("renamed-proj.vert"),
      renamed("renamed-view.vert"),
      renamed("renamed-tg.vert"),
      renamed("renamed-posfocus.vert"),
      renamed("renamed-colfocus.vert"),
      renamed("renamed-llumambient.vert"),
      renamed("renamed-fcolor.vert"),
      // What the task needs and nothing of the shader can play: the message says what the shader has instead,
      // and suggests nothing the student's own program would not set.
      {.name = "no-normal-input",
       .make = committed("no-normal-input.vert"),
       .verdict = "interface-error",
       .exitCode = 1,
       .message = "your shader reads no vertex normal: the harness looks for a second `in vec3` (or vec4) besides the "
                  "position, and the shader's inputs are: in vec3 vertex, in vec3 matamb",
       .mustNotSee = "declare it"},
      {.name = "no-output-colour",
       .make = committed("no-output-colour.vert"),
       .verdict = "interface-error",
       .exitCode = 1,
       .message = "your shader writes no output colour: the harness looks for an `out vec3` (or vec4) that main() "
                  "sets, and the shader's outputs are: out float brightness"},
      {.name = "light-as-constant",  // const vec3 posFocus: graded with the student's value, as documented
       .make = committed("light-as-constant.vert"),
       .verdict = "passed",
       .exitCode = 0,
       .message = "the light position is 'posFocus' = vec3(3, 6, 6) in your shader, not a uniform the program sets"},
      // `uniform vec3 TG` used as a scale: no model transform at all, graded as the mistake it is.
      {.name = "wrong-type-tg",
       .make = committed("wrong-type-tg.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "'TG' is a vec3, so the harness cannot give it the model transform (TG) uniform (a mat4)"},

      // Outputs that are not numbers, or not written.
      {.name = "nan-colour",  // fcolor = vec3(0.0 / 0.0)
       .make = committed("nan-colour.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "colour is NaN or infinite at 1516 of 1516 vertices",
       .mustNotSee = "colour off by 0 on"},
      {.name = "infinite-colour",  // fcolor = vec3(1.0 / 0.0)
       .make = committed("infinite-colour.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "colour is NaN or infinite at 1516 of 1516 vertices"},
      {.name = "division-by-zero",  // Phong(...) / (matshin - matshin)
       .make = committed("division-by-zero.vert"),
       .verdict = "failed",
       .exitCode = 1,
       // llvmpipe's division by a zero computed at run time leaves finite values here (the captured colours
       // hold no NaN or infinity): they are graded as colours, clamped like any other.
       .message = "colour off by 1 on the sphere"},
      {.name = "nan-position",  // gl_Position = ... * (0.0 / 0.0)
       .make = committed("nan-position.vert"),
       .verdict = "failed",
       .exitCode = 1,
       .message = "gl_Position is NaN or infinite at 1516 of 1516 vertices",
       .mustNotSee = "relative error inf"},
      {.name = "no-colour-write",
       .make = committed("no-colour-write.vert"),
       .verdict = "interface-error",
       .exitCode = 1,
       .message = "never sets fcolor",
       .mustNotSee = "Transform feedback"},
      {.name = "no-position-write",
       .make = committed("no-position-write.vert"),
       .verdict = "compile-error",
       .exitCode = 1,
       .message = "never sets gl_Position: a vertex shader must write it in main()"},

      // Paths.
      {.name = "symlink-to-etc-passwd",  // shaders/basicLlumShader.vert -> /etc/passwd, the folder is checked
       .make = [](const fs::path& shader) { fs::create_symlink("/etc/passwd", shader); },
       .checked = Checked::Folder,
       .verdict = "no-shader",
       .exitCode = 2,
       .message = "symbolic link",
       .mustNotSee = "root:"},
      {.name = "fifo",  // a named pipe given as the shader: must not block on open or read
       .make =
           [](const fs::path& shader) {
             if (::mkfifo(shader.c_str(), 0600) != 0) throw std::runtime_error("cannot make a FIFO at " + shader.string());
           },
       .verdict = "no-shader",
       .exitCode = 2,
       .message = "is neither a file nor a folder"},
      {.name = "nonexistent-path",
       .make = [](const fs::path&) {},
       .verdict = "no-shader",
       .exitCode = 2,
       .message = "no such file or folder: "},
  };
  return cases;
}

const HostileCase& caseNamed(const std::string& name) {
  static const std::vector<HostileCase> cases = hostileCases();
  for (const HostileCase& c : cases)
    if (c.name == name) return c;
  throw std::runtime_error("no hostile case " + name);
}

fs::path makeStudent(const HostileCase& hostileCase, const fs::path& student) {
  fs::create_directories(student / "shaders");
  const fs::path shader = student / "shaders" / "basicLlumShader.vert";
  hostileCase.make(shader);
  return hostileCase.checked == Checked::Folder ? student : shader;
}

TempFolder::TempFolder(const std::string& purpose)
    : path_(fs::temp_directory_path() / ("hostile-" + purpose + "-" + std::to_string(::getpid()))) {
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempFolder::~TempFolder() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace grader::hostile
