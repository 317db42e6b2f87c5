// End-to-end golden tests of the formats tools read, for one student: `grader check` with --format junit,
// github (annotations and the Markdown step summary) and gradescope, over a passing sample, a sample with a
// diagnosed fault at a line, a compile error and a shader that times out (made at test time). Each output
// is compared with tests/e2e/golden/formats/<sample>.<ext> and checked against its format's grammar: the
// JUnit XML is well-formed (a small checker below, no dependency) with consistent counts, the Gradescope JSON
// has every key Gradescope reads with the right type, each annotation line matches GitHub's workflow-command
// grammar. Set GRADER_UPDATE_GOLDENS=1 to rewrite the goldens from the current output, on purpose.
//
// The grader runs with its working folder set (the source tree, or the test's temporary folder) and the
// submission given relative to it, as a CI job gives it, so no absolute path gets into the outputs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>

#include "cli_runner.h"
#include "format_checks.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::HasSubstr;

const fs::path kSourceDir = GRADER_SOURCE_DIR;
const fs::path kGoldenDir = kSourceDir / "tests" / "e2e" / "golden" / "formats";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool updatingGoldens() {
  const char* update = std::getenv("GRADER_UPDATE_GOLDENS");
  return update != nullptr && std::string(update) == "1";
}

// ---------------------------------------------------------------------------------------------------------
// The checker of format_checks.h.

TEST(XmlChecker, AcceptsWellFormedAndRejectsBrokenXml) {
  EXPECT_TRUE(XmlChecker("<?xml version=\"1.0\"?>\n<a x=\"1&amp;2\"><b/>t&#10;&lt;</a>\n").parse());
  for (const char* bad : {"<a>", "<a></b>", "<a x=1/>", "<a>&nope;</a>", "<a>x < y</a>",
                          "<a x=\"1\" x=\"2\"/>", "<a>\x01</a>", "<a>&#1;</a>", "<a/><b/>", "<a>\xC3</a>"}) {
    EXPECT_FALSE(XmlChecker(bad).parse()) << bad;
  }
}

// ---------------------------------------------------------------------------------------------------------
// The samples.

/// The lab's Phong shader with a huge local array: llvmpipe's first draw takes far longer than 2 s.
std::string hangingShader() {
  std::string source = readFile(kSourceDir / "reference" / "phong.vert");
  source.replace(
      source.find("void main()\n{"), 13,
      "void main()\n{\n    float big[100000];\n    for (int i = 0; i < 100000; ++i) big[i] = float(i);\n"
      "    if (big[int(vertex.x)] > 1e9) return;");
  return source;
}

struct Sample {
  std::string name;        ///< golden files' base name
  std::string submission;  ///< as given to grader check, relative to its working folder
  std::string extra;       ///< more arguments
  int exitCode = 0;
  bool madeAtTestTime = false;  ///< the submission is written into the test's folder (the working folder)
};

/// Shows a sample by its name in test output.
void PrintTo(const Sample& sample, std::ostream* out) {
  *out << sample.name;
}

const std::vector<Sample> kSamples{
    {"alba-phong-skeleton", "submissions-sample/alba-phong-skeleton", "", 0},
    {"gina-l-not-normalised", "submissions-sample/gina-l-not-normalised", "", 1},
    {"eva-compile-error", "submissions-sample/eva-compile-error", "", 1},
    {"timed-out", "hang.vert", "--timeout 2", 2, true},
};

/// What one run of `grader check` with every format left behind.
struct FormatsRun {
  CliRun run;
  std::string annotations;  ///< stdout: --format github
  std::string summary;      ///< --github-summary
  std::string junit;
  std::string gradescope;
  std::string json;                    ///< --format json=...: the result, to compare with
  std::vector<std::string> leftovers;  ///< files in the output folder besides the reports
};

class Formats : public testing::Test {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/': one folder name, not two.
    std::string name = testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '-');
    dir = fs::temp_directory_path() / ("formats-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir / "out");
    previous = fs::current_path();
    ::unsetenv("GITHUB_STEP_SUMMARY");
  }
  void TearDown() override {
    fs::current_path(previous);
    fs::remove_all(dir);
  }

  /// Runs `grader check` on `sample` with every format at once, from its working folder.
  FormatsRun runAllFormats(const Sample& sample) {
    if (sample.madeAtTestTime) {
      std::ofstream(dir / sample.submission) << hangingShader();
      fs::current_path(dir);
    } else {
      fs::current_path(kSourceDir);
    }
    const fs::path out = dir / "out";
    FormatsRun r;
    r.run = runGrader("check " + shellQuote(sample.submission) + " " + sample.extra + " --format github" +
                      " --format " + shellQuote("junit=" + (out / "junit.xml").string()) + " --format " +
                      shellQuote("gradescope=" + (out / "results.json").string()) + " --format " +
                      shellQuote("json=" + (out / "result.json").string()) + " --github-summary " +
                      shellQuote((out / "summary.md").string()));
    r.annotations = r.run.out;
    r.summary = readFile(out / "summary.md");
    r.junit = readFile(out / "junit.xml");
    r.gradescope = readFile(out / "results.json");
    r.json = readFile(out / "result.json");
    for (const auto& entry : fs::directory_iterator(out)) {
      const std::string file = entry.path().filename().string();
      if (file != "summary.md" && file != "junit.xml" && file != "results.json" && file != "result.json")
        r.leftovers.push_back(file);
    }
    return r;
  }

  fs::path dir;
  fs::path previous;
};

/// Compares `actual` with the golden file, or rewrites it in update mode.
void expectGolden(const std::string& file, const std::string& actual) {
  const fs::path golden = kGoldenDir / file;
  if (updatingGoldens()) {
    fs::create_directories(kGoldenDir);
    std::ofstream(golden, std::ios::binary) << actual;
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << "no " << golden << ": run with GRADER_UPDATE_GOLDENS=1 to write it";
  EXPECT_EQ(actual, readFile(golden)) << "differs from " << golden;
}

class FormatsGolden : public Formats, public testing::WithParamInterface<Sample> {};

TEST_P(FormatsGolden, MatchesTheGoldensAndEachFormatsGrammar) {
  const Sample& sample = GetParam();
  const FormatsRun r = runAllFormats(sample);
  ASSERT_TRUE(r.run.err.empty()) << r.run.err;
  EXPECT_EQ(r.run.exitCode, sample.exitCode);
  EXPECT_THAT(r.leftovers, testing::IsEmpty()) << "temporary files left beside the reports";

  const json result = json::parse(r.json);
  const std::size_t criteria = result.at("criteria").size();
  ASSERT_GT(criteria, 0u);
  expectValidJunit(r.junit, criteria);
  EXPECT_EQ(junitSchemaErrors(r.junit), "") << "junit-10.xsd (Jenkins xUnit)";
  const json gradescope = json::parse(r.gradescope);
  expectValidGradescope(gradescope, criteria);
  EXPECT_EQ(gradescope.at("score"), result.at("points"));
  EXPECT_EQ(gradescope.at("extra_data").at("verdict"), result.at("verdict"));
  const std::vector<Annotation> annotations = parseAnnotations(r.annotations);
  ASSERT_FALSE(annotations.empty());
  EXPECT_EQ(annotations.back().command, "notice");  // the verdict, last
  EXPECT_THAT(annotations.back().title, HasSubstr(result.at("verdict").get<std::string>()));
  EXPECT_THAT(r.summary, HasSubstr("**Verdict:**"));

  expectGolden(sample.name + ".junit.xml", r.junit);
  expectGolden(sample.name + ".github.txt", r.annotations);
  expectGolden(sample.name + ".summary.md", r.summary);
  expectGolden(sample.name + ".gradescope.json", r.gradescope);
  if (updatingGoldens()) GTEST_SKIP() << "rewrote the goldens of " << sample.name;
}

INSTANTIATE_TEST_SUITE_P(Samples, FormatsGolden, testing::ValuesIn(kSamples),
                         [](const testing::TestParamInfo<Sample>& sample) {
                           std::string name;
                           for (char c : sample.param.name)
                             name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

/// What the goldens must say, whatever they were rewritten to: a guard against updating them blindly.
TEST(FormatsGoldenSanity, TheGoldensSayWhatAStudentMustSee) {
  const auto golden = [](const std::string& file) { return readFile(kGoldenDir / file); };
  const std::string shader =
      "submissions-sample/gina-l-not-normalised/Lab3-Illuminacio/shaders/basicLlumShader.vert";
  // The diagnosed fault, at its line, as an annotation on the shader's path in the repository.
  const std::vector<Annotation> gina = parseAnnotations(golden("gina-l-not-normalised.github.txt"));
  const auto fault = std::find_if(gina.begin(), gina.end(), [](const Annotation& a) { return a.line == 63; });
  ASSERT_NE(fault, gina.end());
  EXPECT_EQ(fault->command, "error");
  EXPECT_EQ(fault->file, shader);
  EXPECT_THAT(fault->message, HasSubstr("fix: "));
  EXPECT_THAT(golden("gina-l-not-normalised.summary.md"), HasSubstr("basicLlumShader.vert:63"));
  EXPECT_THAT(golden("gina-l-not-normalised.junit.xml"), HasSubstr("<failure message="));
  EXPECT_THAT(golden("gina-l-not-normalised.junit.xml"), HasSubstr("[l-not-normalised]"));
  EXPECT_THAT(golden("gina-l-not-normalised.gradescope.json"), HasSubstr("[l-not-normalised]"));
  // The compile error at line 61.
  const std::vector<Annotation> eva = parseAnnotations(golden("eva-compile-error.github.txt"));
  ASSERT_FALSE(eva.empty());
  EXPECT_EQ(eva.front().command, "error");
  EXPECT_EQ(eva.front().line, 61);
  EXPECT_EQ(eva.front().file,
            "submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert");
  // A passing shader: every test passes, full marks, no error annotation.
  EXPECT_THAT(golden("alba-phong-skeleton.junit.xml"), testing::Not(HasSubstr("<failure")));
  EXPECT_EQ(json::parse(golden("alba-phong-skeleton.gradescope.json")).at("score"), 10);
  EXPECT_THAT(golden("alba-phong-skeleton.github.txt"), testing::Not(HasSubstr("::error")));
  // A shader that could not be graded: errors, not failures, and no score given as if earned.
  EXPECT_THAT(golden("timed-out.junit.xml"), HasSubstr("<error message=\"your shader used more than 2 s of processor time"));
  EXPECT_THAT(golden("timed-out.junit.xml"), testing::Not(HasSubstr("<failure")));
  EXPECT_EQ(json::parse(golden("timed-out.gradescope.json")).at("extra_data").at("graded"), false);
  EXPECT_EQ(parseAnnotations(golden("timed-out.github.txt")).back().file, "hang.vert");
}

// ---------------------------------------------------------------------------------------------------------
// The command line.

TEST_F(Formats, TheStepSummaryGoesToGithubStepSummaryAppended) {
  fs::current_path(kSourceDir);
  const fs::path summary = dir / "step-summary.md";
  std::ofstream(summary) << "earlier step\n";
  ::setenv("GITHUB_STEP_SUMMARY", summary.c_str(), 1);
  const CliRun run = runGrader("check submissions-sample/gina-l-not-normalised --format github");
  ::unsetenv("GITHUB_STEP_SUMMARY");
  EXPECT_EQ(run.exitCode, 1) << run.err;
  const std::string text = readFile(summary);
  EXPECT_EQ(text.rfind("earlier step\n## shader-grader: ", 0), 0u) << text;
  EXPECT_THAT(text, HasSubstr("| Criterion |"));
}

TEST_F(Formats, JsonAndTextOnStdoutAsBefore) {
  fs::current_path(kSourceDir);
  const CliRun asJson = runGrader("check --format json submissions-sample/alba-phong-skeleton");
  EXPECT_EQ(asJson.exitCode, 0) << asJson.err;
  EXPECT_EQ(json::parse(asJson.out).at("schema"), "grader-result/1");
  const CliRun text = runGrader("check submissions-sample/alba-phong-skeleton --format text");
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("verdict: passed"));
}

TEST_F(Formats, ReportFilesAreWrittenOverOldOnes) {
  fs::current_path(kSourceDir);
  const fs::path junit = dir / "out" / "junit.xml";
  std::ofstream(junit) << "old";
  const CliRun run = runGrader("check submissions-sample/alba-phong-skeleton --format " +
                               shellQuote("junit=" + junit.string()));
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << "a format with a path prints nothing";
  expectValidJunit(readFile(junit), 5);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir / "out")) ++files;
  EXPECT_EQ(files, 1u) << "the temporary file is renamed over the old report";
}

// OpenImageIO (about 260 shared libraries, 300 ms per process) is loaded only when a picture is written: a
// check without report.html never loads it, one with report.html does.
TEST_F(Formats, OpenImageIoIsLoadedOnlyForPictures) {
  fs::current_path(kSourceDir);
  const auto loaded = [](const std::string& loaderLog) { return loaderLog.find("libOpenImageIO") != std::string::npos; };
  ::setenv("LD_DEBUG", "files", 1);
  const CliRun text = runGrader("check submissions-sample/alba-phong-skeleton --format json");
  const CliRun html = runGrader("check submissions-sample/alba-phong-skeleton --format " +
                                shellQuote("html=" + (dir / "out" / "report.html").string()));
  ::unsetenv("LD_DEBUG");
  EXPECT_EQ(text.exitCode, 0);
  EXPECT_EQ(json::parse(text.out).at("verdict"), "passed");
  EXPECT_FALSE(loaded(text.err)) << "a check without pictures loaded OpenImageIO";
  EXPECT_EQ(html.exitCode, 0);
  EXPECT_TRUE(loaded(html.err)) << "report.html's pictures were not drawn with OpenImageIO";
  EXPECT_THAT(readFile(dir / "out" / "report.html"), HasSubstr("<img src=\"data:image/png;base64,"));
}

// Without the pictures' module the page still says everything else, the grade is the same, and whoever runs
// the check learns why there are no pictures.
TEST_F(Formats, WithoutThePictureModuleTheReportHasNoPicturesAndSaysWhy) {
  fs::current_path(kSourceDir);
  ::setenv("GRADER_IMAGE_MODULE", (dir / "no-such-module.so").c_str(), 1);
  const CliRun run = runGrader("check submissions-sample/gina-l-not-normalised --format " +
                               shellQuote("html=" + (dir / "out" / "report.html").string()));
  ::unsetenv("GRADER_IMAGE_MODULE");
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("report.html has no pictures"));
  EXPECT_THAT(run.err, HasSubstr("no-such-module.so"));
  const std::string page = readFile(dir / "out" / "report.html");
  EXPECT_THAT(page, HasSubstr("No pictures: the grader could not draw them (cannot load the picture module"));
  EXPECT_THAT(page, HasSubstr("L is not normalised"));
  EXPECT_THAT(page, testing::Not(HasSubstr("<img")));
}

TEST_F(Formats, BadFormatValuesAreUsageErrors) {
  fs::current_path(kSourceDir);
  const std::string sample = " submissions-sample/alba-phong-skeleton";
  const auto usage = [&](const std::string& formats, const std::string& message) {
    const CliRun run = runGrader("check" + sample + " " + formats);
    EXPECT_EQ(run.exitCode, 3) << formats;
    EXPECT_THAT(run.err, HasSubstr(message)) << formats;
    EXPECT_TRUE(run.out.empty()) << formats;
  };
  const std::string missing = (dir / "no-such-folder").string();
  usage("--format " + shellQuote("junit=" + missing + "/junit.xml"),
        "--format junit=" + missing + "/junit.xml: cannot write the report: there is no folder '" + missing +
            "'");
  usage("--format github --github-summary " + shellQuote(missing + "/s.md"),
        "there is no folder '" + missing + "'");
  usage("--format xml", "--format xml: unknown format 'xml'");
  usage("--format junit=", "--format junit=: no file after '='");
  usage("--format text --format json", "--format json: 'text' already goes to stdout");
  usage("--format " + shellQuote("junit=" + dir.string()), "is a folder, not a file");
  usage("--format " + shellQuote("junit=" + (dir / "a.xml").string()) + " --format " +
            shellQuote("gradescope=" + (dir / "a.xml").string()),
        "is given twice");
  EXPECT_FALSE(fs::exists(missing));
}

}  // namespace
}  // namespace grader::e2e
