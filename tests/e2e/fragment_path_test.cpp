// The fragment path through the real CLI, for what the goldens (rubrics/examples/lab-3.2-fragment/) do not
// show: hostile fragment shaders end with their verdict under the same limits as vertex shaders, a pair is
// taken from a shader file given directly, a vertex rubric still grades a submission that has a .frag, and
// every report format names the file a fragment-shader mistake is in.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <cstdio>
#include <sstream>
#include <vector>

#include "cli_runner.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::HasSubstr;

const fs::path kSource = GRADER_SOURCE_DIR;
const std::string kRubric = shellQuote((kSource / "rubrics/lab-3.2-fragment.toml").string());

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A student folder with the reference pair, the fragment shader's main() body replaced by `fragmentMain` when
/// it is given.
class FragmentStudent {
 public:
  explicit FragmentStudent(const std::string& name, const std::string& fragmentMain = "") {
    root_ = fs::temp_directory_path() / ("grader-fragment-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "shaders");
    fs::copy_file(kSource / "reference/phong-fragment.vert", root_ / "shaders/basicLlumShader.vert");
    std::string fragment = read(kSource / "reference/phong-fragment.frag");
    if (!fragmentMain.empty()) fragment = fragment.substr(0, fragment.rfind("void main()")) + fragmentMain;
    std::ofstream(root_ / "shaders/basicLlumShader.frag") << fragment;
  }
  ~FragmentStudent() { fs::remove_all(root_); }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

json checkJson(const fs::path& submission, const std::string& options = "") {
  const CliRun run = runGrader("check --format json --rubric " + kRubric + " " + options + " " + shellQuote(submission.string()));
  EXPECT_TRUE(run.err.empty()) << run.err;
  return json::parse(run.out);
}

TEST(FragmentPath, AFragmentShaderThatNeverEndsTimesOutWhileTheGlRunsIt) {
  const FragmentStudent student("loop",
                                "void main()\n{\n    float a = 0.0;\n    for (int i = 0; i < 1000000000; ++i) a += "
                                "sin(float(i) + gl_FragCoord.x);\n    FragColor = vec4(vec3(a * 1e-30), 1.0);\n}\n");
  const json report = checkJson(student.root(), "--timeout 2");
  EXPECT_EQ(report.at("verdict"), "timed-out");
  EXPECT_THAT(report.at("summary").get<std::string>(), HasSubstr("used more than 2 s of processor time while the GL ran it"));
}

TEST(FragmentPath, AHugeLocalArrayInTheFragmentShaderTimesOutWhileTheGlCompilesIt) {
  const FragmentStudent student("array",
                                "void main()\n{\n    float big[2000000];\n    for (int i = 0; i < 2000000; ++i) big[i] = "
                                "float(i);\n    FragColor = vec4(vec3(big[int(gl_FragCoord.x)]), 1.0);\n}\n");
  const json report = checkJson(student.root(), "--timeout 2");
  EXPECT_EQ(report.at("verdict"), "timed-out");
  EXPECT_THAT(report.at("summary").get<std::string>(), HasSubstr("used more than 2 s of processor time"));
}

TEST(FragmentPath, ANanColourIsGradedAndNamedAsSuch) {
  const FragmentStudent student("nan", "void main()\n{\n    float zero = 0.0;\n    FragColor = vec4(vec3(zero / zero), 1.0);\n}\n");
  const json report = checkJson(student.root());
  EXPECT_EQ(report.at("verdict"), "failed");
  EXPECT_THAT(report.dump(), HasSubstr("NaN or infinite"));
}

TEST(FragmentPath, AVertexShaderGivenDirectlyIsGradedWithTheFragmentShaderBesideIt) {
  const FragmentStudent student("file");
  const json report = checkJson(student.root() / "shaders/basicLlumShader.vert");
  EXPECT_EQ(report.at("verdict"), "passed");
  EXPECT_EQ(report.at("fragmentShader"), "basicLlumShader.frag");
}

TEST(FragmentPath, AtTheLowestMemoryLimitAllowedACorrectPairGetsFullMarksAndItsPictures) {
  // The worker's own needs (LLVM, Mesa, glslang, the scenes) are part of its address space: under 256 MiB
  // this very pair "crashed". The lowest limit a rubric or --memory-mib may give must leave room for them.
  const fs::path html = fs::temp_directory_path() / ("grader-lowest-memory-" + std::to_string(::getpid()) + ".html");
  const json report = checkJson(kSource / "rubrics/examples/lab-3.2-fragment/frag-skeleton",
                                "--memory-mib 512 --format html=" + shellQuote(html.string()));
  EXPECT_EQ(report.at("verdict"), "passed") << report.dump(1);
  EXPECT_EQ(report.at("points"), 10.0);
  EXPECT_THAT(read(html), HasSubstr("pixels that differ: 0 of 65536"));
  fs::remove(html);
  const CliRun lower = runGrader("check --rubric " + kRubric + " --memory-mib 300 " +
                                 shellQuote((kSource / "rubrics/examples/lab-3.2-fragment/frag-skeleton").string()));
  EXPECT_NE(lower.exitCode, 0);
  EXPECT_THAT(lower.err, HasSubstr("--memory-mib: '300' is not in [512"));
}

TEST(FragmentPath, AFragmentShaderMistakeIsReportedInItsFileInEveryFormat) {
  const fs::path sample = kSource / "rubrics/examples/lab-3.2-fragment/frag-normal-not-renormalised";
  const std::string file = "Lab3-2/shaders/basicLlumShader.frag";
  const json report = checkJson(sample);
  const json& fault = report.at("diagnosis").at("colour").at("matches").at(0).at("faults").at(0);
  EXPECT_EQ(fault.at("id"), "normal-not-renormalised");
  EXPECT_EQ(fault.at("file"), file);
  EXPECT_EQ(fault.at("line"), 40);
  // The light's uniforms are the fragment shader's declarations: the binding names that file.
  for (const json& role : report.at("binding")) {
    if (role.at("role") == "light_position") {
      EXPECT_EQ(role.at("file"), file);
    }
  }
  const CliRun text = runGrader("check --rubric " + kRubric + " " + shellQuote(sample.string()));
  EXPECT_THAT(text.out, HasSubstr("at " + file + ":40"));
  EXPECT_THAT(text.out, HasSubstr("(Lab3-2/shaders/basicLlumShader.vert + " + file + ")"));
  const CliRun github = runGrader("check --format github --rubric " + kRubric + " " + shellQuote(sample.string()));
  EXPECT_THAT(github.out, HasSubstr("frag-normal-not-renormalised/" + file + ",line=40"));
}

TEST(FragmentPath, AVertexShaderWithoutItsFragmentShaderIsNoShaderSayingWhatWasLookedFor) {
  const FragmentStudent student("missing");
  fs::remove(student.root() / "shaders/basicLlumShader.frag");
  const json report = checkJson(student.root());
  EXPECT_EQ(report.at("verdict"), "no-shader");
  EXPECT_THAT(report.at("summary").get<std::string>(),
              HasSubstr("no fragment shader found beside shaders/basicLlumShader.vert or elsewhere in the submission"));
  EXPECT_THAT(report.dump(), HasSubstr("this exercise computes the lighting in the fragment shader"));
}

TEST(FragmentPath, InterfaceBlocksLinkByTheirBlockName) {
  // `out VS_OUT { ... } vs_out;` in the vertex shader and `in VS_OUT { ... } fs_in;` in the fragment shader.
  const FragmentStudent student("block");
  std::ofstream(student.root() / "shaders/basicLlumShader.vert") << R"(#version 330 core
in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;
uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
out VS_OUT {
    vec4 vertexSCO;
    vec3 normalSCO;
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float shin;
} vs_out;
void main()
{
    vs_out.normalSCO = inverse(transpose(mat3(view * TG))) * normal;
    vs_out.vertexSCO = view * TG * vec4(vertex, 1.0);
    vs_out.ka = matamb; vs_out.kd = matdiff; vs_out.ks = matspec; vs_out.shin = matshin;
    gl_Position = proj * vs_out.vertexSCO;
}
)";
  std::ofstream(student.root() / "shaders/basicLlumShader.frag") << R"(#version 330 core
in VS_OUT {
    vec4 vertexSCO;
    vec3 normalSCO;
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float shin;
} fs_in;
uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;
out vec4 FragColor;
void main()
{
    vec3 N = normalize(fs_in.normalSCO);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - fs_in.vertexSCO.xyz);
    vec3 c = llumAmbient * fs_in.ka;
    float d = dot(N, L);
    if (d > 0.0) {
        c += colFocus * fs_in.kd * d;
        vec3 R = reflect(-L, N);
        vec3 V = normalize(-fs_in.vertexSCO.xyz);
        float rv = dot(R, V);
        if (rv > 0.0 && fs_in.shin > 0.0) c += fs_in.ks * colFocus * pow(rv, fs_in.shin);
    }
    FragColor = vec4(c, 1.0);
}
)";
  const json report = checkJson(student.root());
  EXPECT_EQ(report.at("verdict"), "passed") << report.at("summary");
}

class CorrectStyle : public testing::TestWithParam<std::string> {};

/// The "pixels that differ: N of M" figures of an HTML report's pictures, in order.
std::vector<std::pair<long, long>> picturesDiffering(const std::string& html) {
  std::vector<std::pair<long, long>> figures;
  for (std::size_t at = html.find("pixels that differ: "); at != std::string::npos;
       at = html.find("pixels that differ: ", at + 1)) {
    long off = 0, of = 0;
    if (std::sscanf(html.c_str() + at, "pixels that differ: %ld of %ld", &off, &of) == 2) figures.emplace_back(off, of);
  }
  return figures;
}

TEST_P(CorrectStyle, GetsFullMarksAndPicturesThatAgreeWithTheReferenceAtEveryPixel) {
  const fs::path html = fs::temp_directory_path() / ("grader-style-" + GetParam() + "-" + std::to_string(::getpid()) + ".html");
  const json report = checkJson(kSource / "tests/e2e/fragment-styles" / GetParam(), "--format html=" + shellQuote(html.string()));
  EXPECT_EQ(report.at("verdict"), "passed") << report.dump(1);
  EXPECT_EQ(report.at("points"), 10.0);
  // Per pixel, as the student's program draws the pair: the reference at the same surface points agrees
  // within one 8-bit level everywhere, whatever the style.
  const std::vector<std::pair<long, long>> figures = picturesDiffering(read(html));
  fs::remove(html);
  ASSERT_FALSE(figures.empty());
  for (const auto& [off, of] : figures) {
    EXPECT_EQ(off, 0);
    EXPECT_EQ(of, 256 * 256);
  }
}

INSTANTIATE_TEST_SUITE_P(FragmentStyles, CorrectStyle,
                         testing::Values("constants-in-fs", "inline-max", "light-to-eye-in-fs", "no-version",
                                         "normal-matrix-uniform", "object-space", "renamed",
                                         "smooth-materials-catalan-helpers", "vec3-out", "world-space"),
                         [](const testing::TestParamInfo<std::string>& style) {
                           std::string name;
                           for (char c : style.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(FragmentPath, PicturesPerPixelShowWhereGouraudShadingDiffersFromPhongShading) {
  // Lit per vertex, colour interpolated: the pictures, drawn per pixel by the GL, differ from the reference
  // where the highlights are; a text report draws no pictures at all (no second worker job).
  const fs::path html = fs::temp_directory_path() / ("grader-gouraud-" + std::to_string(::getpid()) + ".html");
  const fs::path sample = kSource / "rubrics/examples/lab-3.2-fragment/frag-gouraud";
  const CliRun run = runGrader("check --rubric " + kRubric + " --format html=" + shellQuote(html.string()) + " " +
                               shellQuote(sample.string()));
  const std::string page = read(html);
  fs::remove(html);
  EXPECT_THAT(page, HasSubstr("per pixel, as your program draws the pair"));
  const std::vector<std::pair<long, long>> figures = picturesDiffering(page);
  ASSERT_EQ(figures.size(), 3u);
  for (const auto& [off, of] : figures) EXPECT_GT(off, 1000) << "of " << of;
}

/// A student folder with the reference pair, `from` replaced by `to` in the vertex shader (`vertexFrom`) and in
/// the fragment shader (`fragmentFrom`).
class EditedPair {
 public:
  EditedPair(const std::string& name, const std::string& vertexFrom, const std::string& vertexTo,
             const std::string& fragmentFrom, const std::string& fragmentTo)
      : student_(name) {
    edit(student_.root() / "shaders/basicLlumShader.vert", vertexFrom, vertexTo);
    edit(student_.root() / "shaders/basicLlumShader.frag", fragmentFrom, fragmentTo);
  }
  const fs::path& root() const { return student_.root(); }

 private:
  static void edit(const fs::path& file, const std::string& from, const std::string& to) {
    if (from.empty()) return;
    std::string text = read(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file) << text;
  }
  FragmentStudent student_;
};

/// The diagnostics of a JSON report whose message holds `part`.
std::vector<json> diagnosticsWith(const json& report, const std::string& part) {
  std::vector<json> found;
  for (const json& d : report.at("diagnostics"))
    if (d.at("message").get<std::string>().find(part) != std::string::npos) found.push_back(d);
  return found;
}

TEST(FragmentPath, AMistakeOfTheNormalIsPointedAtInTheFragmentShaderWhenTheVertexShaderHandsTheNormalOnRight) {
  // The vertex shader has a line that looks like the mistake (a reversed normal it never uses); the transform
  // feedback of its varyings shows it hands the normal on right, so the pointer goes to the fragment shader.
  const EditedPair pair("sign", "    normalSCO = NormalMatrix * normal;",
                        "    vec3 inward = -(NormalMatrix * normal);\n    normalSCO = NormalMatrix * normal;",
                        "    vec3 NormSCO = normalize(normalSCO);", "    vec3 NormSCO = -normalize(normalSCO);");
  const json report = checkJson(pair.root());
  const json& fault = report.at("diagnosis").at("colour").at("matches").at(0).at("faults").at(0);
  EXPECT_EQ(fault.at("id"), "normal-reversed");
  EXPECT_EQ(fault.at("file"), "shaders/basicLlumShader.frag");
  EXPECT_EQ(fault.at("line"), 43);
  const std::vector<json> notes = diagnosticsWith(report, "your vertex shader hands the fragment shader, right");
  ASSERT_EQ(notes.size(), 1u) << report.at("diagnostics").dump(1);
  EXPECT_THAT(notes[0].at("message").get<std::string>(), HasSubstr("normalSCO, the normal in eye space (SCO)"));
}

TEST(FragmentPath, ANormalHandedOnInWorldSpaceIsNamedAtItsDeclaration) {
  const EditedPair pair("world-normal", "    normalSCO = NormalMatrix * normal;", "    normalSCO = mat3(TG) * normal;", "", "");
  const json report = checkJson(pair.root());
  EXPECT_EQ(report.at("verdict"), "failed");
  const std::vector<json> notes = diagnosticsWith(report, "normalSCO holding the normal in world space (SCA)");
  ASSERT_EQ(notes.size(), 1u) << report.at("diagnostics").dump(1);
  EXPECT_EQ(notes[0].at("line"), 20);
  EXPECT_EQ(notes[0].at("file"), "shaders/basicLlumShader.vert");
  EXPECT_EQ(diagnosticsWith(report, "vertexSCO, the vertex in eye space").size(), 1u);
}

TEST(FragmentPath, ACorrectPairGetsNoNotesAboutWhatItHandsOn) {
  const FragmentStudent student("handed-on");
  const json report = checkJson(student.root());
  EXPECT_EQ(report.at("verdict"), "passed");
  EXPECT_TRUE(diagnosticsWith(report, "hands the fragment shader").empty());
}

TEST(FragmentPath, GlFragCoordReadsWhatItWouldInAWindowShowingTheScene) {
  // The depth the GL gives this fragment, against the one computed from its eye-space position: equal in a real
  // window, so the colour is the reference's; in the atlas gl_FragCoord would be a cell's pixel.
  const FragmentStudent student("fragcoord",
                                "uniform mat4 proj;\n"
                                "void main()\n{\n"
                                "    vec4 clip = proj * vertexSCO;\n"
                                "    float same = 1.0 + 100.0 * (gl_FragCoord.z - (clip.z / clip.w * 0.5 + 0.5));\n"
                                "    same *= gl_FragCoord.w * clip.w;\n"
                                "    vec3 NormSCO = normalize(normalSCO);\n"
                                "    vec4 focusSCO = view * vec4(posFocus, 1.0);\n"
                                "    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);\n"
                                "    FragColor = vec4(Phong(NormSCO, L, vertexSCO) * same, 1.0);\n"
                                "}\n");
  const json report = checkJson(student.root());
  EXPECT_EQ(report.at("verdict"), "passed") << report.dump(1);
}

TEST(FragmentPath, AVertexRubricStillGradesOnlyTheVertexShader) {
  // The default rubric grades lighting per vertex: a pair whose vertex shader passes the geometry on is not a
  // lit vertex shader, whatever its .frag does.
  const FragmentStudent student("vertex-rubric");
  const CliRun run = runGrader("check --format json " + shellQuote(student.root().string()));
  const json report = json::parse(run.out);
  EXPECT_EQ(report.at("fragmentShader"), nullptr);
  EXPECT_EQ(report.at("shader"), "shaders/basicLlumShader.vert");
}

}  // namespace
}  // namespace grader::e2e
