#include "grader/glsl/validate.h"

#include <cmath>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "grader/glsl/source.h"

namespace grader::glsl {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::Field;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr const char* kVertexPath = "shaders/basicLlumShader.vert";

// The lab's Phong skeleton, completed the way the reference does it. Line numbers matter to the tests.
constexpr const char* kPhongVertexShader = R"(#version 330 core

in vec3 vertex;
in vec3 normal;

in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 posFocus;  // in SCA

// Valors per als components que necessitem del focus de llum
vec3 colorFocus = vec3(0.8, 0.8, 0.8);
vec3 llumAmbient = vec3(0.2, 0.2, 0.2);

out vec3 fcolor;

vec3 Lambert (vec3 NormSCO, vec3 L)
{
    // S'assumeix que els vectors que es reben com a paràmetres estan normalitzats
    vec3 colRes = llumAmbient * matamb;
    if (dot (L, NormSCO) > 0)
      colRes = colRes + colorFocus * matdiff * dot (L, NormSCO);
    return (colRes);
}

vec3 Phong (vec3 NormSCO, vec3 L, vec4 vertSCO)
{
    vec3 colRes = Lambert (NormSCO, L);
    if (dot (NormSCO, L) < 0)
      return colRes;
    vec3 R = reflect(-L, NormSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if ((dot(R, V) < 0) || (matshin == 0))
      return colRes;
    float shine = pow(max(0.0, dot(R, V)), matshin);
    return (colRes + matspec * colorFocus * shine);
}

void main()
{
    vec4 vertSCO = view * TG * vec4 (vertex, 1.0);
    mat3 NormalMatrix = inverse (transpose (mat3 (view * TG)));
    vec3 NormSCO = normalize (NormalMatrix * normal);
    vec4 posFocusSCO = view * vec4 (posFocus, 1.0);
    vec3 L = normalize (posFocusSCO.xyz - vertSCO.xyz);
    fcolor = Phong (NormSCO, L, vertSCO);
    gl_Position = proj * vertSCO;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 fcolor;
out vec4 FragColor;
void main() {
  FragColor = vec4(fcolor, 1.0);
}
)";

auto variable(const std::string& name, GlslType type, const std::string& typeName, int line, bool live) {
  return AllOf(Field(&InterfaceVariable::name, name), Field(&InterfaceVariable::type, type),
               Field(&InterfaceVariable::typeName, typeName), Field(&InterfaceVariable::line, line),
               Field(&InterfaceVariable::live, live));
}

auto diagnosticAt(Severity severity, int line, const std::string& messagePart) {
  return AllOf(Field(&Diagnostic::severity, severity),
               Field(&Diagnostic::where, Field(&SourceLocation::file, kVertexPath)),
               Field(&Diagnostic::where, Field(&SourceLocation::line, line)),
               Field(&Diagnostic::message, HasSubstr(messagePart)));
}

std::string allDiagnostics(const Validation& validation) {
  std::string text;
  for (const Diagnostic& diagnostic : validation.diagnostics) text += formatDiagnostic(diagnostic) + "\n";
  return text;
}

const ConstantGlobal* findConstant(const ShaderInterface& interface, const std::string& name) {
  for (const ConstantGlobal& constant : interface.constants) {
    if (constant.name == name) return &constant;
  }
  return nullptr;
}

class ValidateShader : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { glslang_ = std::make_unique<GlslangProcess>(); }
  static void TearDownTestSuite() { glslang_.reset(); }

  static Validation vertex(const std::string& text) {
    return validateShader(*glslang_, {kVertexPath, text}, ShaderStage::Vertex);
  }
  static Validation fragment(const std::string& text, const std::string& path = kVertexPath) {
    return validateShader(*glslang_, {path, text}, ShaderStage::Fragment);
  }

  static std::unique_ptr<GlslangProcess> glslang_;
};

std::unique_ptr<GlslangProcess> ValidateShader::glslang_;

TEST_F(ValidateShader, ReadsTheInterfaceOfThePhongSkeleton) {
  const Validation validation = vertex(kPhongVertexShader);
  ASSERT_TRUE(validation.compiled) << allDiagnostics(validation);
  EXPECT_THAT(validation.diagnostics, IsEmpty());
  const ShaderInterface& interface = validation.interface;
  EXPECT_THAT(interface.inputs, ElementsAre(variable("vertex", GlslType::Vec3, "vec3", 3, true),
                                            variable("normal", GlslType::Vec3, "vec3", 4, true),
                                            variable("matamb", GlslType::Vec3, "vec3", 6, true),
                                            variable("matdiff", GlslType::Vec3, "vec3", 7, true),
                                            variable("matspec", GlslType::Vec3, "vec3", 8, true),
                                            variable("matshin", GlslType::Float, "float", 9, true)));
  EXPECT_THAT(interface.uniforms, ElementsAre(variable("proj", GlslType::Mat4, "mat4", 11, true),
                                              variable("view", GlslType::Mat4, "mat4", 12, true),
                                              variable("TG", GlslType::Mat4, "mat4", 13, true),
                                              variable("posFocus", GlslType::Vec3, "vec3", 14, true)));
  EXPECT_THAT(interface.outputs, ElementsAre(variable("fcolor", GlslType::Vec3, "vec3", 20, true)));
  ASSERT_EQ(interface.constants.size(), 2u);
  EXPECT_EQ(interface.constants[0].name, "colorFocus");
  EXPECT_EQ(interface.constants[0].type, GlslType::Vec3);
  EXPECT_EQ(interface.constants[0].value, (std::vector<double>{0.8, 0.8, 0.8}));
  EXPECT_EQ(interface.constants[0].line, 17);
  EXPECT_FALSE(interface.constants[0].isConst);
  EXPECT_EQ(interface.constants[1].name, "llumAmbient");
  EXPECT_EQ(interface.constants[1].value, (std::vector<double>{0.2, 0.2, 0.2}));
  EXPECT_EQ(interface.constants[1].line, 18);
}

TEST_F(ValidateShader, ReportsDeclaredButUnusedVariablesAsNotLive) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
in vec3 normal;
uniform mat4 proj;
uniform vec3 posFocus;
uniform vec3 onlyInUncalledFunction;
out vec3 fcolor;
out vec3 neverWritten;
vec3 unusedHelper() { return onlyInUncalledFunction; }
void main() {
  fcolor = vec3(1.0);
  gl_Position = proj * vec4(vertex, 1.0);
}
)");
  ASSERT_TRUE(validation.compiled) << allDiagnostics(validation);
  EXPECT_THAT(validation.interface.inputs, ElementsAre(variable("vertex", GlslType::Vec3, "vec3", 2, true),
                                                       variable("normal", GlslType::Vec3, "vec3", 3, false)));
  EXPECT_THAT(validation.interface.uniforms,
              ElementsAre(variable("proj", GlslType::Mat4, "mat4", 4, true),
                          variable("posFocus", GlslType::Vec3, "vec3", 5, false),
                          variable("onlyInUncalledFunction", GlslType::Vec3, "vec3", 6, false)));
  EXPECT_THAT(validation.interface.outputs,
              ElementsAre(variable("fcolor", GlslType::Vec3, "vec3", 7, true),
                          variable("neverWritten", GlslType::Vec3, "vec3", 8, false)));
}

TEST_F(ValidateShader, ReadsConstantGlobalsWithTheirValues) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
vec3 llumAmbient = vec3(0.2);
vec3 posFocus = vec3(1,1,1);
vec4 posFocus4 = vec4(1,0,1,1);
float x = 2.0;
const vec3 colFocus = vec3(0.8, 0.8, 0.8);
const float unusedConst = 3.5;
mat3 columns = mat3(1, 2, 3, 4, 5, 6, 7, 8, 9);
int count = 3;
bool on = true;
vec3 folded = colFocus * 0.5;
float fromInput = vertex.x;
vec3 assignedInMain;
const float weights[2] = float[2](1.0, 2.0);
void main() {
  assignedInMain = vec3(1.0);
  gl_Position = vec4(vertex * llumAmbient * posFocus * colFocus * folded * assignedInMain, x) + posFocus4;
}
)");
  ASSERT_TRUE(validation.compiled) << allDiagnostics(validation);
  const ShaderInterface& interface = validation.interface;
  struct Expected {
    std::string name;
    GlslType type;
    std::vector<double> value;
    int line;
    bool isConst;
  };
  const std::vector<Expected> expected = {
      {"llumAmbient", GlslType::Vec3, {0.2, 0.2, 0.2}, 3, false},
      {"posFocus", GlslType::Vec3, {1, 1, 1}, 4, false},
      {"posFocus4", GlslType::Vec4, {1, 0, 1, 1}, 5, false},
      {"x", GlslType::Float, {2.0}, 6, false},
      {"colFocus", GlslType::Vec3, {0.8, 0.8, 0.8}, 7, true},
      {"unusedConst", GlslType::Float, {3.5}, 8, true},
      {"columns", GlslType::Mat3, {1, 2, 3, 4, 5, 6, 7, 8, 9}, 9, false},  // column-major, as GLSL fills it
      {"count", GlslType::Int, {3}, 10, false},
      {"on", GlslType::Bool, {1}, 11, false},
      {"folded", GlslType::Vec3, {0.4, 0.4, 0.4}, 12, false},
      {"weights", GlslType::Other, {}, 15, true},
  };
  ASSERT_EQ(interface.constants.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ConstantGlobal& constant = interface.constants[i];
    EXPECT_EQ(constant.name, expected[i].name);
    EXPECT_EQ(constant.type, expected[i].type) << constant.name;
    ASSERT_EQ(constant.value.size(), expected[i].value.size()) << constant.name;
    for (std::size_t k = 0; k < constant.value.size(); ++k) {
      EXPECT_NEAR(constant.value[k], expected[i].value[k], 1e-7) << constant.name << "[" << k << "]";
    }
    EXPECT_EQ(constant.line, expected[i].line) << constant.name;
    EXPECT_EQ(constant.isConst, expected[i].isConst) << constant.name;
  }
  EXPECT_EQ(findConstant(interface, "fromInput"), nullptr);
  EXPECT_EQ(findConstant(interface, "assignedInMain"), nullptr);
}

TEST_F(ValidateShader, AcceptsByteOrderMarkCrlfSpacedVersionAndNoVersion) {
  const std::string skeleton = kPhongVertexShader;
  std::string crlf = "\xEF\xBB\xBF";
  for (char c : skeleton) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Result<PreparedSource> prepared = prepareSource(crlf, kVertexPath);
  ASSERT_TRUE(prepared.ok());
  const Validation fromCrlf = vertex(prepared->text);
  EXPECT_TRUE(fromCrlf.compiled) << allDiagnostics(fromCrlf);
  EXPECT_EQ(fromCrlf.interface.uniforms.size(), 4u);
  EXPECT_EQ(fromCrlf.interface.outputs.at(0).line, 20);

  const std::string body = skeleton.substr(skeleton.find('\n'));  // line 1 removed, newline kept
  const Validation spaced = vertex("# version 330 core" + body);
  EXPECT_TRUE(spaced.compiled) << allDiagnostics(spaced);
  const Validation unversioned = vertex(body);
  EXPECT_TRUE(unversioned.compiled) << allDiagnostics(unversioned);
  EXPECT_EQ(unversioned.interface.inputs.size(), 6u);
  EXPECT_EQ(unversioned.interface.inputs.at(0).line, 3);
}

TEST_F(ValidateShader, ReportsCompileErrorsOnTheirLines) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
in vec3 normal;
uniform mat4 proj;
uniform mat4 TG;
out vec3 fcolor;
void main() {
  fcolor = normall;
  vec3 p = vertex * TG;
  vec3 q = TG * vec4(vertex, 1.0);
  gl_Position = proj * vec4(vertex, 1.0);
}
)");
  EXPECT_FALSE(validation.compiled);
  EXPECT_THAT(
      validation.diagnostics,
      ElementsAre(diagnosticAt(Severity::Error, 8, "'normall' : undeclared identifier"),
                  diagnosticAt(Severity::Error, 8, "cannot convert from"),
                  diagnosticAt(Severity::Error, 9, "wrong operand types"),
                  diagnosticAt(Severity::Error, 10, "cannot convert from ' temp 4-component vector")));
  ASSERT_EQ(validation.diagnostics.size(), 4u);
  EXPECT_THAT(validation.diagnostics[0].hint, HasSubstr("'normall' is not declared"));
  EXPECT_THAT(validation.diagnostics[2].hint, HasSubstr("write M * vec4(v, 1.0)"));
  EXPECT_THAT(validation.diagnostics[3].hint, HasSubstr("take .xyz"));
  EXPECT_EQ(
      formatDiagnostic(validation.diagnostics[0]),
      "shaders/basicLlumShader.vert:8: error: 'normall' : undeclared identifier\n"
      "  hint: 'normall' is not declared before this line: check its spelling (GLSL tells capitals apart), "
      "or declare it (as a uniform, an in, or a local variable) before using it");
}

TEST_F(ValidateShader, PointsAMissingSemicolonAtTheLineBefore) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
void main() {
  vec4 p = vec4(vertex, 1.0)
  gl_Position = p;
}
)");
  EXPECT_FALSE(validation.compiled);
  ASSERT_THAT(validation.diagnostics,
              ElementsAre(diagnosticAt(Severity::Error, 5,
                                       "syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON")));
  EXPECT_EQ(validation.diagnostics[0].hint,
            "a ';' is missing at the end of the statement before this point (often the end of line 4)");
}

TEST_F(ValidateShader, ReportsErrorsInsideUncalledFunctions) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
vec3 Lambert(vec3 N, vec3 L) {
  return N * undeclaredColour;
}
void main() { gl_Position = vec4(vertex, 1.0); }
)");
  EXPECT_FALSE(validation.compiled);
  EXPECT_THAT(validation.diagnostics, testing::Contains(diagnosticAt(
                                          Severity::Error, 4, "'undeclaredColour' : undeclared identifier")));
}

TEST_F(ValidateShader, MissingMainIsAnErrorAboutMain) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
void mian() { gl_Position = vec4(vertex, 1.0); }
)");
  EXPECT_FALSE(validation.compiled);
  ASSERT_EQ(validation.diagnostics.size(), 1u) << allDiagnostics(validation);
  const Diagnostic& missing = validation.diagnostics[0];
  EXPECT_EQ(missing.severity, Severity::Error);
  EXPECT_EQ(missing.where.file, kVertexPath);
  EXPECT_THAT(missing.message, HasSubstr("Missing entry point"));
  EXPECT_THAT(missing.hint, HasSubstr("no void main()"));
}

TEST_F(ValidateShader, VersionOnlyFileIsAnErrorAboutMain) {
  const Validation validation = vertex("#version 330 core\n// nothing yet\n");
  EXPECT_FALSE(validation.compiled);
  ASSERT_FALSE(validation.diagnostics.empty());
  EXPECT_THAT(validation.diagnostics[0].hint, HasSubstr("void main()"));
}

TEST_F(ValidateShader, FragmentShaderHandedInAsVertexShaderIsAnError) {
  const Validation validation = vertex(kFragmentShader);
  EXPECT_FALSE(validation.compiled);
  ASSERT_THAT(validation.diagnostics,
              ElementsAre(diagnosticAt(Severity::Error, 4,
                                       "shaders/basicLlumShader.vert never sets gl_Position: a vertex shader "
                                       "must write it in main()")));
  EXPECT_THAT(validation.diagnostics[0].hint, HasSubstr("if this is the fragment shader"));
}

TEST_F(ValidateShader, OldStyleFragmentShaderAsVertexShaderNamesGlFragColor) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 fcolor;
void main() {
  gl_FragColor = vec4(fcolor, 1.0);
}
)");
  EXPECT_FALSE(validation.compiled);
  ASSERT_FALSE(validation.diagnostics.empty());
  EXPECT_THAT(validation.diagnostics[0], diagnosticAt(Severity::Error, 4, "'gl_FragColor' : undeclared"));
  EXPECT_THAT(validation.diagnostics[0].hint, HasSubstr("fragment shader handed in as the vertex shader"));
}

TEST_F(ValidateShader, VertexShaderHandedInAsFragmentShaderIsAnError) {
  const Validation validation = fragment(kPhongVertexShader);
  EXPECT_FALSE(validation.compiled);
  ASSERT_FALSE(validation.diagnostics.empty());
  EXPECT_THAT(validation.diagnostics[0], diagnosticAt(Severity::Error, 52, "'gl_Position' : undeclared"));
  EXPECT_THAT(validation.diagnostics[0].hint, HasSubstr("vertex shader handed in as the fragment shader"));
}

TEST_F(ValidateShader, ReadsTheInterfaceOfAFragmentShader) {
  const Validation validation = fragment(kFragmentShader, "shaders/basicLlumShader.frag");
  ASSERT_TRUE(validation.compiled) << allDiagnostics(validation);
  EXPECT_THAT(validation.interface.inputs, ElementsAre(variable("fcolor", GlslType::Vec3, "vec3", 2, true)));
  EXPECT_THAT(validation.interface.outputs,
              ElementsAre(variable("FragColor", GlslType::Vec4, "vec4", 3, true)));
}

TEST_F(ValidateShader, CollectsTheConstantsTheCodeHolds) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
in vec3 matamb;
out vec3 fcolor;
#define AMBIENT vec3(0.2)
const vec3 posFocus = vec3(1.0, 0.0, 1.0);
vec3 unused = vec3(0.0 / 0.0);
void main() {
  float k = 0.8;
  fcolor = AMBIENT * matamb + k * normalize(posFocus - vertex);
  gl_Position = vec4(vertex, 1.0);
}
)");
  ASSERT_TRUE(validation.compiled) << allDiagnostics(validation);
  std::vector<std::vector<double>> values;
  for (const CodeConstant& c : validation.interface.codeConstants) values.push_back(c.value);
  EXPECT_THAT(values, testing::Contains(std::vector<double>{0.2, 0.2, 0.2}));  // the macro
  EXPECT_THAT(values, testing::Contains(std::vector<double>{1.0, 0.0, 1.0}));  // the const, folded into its use
  EXPECT_THAT(values, testing::Contains(std::vector<double>{0.8}));            // the local's initialiser
  for (const std::vector<double>& v : values)
    for (double x : v) EXPECT_TRUE(std::isfinite(x));  // 0.0 / 0.0 is no light value
}

TEST_F(ValidateShader, NamesTypesTheHarnessCannotDrive) {
  const Validation validation = vertex(R"(#version 330 core
in vec3 vertex;
struct Light { vec3 position; vec3 colour; };
uniform Light light;
uniform float weights[4];
uniform sampler2D tex;
uniform mat2x3 odd;
uniform ivec2 size;
void main() {
  gl_Position = vec4(vertex + light.position + vec3(weights[1]) + texture(tex, vec2(0)).xyz + odd[0], size.x);
}
)");
  ASSERT_TRUE(validation.compiled) << allDiagnostics(validation);
  // A uniform struct is listed member by member, as the GL names them: each member the harness can drive. A
  // uniform array by its first element, as the GL names it: the harness drives a light array's first light.
  EXPECT_THAT(validation.interface.uniforms,
              ElementsAre(variable("light.position", GlslType::Vec3, "vec3", 4, true),
                          variable("light.colour", GlslType::Vec3, "vec3", 4, false),
                          variable("weights[0]", GlslType::Float, "float[4]", 5, true),
                          variable("tex", GlslType::Other, "sampler2D", 6, true),
                          variable("odd", GlslType::Other, "mat2x3", 7, true),
                          variable("size", GlslType::Other, "ivec2", 8, true)));
}

TEST_F(ValidateShader, ReportsVersionProblems) {
  const Validation unsupported = vertex("#version 500 core\nvoid main() { gl_Position = vec4(0.0); }\n");
  EXPECT_FALSE(unsupported.compiled);
  ASSERT_FALSE(unsupported.diagnostics.empty());
  EXPECT_EQ(unsupported.diagnostics[0].message, "version not supported");
  EXPECT_EQ(unsupported.diagnostics[0].hint, "write the first line as #version 330 core");

  const Validation late =
      vertex("in vec3 vertex;\n#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
  EXPECT_FALSE(late.compiled);
  ASSERT_FALSE(late.diagnostics.empty());
  EXPECT_THAT(late.diagnostics[0],
              diagnosticAt(Severity::Error, 2, "'#version' : must occur first in shader"));
}

TEST_F(ValidateShader, KeepsWarningsOfAShaderThatCompiles) {
  const Validation validation = vertex(R"(#version 330 core
#extension GL_grader_nonexistent : warn
in vec3 vertex;
void main() { gl_Position = vec4(vertex, 1.0); }
)");
  EXPECT_TRUE(validation.compiled) << allDiagnostics(validation);
  EXPECT_THAT(
      validation.diagnostics,
      ElementsAre(diagnosticAt(Severity::Warning, 2, "extension not supported: GL_grader_nonexistent")));
}

std::string readReference(const std::string& name) {
  std::ifstream file(std::string(GRADER_SOURCE_DIR) + "/reference/" + name, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

TEST_F(ValidateShader, CompilesTheProjectsReferenceShaders) {
  for (const char* name : {"phong.vert", "lambert.vert", "harness.frag"}) {
    const std::string bytes = readReference(name);
    ASSERT_FALSE(bytes.empty()) << "reference/" << name << " is missing";
    const Result<PreparedSource> prepared = prepareSource(bytes, name);
    ASSERT_TRUE(prepared.ok()) << name;
    const bool isFragment = std::string(name).ends_with(".frag");
    const Validation validation =
        validateShader(*glslang_, {name, prepared->text}, isFragment ? ShaderStage::Fragment : ShaderStage::Vertex);
    EXPECT_TRUE(validation.compiled) << name << "\n" << allDiagnostics(validation);
    EXPECT_FALSE(validation.interface.outputs.empty()) << name;
  }
}


/// The fact of `kind` named `name`, "" when there is none; else "line in function".
std::string factAt(const SourceFacts& facts, SourceFact::Kind kind, const std::string& name) {
  for (const SourceFact& f : facts)
    if (f.kind == kind && f.name == name) return std::to_string(f.line) + " in " + f.function;
  return "";
}

TEST_F(ValidateShader, ReadsUsesCallsAndAssignmentsWithTheirLines) {
  const Validation v = vertex(readReference("phong.vert"));
  ASSERT_TRUE(v.compiled) << allDiagnostics(v);
  using Kind = SourceFact::Kind;
  EXPECT_EQ(factAt(v.facts, Kind::Call, "reflect"), "36 in Phong");
  EXPECT_EQ(factAt(v.facts, Kind::Call, "inverse"), "46 in main");
  EXPECT_EQ(factAt(v.facts, Kind::Call, "Phong"), "51 in main");
  EXPECT_EQ(factAt(v.facts, Kind::Use, "posFocus"), "49 in main");
  EXPECT_EQ(factAt(v.facts, Kind::Assign, "gl_Position"), "52 in main");
  EXPECT_EQ(factAt(v.facts, Kind::Assign, "fcolor"), "51 in main");
  EXPECT_EQ(factAt(v.facts, Kind::Assign, "L"), "50 in main");
  EXPECT_EQ(factAt(v.facts, Kind::Use, "anon@0"), "");  // the gl_PerVertex block is not a variable of the student's
}

}  // namespace
}  // namespace grader::glsl
