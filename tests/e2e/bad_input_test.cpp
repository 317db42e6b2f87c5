// Bad and hostile input through the real CLI: each case gets one clear message and a defined exit code,
// and nothing hangs. Exit codes: 0 passed, 1 failed criteria, 2 could not grade, 3 usage error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::HasSubstr;

class BadInput : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("bad-input-" + std::to_string(::getpid()) + "-" + testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
  }

  /// `grader check FILE --format json`, parsed, with its exit code.
  json check(const std::string& file, const std::string& extra = "") {
    const CliRun run = runGrader("check --format json " + extra + " " + shellQuote(file));
    EXPECT_TRUE(run.err.empty()) << run.err;
    json report = json::parse(run.out);
    report["exitCode"] = run.exitCode;
    return report;
  }

  static std::string firstMessage(const json& report) {
    return report.at("diagnostics").empty() ? "" : report.at("diagnostics").at(0).at("message").get<std::string>();
  }

  /// The lab's Phong shader, from reference/.
  static std::string phong() {
    std::ifstream in(std::string(GRADER_SOURCE_DIR) + "/reference/phong.vert");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  fs::path dir;
};

TEST_F(BadInput, MissingFile) {
  const json r = check((dir / "nope.vert").string());
  EXPECT_EQ(r["exitCode"], 2);
  EXPECT_EQ(r["verdict"], "no-shader");
  EXPECT_EQ(firstMessage(r), "no such file or folder: " + (dir / "nope.vert").string());
}

TEST_F(BadInput, EmptyFile) {
  const json r = check(write("empty.vert", ""));
  EXPECT_EQ(r["exitCode"], 1);
  EXPECT_EQ(r["verdict"], "invalid-shader");
  EXPECT_THAT(firstMessage(r), HasSubstr("empty"));
  EXPECT_EQ(r["points"], 0);
}

TEST_F(BadInput, BinaryFile) {
  const json r = check(write("compiled.vert", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10) + "garbage"));
  EXPECT_EQ(r["exitCode"], 1);
  EXPECT_EQ(r["verdict"], "invalid-shader");
  EXPECT_THAT(firstMessage(r), HasSubstr("not a text file"));
}

TEST_F(BadInput, FragmentShaderGivenAsVertexShader) {
  const json r = check(write("basicLlumShader.vert", "#version 330 core\nin vec3 fcolor;\nout vec4 FragColor;\n"
                                                    "void main() {\n  FragColor = vec4(fcolor, 1);\n  discard;\n}\n"));
  EXPECT_EQ(r["exitCode"], 1);
  EXPECT_EQ(r["verdict"], "compile-error");
  ASSERT_FALSE(r["diagnostics"].empty());
  EXPECT_GT(r["diagnostics"][0]["line"].get<int>(), 0);
}

TEST_F(BadInput, NoMain) {
  std::string source = phong();
  source.replace(source.find("void main()"), 11, "void mian()");
  const json r = check(write("entry.vert", source));
  EXPECT_EQ(r["exitCode"], 1);
  EXPECT_EQ(r["verdict"], "compile-error");
  ASSERT_EQ(r["diagnostics"].size(), 1u);
  EXPECT_THAT(r["diagnostics"][0]["message"].get<std::string>(), HasSubstr("Missing entry point"));
  EXPECT_EQ(r["diagnostics"][0]["hint"], "the shader has no void main(): every shader needs one (check its spelling)");
}

TEST_F(BadInput, MissingRequiredInput) {
  std::string source = phong();
  source.replace(source.find("in vec3 normal;"), 15, "vec3 normal = vec3(0, 1, 0);");
  const json r = check(write("nonormal.vert", source));
  EXPECT_EQ(r["exitCode"], 1);
  EXPECT_EQ(r["verdict"], "interface-error");
  EXPECT_THAT(r.dump(), HasSubstr("your shader reads no vertex normal: the harness looks for a second `in vec3` (or "
                                  "vec4) besides the position, and the shader's inputs are: in vec3 vertex, in vec3 "
                                  "matamb"));
  EXPECT_EQ(r["points"], 1);  // it compiles: the compiles criterion is earned, nothing else can be checked
  EXPECT_EQ(r["criteria"][0]["passed"], true);
}

TEST_F(BadInput, NaNOutputsAreGradedNotFatal) {
  std::string source = phong();
  source.replace(source.find("fcolor = Phong(NormSCO, L, vertexSCO);"), 38, "fcolor = vec3(0.0) / 0.0;");
  const json r = check(write("nan.vert", source));
  EXPECT_EQ(r["exitCode"], 1);
  EXPECT_EQ(r["verdict"], "failed");
  EXPECT_EQ(r["criteria"][1]["passed"], true);  // gl_Position is right
  EXPECT_EQ(r["criteria"][2]["passed"], false);
}

TEST_F(BadInput, AShaderThatHangsTheCompilerTimesOut) {
  // A huge local array: llvmpipe's first draw takes far longer than any sane limit.
  std::string source = phong();
  source.replace(source.find("void main()\n{"), 13,
                 "void main()\n{\n    float big[100000];\n    for (int i = 0; i < 100000; ++i) big[i] = float(i);\n"
                 "    if (big[int(vertex.x)] > 1e9) return;");
  const auto start = std::chrono::steady_clock::now();
  const json r = check(write("hang.vert", source), "--timeout 2");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r["exitCode"], 2);
  EXPECT_EQ(r["verdict"], "timed-out");
  EXPECT_THAT(r["summary"].get<std::string>(), HasSubstr("your shader used more than 2 s of processor time"));
  EXPECT_LT(seconds, 180.0) << "the grader hung";  // a hang guard: far above the grader's own for a 2 s budget
}

/// The lab's shader with one enormous expression of `terms` terms (it feeds gl_Position, so it is live).
std::string withHugeExpression(const std::string& phongSource, int terms) {
  std::string sum = "vertex.x";
  for (int i = 1; i < terms; ++i) sum += " + vertex.x";
  std::string source = phongSource;
  const std::string position = "    gl_Position = proj * view * TG * vec4(vertex, 1.0);";
  source.replace(source.find(position), position.size(),
                 "    float big = " + sum + ";\n    gl_Position = proj * view * TG * vec4(vertex, 1.0 + 0.0 * big);");
  return source;
}

TEST_F(BadInput, AShaderThatCrashesTheGlCompilerGetsAVerdict) {
  // 20000 terms: glslang copes, Mesa's compiler overflows its stack (measured).
  const json r = check(write("deep.vert", withHugeExpression(phong(), 20000)));
  EXPECT_EQ(r["exitCode"], 2);
  EXPECT_EQ(r["verdict"], "crashed");
  EXPECT_THAT(r["summary"].get<std::string>(), HasSubstr("the GL compiler crashed on your shader while the GL compiled it"));
}

TEST_F(BadInput, AShaderThatCrashesGlslangGetsAVerdict) {
  const json r = check(write("deeper.vert", withHugeExpression(phong(), 65000)));
  EXPECT_EQ(r["exitCode"], 2);
  EXPECT_EQ(r["verdict"], "crashed");
  EXPECT_THAT(r["summary"].get<std::string>(), HasSubstr("glslang (the shader checker) crashed on your shader"));
}

TEST_F(BadInput, UsageErrors) {
  EXPECT_EQ(runGrader("").exitCode, 3);
  EXPECT_EQ(runGrader("check").exitCode, 3);
  EXPECT_EQ(runGrader("frobnicate x").exitCode, 3);
  const CliRun badFormat = runGrader("check --format xml x.vert");
  EXPECT_EQ(badFormat.exitCode, 3);
}

TEST_F(BadInput, ABadRubricIsAUsageErrorNamingFileAndLine) {
  const std::string rubric = write("rubric.toml", "[assignment]\nid = \"x\"\ncolour = 3\n");
  const CliRun run = runGrader("check --rubric " + shellQuote(rubric) + " " + shellQuote(write("a.vert", phong())));
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_THAT(run.err, HasSubstr(rubric + ":3:1: error: unknown key 'assignment.colour'"));
  EXPECT_TRUE(run.out.empty());
}

TEST(Explain, ListsTheCatalogueAndExplainsOneFaultInTheCoursesLanguages) {
  const CliRun list = runGrader("explain");
  EXPECT_EQ(list.exitCode, 0);
  EXPECT_THAT(list.out, HasSubstr("normal-matrix-no-inverse-transpose     NormalMatrix without the inverse transpose"));
  const CliRun one = runGrader("explain light-w-zero --lang ca");
  EXPECT_EQ(one.exitCode, 0);
  EXPECT_THAT(one.out, HasSubstr("La posició del focus té w = 0 [light-w-zero] (vist en entregues reals)"));
  EXPECT_THAT(one.out, HasSubstr("com arreglar-ho: Una posició és un punt: view * vec4(posFocus, 1.0)."));
  const CliRun unknown = runGrader("explain light");
  EXPECT_EQ(unknown.exitCode, 3);
  EXPECT_THAT(unknown.err, HasSubstr("did you mean one of: light-not-in-eye-space, light-transformed-twice"));
}

TEST(Grade, TheReadmesMainJobGivesEverySampleTheGradeItsExpectedJsonSays) {
  // README command 1: `grader grade submissions-sample` with the default rubric. Every student there is meant
  // for it: each gets the verdict and points of its expected.json, the correct ones full marks.
  const fs::path samples = fs::path(GRADER_SOURCE_DIR) / "submissions-sample";
  const CliRun run = runGrader("grade " + shellQuote(samples.string()) + " --out " +
                               shellQuote((fs::temp_directory_path() / ("readme-main-" + std::to_string(::getpid()))).string()));
  EXPECT_EQ(run.exitCode, 0) << run.out;
  std::size_t count = 0, passed = 0;
  for (const auto& entry : fs::directory_iterator(samples)) {
    std::ifstream in(entry.path() / "expected.json");
    const nlohmann::json expected = nlohmann::json::parse(in);
    const std::string verdict = expected.at("verdict").get<std::string>();
    std::ostringstream points;
    points << expected.at("points").get<double>() << "/10";
    const std::string name = entry.path().filename().string();
    // The table's row: name (40 wide), verdict (16), points right-aligned in 7.
    const std::string row = name + std::string(40 - name.size(), ' ') + " " + verdict +
                            std::string(16 - verdict.size(), ' ') + " " +
                            std::string(7 - points.str().size(), ' ') + points.str();
    EXPECT_THAT(run.out, HasSubstr(row)) << name;
    ++count;
    passed += verdict == "passed" ? 1 : 0;
  }
  EXPECT_THAT(run.out, HasSubstr(std::to_string(count) + " submissions: " + std::to_string(passed) + " passed, " +
                                 std::to_string(count - passed) + " failed, 0 could not be graded"));
  EXPECT_THAT(run.out, testing::Not(HasSubstr("interface-error")));
  EXPECT_THAT(run.out, HasSubstr("ferran-normal-matrix-no-inverse          failed              4/10"));
  EXPECT_THAT(run.out, HasSubstr("NormalMatrix without the inverse transpose"));
  fs::remove_all(fs::temp_directory_path() / ("readme-main-" + std::to_string(::getpid())));
}

TEST(Grade, EachRubricsExamplesGetTheirExpectedGradesFromTheReadmesCommand) {
  // README, Rubrics: `grader grade rubrics/examples/ID --rubric rubrics/ID.toml` (builtin:ID when built in).
  const fs::path examples = fs::path(GRADER_SOURCE_DIR) / "rubrics" / "examples";
  std::size_t classes = 0;
  for (const auto& folder : fs::directory_iterator(examples)) {
    const std::string id = folder.path().filename().string();
    const bool builtIn = id == "lab-3.1-lambert";
    const std::string rubric = builtIn ? "builtin:" + id : (fs::path(GRADER_SOURCE_DIR) / "rubrics" / (id + ".toml")).string();
    const fs::path out = fs::temp_directory_path() / ("examples-" + id + "-" + std::to_string(::getpid()));
    const CliRun run = runGrader("grade " + shellQuote(folder.path().string()) + " --rubric " + shellQuote(rubric) +
                                 " -q --no-html --out " + shellQuote(out.string()));
    EXPECT_EQ(run.exitCode, 0) << id << "\n" << run.out << run.err;
    for (const auto& student : fs::directory_iterator(folder.path())) {
      std::ifstream in(student.path() / "expected.json");
      const nlohmann::json expected = nlohmann::json::parse(in);
      const std::string name = student.path().filename().string();
      const std::string verdict = expected.at("verdict").get<std::string>();
      std::ostringstream points;
      points << expected.at("points").get<double>() << "/";
      EXPECT_THAT(run.out, testing::ContainsRegex(name + " +" + verdict + " +" + points.str())) << id;
    }
    fs::remove_all(out);
    ++classes;
  }
  EXPECT_EQ(classes, 10u);
}

TEST_F(BadInput, GradeOfAFolderWithoutSubmissionsIsAUsageError) {
  const CliRun run = runGrader("grade " + shellQuote(dir.string()));
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_THAT(run.err, HasSubstr("no submissions in " + dir.string()));
}

}  // namespace
}  // namespace grader::e2e
