// End-to-end golden tests: `grader check --format json` on every sample student, those of the default
// rubric in submissions-sample/ and those of the other rubrics in rubrics/examples/<rubric id>/, against the
// expected outcome beside it (<student>/expected.json). The expectation holds what a student
// would see: the verdict, the exit code, each criterion's pass/fail and points, and the errors with their
// lines. Set GRADER_UPDATE_GOLDENS=1 to rewrite the expectations from the current output, on purpose.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSamples = fs::path(GRADER_SOURCE_DIR) / "submissions-sample";
const fs::path kExamples = fs::path(GRADER_SOURCE_DIR) / "rubrics" / "examples";

/// Every sample student's folder, by name (names are unique across both places).
std::map<std::string, fs::path> samples() {
  std::map<std::string, fs::path> found;
  for (const auto& entry : fs::directory_iterator(kSamples))
    if (entry.is_directory()) found[entry.path().filename().string()] = entry.path();
  for (const auto& rubric : fs::directory_iterator(kExamples))
    if (rubric.is_directory())
      for (const auto& entry : fs::directory_iterator(rubric.path()))
        if (entry.is_directory()) found[entry.path().filename().string()] = entry.path();
  return found;
}

std::vector<std::string> sampleNames() {
  std::vector<std::string> names;
  for (const auto& [name, path] : samples()) names.push_back(name);
  return names;
}

/// The part of a JSON report a golden file fixes.
json outcomeOf(const json& report, int exitCode, const std::string& rubric) {
  json criteria = json::object();
  for (const json& c : report.at("criteria"))
    criteria[c.at("id").get<std::string>()] = {{"passed", c.at("passed")}, {"points", c.at("points")}};
  json errors = json::array();
  for (const json& d : report.at("diagnostics"))
    if (d.at("severity") == "error") errors.push_back({{"line", d.at("line")}, {"message", d.at("message")}});
  json diagnosis = nullptr;
  if (!report.at("diagnosis").is_null()) {
    diagnosis = json::object();
    for (const char* output : {"colour", "position"}) {
      const json& d = report.at("diagnosis").at(output);
      json sets = json::array();
      for (const json& m : d.at("matches")) {
        json ids = json::array();
        // "fault-id:line": the named mistake and the line it points at.
        for (const json& f : m.at("faults"))
          ids.push_back(f.at("id").get<std::string>() + ":" + (f.at("line").is_null() ? "?" : f.at("line").dump()));
        sets.push_back(ids);
      }
      diagnosis[output] = d.at("explained").get<bool>() ? sets : json("unexplained");
    }
  }
  std::string terms;
  for (const auto& [term, verdict] : report.at("terms").items())
    terms += (terms.empty() ? "" : ", ") + term + " " + verdict.at("verdict").get<std::string>();
  json violated = json::array();
  for (const json& c : report.at("checks"))
    if (c.at("applicable").get<bool>() && !c.at("holds").get<bool>()) violated.push_back(c.at("id"));
  return {{"rubric", rubric},
          {"exitCode", exitCode},
          {"terms", terms},
          {"checksViolated", violated},
          {"verdict", report.at("verdict")},
          {"points", report.at("points")},
          {"criteria", criteria},
          {"diagnosis", diagnosis},
          {"errors", errors}};
}

class Golden : public testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesTheExpectedOutcome) {
  const fs::path student = samples().at(GetParam());
  const fs::path expectedFile = student / "expected.json";
  json expected;
  std::string rubric = "builtin:lab-3.1-phong";
  if (std::ifstream in(expectedFile); in) {
    expected = json::parse(in);
    rubric = expected.at("rubric").get<std::string>();
  }
  // A rubric is built in ("builtin:ID") or a file of the source tree ("rubrics/x.toml").
  const std::string rubricArgument =
      rubric.rfind("builtin:", 0) == 0 ? rubric : (fs::path(GRADER_SOURCE_DIR) / rubric).string();
  const CliRun run =
      runGrader("check --format json --rubric " + shellQuote(rubricArgument) + " " + shellQuote(student.string()));
  ASSERT_TRUE(run.err.empty()) << run.err;
  const json actual = outcomeOf(json::parse(run.out), run.exitCode, rubric);

  if (const char* update = std::getenv("GRADER_UPDATE_GOLDENS"); update != nullptr && std::string(update) == "1") {
    std::ofstream(expectedFile) << actual.dump(2) << "\n";
    GTEST_SKIP() << "rewrote " << expectedFile;
  }
  ASSERT_FALSE(expected.is_null()) << "no " << expectedFile << ": run with GRADER_UPDATE_GOLDENS=1 to write it";
  EXPECT_EQ(actual.dump(2), expected.dump(2));
}

INSTANTIATE_TEST_SUITE_P(SubmissionsSample, Golden, testing::ValuesIn(sampleNames()),
                         [](const testing::TestParamInfo<std::string>& sample) {
                           std::string name;
                           for (char c : sample.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

/// The layout the README's commands rely on: submissions-sample/ holds only the default rubric's students,
/// so `grader grade submissions-sample` gives each the grade meant for them; every other rubric's students
/// are in rubrics/examples/<its id>/, graded with --rubric rubrics/<its id>.toml.
TEST(GoldenSanity, EachSampleLivesWithTheRubricItIsGradedWith) {
  std::size_t count = 0;
  for (const auto& [name, path] : samples()) {
    std::ifstream in(path / "expected.json");
    ASSERT_TRUE(in) << path;
    const std::string rubric = json::parse(in).at("rubric").get<std::string>();
    if (path.parent_path() == kSamples) {
      EXPECT_EQ(rubric, "builtin:lab-3.1-phong") << name;
    } else {
      const std::string id = path.parent_path().filename().string();
      EXPECT_TRUE(rubric == "rubrics/" + id + ".toml" || rubric == "builtin:" + id) << name << ": " << rubric;
      EXPECT_TRUE(fs::exists(fs::path(GRADER_SOURCE_DIR) / "rubrics" / (id + ".toml"))) << id;
    }
    ++count;
  }
  EXPECT_EQ(count, 53u);
}

/// What the goldens must say, whatever they were rewritten to: a guard against updating them blindly.
TEST(GoldenSanity, CorrectSamplesGetFullMarksAndFaultySamplesLoseTheRightCriterion) {
  const auto outcome = [](const std::string& name) {
    std::ifstream in(samples().at(name) / "expected.json");
    return json::parse(in);
  };
  EXPECT_EQ(outcome("dani-lambert").at("verdict"), "passed");  // with the Lambert rubric
  EXPECT_EQ(outcome("dani-lambert").at("exitCode"), 0);
  EXPECT_EQ(outcome("eva-compile-error").at("verdict"), "compile-error");
  EXPECT_EQ(outcome("eva-compile-error").at("errors").at(0).at("line"), 61);
  EXPECT_EQ(outcome("ferran-normal-matrix-no-inverse").at("criteria").at("ambient-diffuse").at("passed"), false);
  EXPECT_EQ(outcome("gina-l-not-normalised").at("criteria").at("ambient-diffuse").at("passed"), false);
  EXPECT_EQ(outcome("hugo-light-not-in-eye-space").at("criteria").at("scene-light").at("passed"), false);
  EXPECT_EQ(outcome("irene-l-reversed").at("criteria").at("ambient-diffuse").at("passed"), false);
  EXPECT_EQ(outcome("jordi-no-projection").at("criteria").at("position").at("passed"), false);
  EXPECT_EQ(outcome("jordi-no-projection").at("criteria").at("specular").at("passed"), true);
  // Each faulty sample is diagnosed with its own fault, at its line, and nothing else.
  for (const auto& [sample, output, fault] : {
           std::tuple{"ferran-normal-matrix-no-inverse", "colour", "normal-matrix-no-inverse-transpose:59"},
           std::tuple{"gina-l-not-normalised", "colour", "l-not-normalised:63"},
           std::tuple{"hugo-light-not-in-eye-space", "colour", "light-not-in-eye-space:62"},
           std::tuple{"irene-l-reversed", "colour", "l-reversed:63"},
           std::tuple{"jordi-no-projection", "position", "position-without-proj:66"},
           std::tuple{"fault-l-is-light-position", "colour", "l-is-light-position:63"},
           std::tuple{"fault-lambert-and-phong-summed", "colour", "lambert-and-phong-summed:65"},
           std::tuple{"fault-light-times-tg", "colour", "light-times-tg:62"},
           std::tuple{"fault-light-view-twice", "colour", "light-transformed-twice:62"},
           std::tuple{"fault-light-w-zero", "colour", "light-w-zero:62"},
           std::tuple{"fault-no-ambient", "colour", "no-ambient:27"},
           std::tuple{"fault-no-shininess-zero-check", "colour", "no-shininess-zero-check:53"},
           std::tuple{"fault-no-r-dot-v-check", "colour", "no-r-dot-v-check:53"},
           std::tuple{"fault-normal-matrix-from-tg", "colour", "normal-matrix-from-tg-only:59"},
           std::tuple{"fault-normal-matrix-wrong-order", "colour", "normal-matrix-wrong-order:59"},
           std::tuple{"fault-normal-not-normalised", "colour", "normal-not-normalised:60"},
           std::tuple{"fault-normal-not-transformed", "colour", "normal-not-transformed:60"},
           std::tuple{"fault-vertex-in-object-space", "colour", "vertex-in-object-space:61"},
           std::tuple{"dani-lambert", "colour", ""},
           std::tuple{"camera-light-view-again", "colour", "light-transformed-twice:62"},
           std::tuple{"newer-skeleton-l-not-normalised", "colour", "l-not-normalised:61"},
           std::tuple{"generic-world-space-normal-matrix", "colour", "normal-matrix-no-inverse-transpose:27"},
           // The fragment path: each stage's mistake at its line, in the file that has it (the fragment shader's
           // normal, the vertex shader's L or its lighting).
           std::tuple{"frag-normal-not-renormalised", "colour", "normal-not-renormalised:40"},
           std::tuple{"frag-l-interpolated", "colour", "l-interpolated:34"},
           std::tuple{"frag-l-interpolated-not-renormalised", "colour", "l-interpolated-not-renormalised:34"},
           std::tuple{"frag-gouraud", "colour", "lighting-per-vertex:24"},
           std::tuple{"frag-materials-constant", "colour", "materials-constant:23"},
           std::tuple{"frag-light-not-in-eye-space", "colour", "light-not-in-eye-space:41"},
           std::tuple{"frag-camera-light-view-again", "colour", "light-transformed-twice:41"},
           std::tuple{"frag-newer-skeleton-not-renormalised", "colour", "normal-not-renormalised:51"},
       }) {
    const json expectedSets = std::string(fault).empty() ? json::array({json::array()})
                                                         : json::array({json::array({fault})});
    EXPECT_EQ(outcome(sample).at("diagnosis").at(output), expectedSets) << sample;
  }
  // reflect(L, N) gives the colours V reversed gives (dot(reflect(L, N), V) = dot(reflect(-L, N), -V)): both are
  // named, the one the source shows first: reflect(L, N) at its line; V is normalize(-vertSCO.xyz), right, so
  // v-reversed points nowhere.
  EXPECT_EQ(outcome("fault-reflect-wrong-sign").at("diagnosis").at("colour"),
            json::parse(R"([["reflect-wrong-sign:46"], ["v-reversed:?"]])"));
  // Each rubric variant grades what it asks for.
  EXPECT_EQ(outcome("uniforms-still-constants").at("criteria").at("light-uniforms").at("passed"), false);
  EXPECT_EQ(outcome("uniforms-still-constants").at("points"), 10.0);
  EXPECT_EQ(outcome("light101-wrong-position").at("verdict"), "failed");
  EXPECT_EQ(outcome("newer-skeleton-l-not-normalised").at("criteria").at("diffuse").at("points"), 2.0);  // 3 - 1

  // Correct shaders in every style, under their rubrics: full marks and no fault.
  for (const char* correct : {"alba-phong-skeleton", "bernat-phong-compact", "carla-phong-constants",
                              "style-mat4-normal-matrix", "style-newer-skeleton", "style-transpose-inverse",
                              "light101-constants", "uniforms-correct", "camera-light-correct", "exam-yellow-light",
                              "generic-world-space", "generic-world-space-blinn", "frag-skeleton",
                              "frag-normalised-twice", "frag-light-in-vs", "frag-camera-light-correct",
                              "frag-newer-skeleton"}) {
    const json o = outcome(correct);
    EXPECT_EQ(o.at("verdict"), "passed") << correct;
    EXPECT_EQ(o.at("diagnosis"), json({{"colour", json::array({json::array()})}, {"position", json::array({json::array()})}}))
        << correct;
  }
}

}  // namespace
}  // namespace grader::e2e
