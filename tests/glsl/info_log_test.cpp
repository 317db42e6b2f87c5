#include "grader/glsl/info_log.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace grader::glsl {
namespace {

constexpr const char* kPath = "shaders/basicLlumShader.vert";

struct LogLine {
  std::string text;  ///< one line of a compiler's log, as measured (glslang 12, Mesa 22.3)
  Severity severity;
  int line;
  int column;
  std::string message;
};

void expectParsedAs(const Diagnostics& parsed, const LogLine& expected) {
  ASSERT_EQ(parsed.size(), 1u) << expected.text;
  EXPECT_EQ(parsed[0].severity, expected.severity) << expected.text;
  EXPECT_EQ(parsed[0].where.file, kPath) << expected.text;
  EXPECT_EQ(parsed[0].where.line, expected.line) << expected.text;
  EXPECT_EQ(parsed[0].where.column, expected.column) << expected.text;
  EXPECT_EQ(parsed[0].message, expected.message) << expected.text;
  EXPECT_EQ(parsed[0].hint, "") << expected.text;
}

TEST(ParseGlslangLog, ReadsEveryKindOfLine) {
  const std::vector<LogLine> table = {
      {"ERROR: shaders/basicLlumShader.vert:9: 'normall' : undeclared identifier ", Severity::Error, 9, 0,
       "'normall' : undeclared identifier"},
      {"ERROR: shaders/basicLlumShader.vert:10: '' :  syntax error, unexpected IDENTIFIER, expecting COMMA "
       "or "
       "SEMICOLON",
       Severity::Error, 10, 0, "syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON"},
      {"ERROR: shaders/basicLlumShader.vert:9: '*' :  wrong operand types: no operation '*' exists that "
       "takes a "
       "left-hand operand of type ' in 3-component vector of float' and a right operand of type ' uniform "
       "4X4 "
       "matrix of float' (or there is no acceptable conversion)",
       Severity::Error, 9, 0,
       "'*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' in "
       "3-component vector of float' and a right operand of type ' uniform 4X4 matrix of float' (or there is "
       "no "
       "acceptable conversion)"},
      {"ERROR: shaders/basicLlumShader.vert:9: '=' :  cannot convert from ' temp 4-component vector of "
       "float' "
       "to ' temp 3-component vector of float'",
       Severity::Error, 9, 0,
       "'=' : cannot convert from ' temp 4-component vector of float' to ' temp 3-component vector of "
       "float'"},
      {"ERROR: shaders/basicLlumShader.vert:10: 'Lambert' : no matching overloaded function found ",
       Severity::Error, 10, 0, "'Lambert' : no matching overloaded function found"},
      {"ERROR: shaders/basicLlumShader.vert:8: 'proj' : redefinition ", Severity::Error, 8, 0,
       "'proj' : redefinition"},
      {"ERROR: shaders/basicLlumShader.vert:2: '#version' : must occur first in shader ", Severity::Error, 2,
       0, "'#version' : must occur first in shader"},
      {"WARNING: shaders/basicLlumShader.vert:2: '#extension' : extension not supported: GL_foo_bar",
       Severity::Warning, 2, 0, "'#extension' : extension not supported: GL_foo_bar"},
      {"WARNING: shaders/basicLlumShader.vert:3: attribute deprecated in version 130; may be removed in "
       "future "
       "release",
       Severity::Warning, 3, 0, "attribute deprecated in version 130; may be removed in future release"},
      // glslang's own string number instead of a name, and another name: both become `file`.
      {"ERROR: 0:12: 'a' : redefinition ", Severity::Error, 12, 0, "'a' : redefinition"},
      {"ERROR: other.vert:4: 'discard' : not supported in this stage: vertex", Severity::Error, 4, 0,
       "'discard' : not supported in this stage: vertex"},
      // No place at all.
      {"ERROR: Linking vertex stage: Missing entry point: Each stage requires one entry point",
       Severity::Error, 0, 0,
       "Linking vertex stage: Missing entry point: Each stage requires one entry point"},
      {"ERROR: version not supported", Severity::Error, 0, 0, "version not supported"},
      {"INTERNAL ERROR: shaders/basicLlumShader.vert:3: something broke", Severity::Error, 3, 0,
       "something broke"},
      {"NOTE: shaders/basicLlumShader.vert:5: a remark", Severity::Note, 5, 0, "a remark"},
      {"ERROR: shaders/basicLlumShader.vert:9: 'normall' : undeclared identifier \r", Severity::Error, 9, 0,
       "'normall' : undeclared identifier"},
  };
  for (const LogLine& line : table) expectParsedAs(parseGlslangLog(line.text, kPath), line);
}

TEST(ParseGlslangLog, KeepsFileNamesWithColonsAndSpaces) {
  const Diagnostics parsed =
      parseGlslangLog("ERROR: C:\\lab 2\\x.vert:7: 'x' : undeclared identifier \n", "C:\\lab 2\\x.vert");
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_EQ(parsed[0].where.line, 7);
  EXPECT_EQ(parsed[0].message, "'x' : undeclared identifier");
}

TEST(ParseGlslangLog, DropsSummariesAndEmptyLinesAndKeepsOrder) {
  const std::string log =
      "ERROR: shaders/basicLlumShader.vert:9: 'normall' : undeclared identifier \n"
      "ERROR: shaders/basicLlumShader.vert:9: 'assign' :  cannot convert from ' temp float' to ' smooth out "
      "3-component vector of float'\n"
      "ERROR: shaders/basicLlumShader.vert:12: '' : compilation terminated \n"
      "ERROR: 2 compilation errors.  No code generated.\n"
      "\n"
      "ERROR: 1 compilation error.  No code generated.\n";
  const Diagnostics parsed = parseGlslangLog(log, kPath);
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[0].message, "'normall' : undeclared identifier");
  EXPECT_EQ(parsed[1].where.line, 9);
  EXPECT_EQ(parsed[1].message,
            "'assign' : cannot convert from ' temp float' to ' smooth out 3-component vector of float'");
}

TEST(ParseGlslangLog, EmptyLogHasNoDiagnostics) {
  EXPECT_TRUE(parseGlslangLog("", kPath).empty());
  EXPECT_TRUE(parseGlslangLog("\n\n", kPath).empty());
}

TEST(ParseGlslangLog, JoinsContinuationLinesToTheirMessage) {
  const Diagnostics parsed = parseGlslangLog(
      "ERROR: Linking vertex and fragment stages: Types must match:\n    fcolor: \"smooth out vec3\" versus "
      "\"smooth in vec4\"\n",
      kPath);
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_EQ(
      parsed[0].message,
      "Linking vertex and fragment stages: Types must match: fcolor: \"smooth out vec3\" versus \"smooth in "
      "vec4\"");
}

TEST(ParseMesaLog, ReadsEveryKindOfLine) {
  const std::vector<LogLine> table = {
      {"0:9(11): error: `normall' undeclared", Severity::Error, 9, 11, "`normall' undeclared"},
      {"0:10(2): error: syntax error, unexpected IDENTIFIER, expecting ',' or ';'", Severity::Error, 10, 2,
       "syntax error, unexpected IDENTIFIER, expecting ',' or ';'"},
      {"0:9(11): error: size mismatch for matrix multiplication", Severity::Error, 9, 11,
       "size mismatch for matrix multiplication"},
      {"0:9(2): error: initializer of type vec4 cannot be assigned to variable of type vec3", Severity::Error,
       9, 2, "initializer of type vec4 cannot be assigned to variable of type vec3"},
      {"0:11(16): warning: `p' used uninitialized", Severity::Warning, 11, 16, "`p' used uninitialized"},
      {"0:3(1): warning: extension `GL_foo_bar' unsupported in vertex shader", Severity::Warning, 3, 1,
       "extension `GL_foo_bar' unsupported in vertex shader"},
      {"0:2(1): preprocessor error: #version must appear on the first line", Severity::Error, 2, 1,
       "#version must appear on the first line"},
      {"0:1(10): error: GLSL 5.00 is not supported. Supported versions are: 1.10, 1.20, 1.30",
       Severity::Error, 1, 10, "GLSL 5.00 is not supported. Supported versions are: 1.10, 1.20, 1.30"},
      {"error: vertex shader lacks `main'", Severity::Error, 0, 0, "vertex shader lacks `main'"},
      {"error: linking failed\r", Severity::Error, 0, 0, "linking failed"},
      {"warning: something about the program", Severity::Warning, 0, 0, "something about the program"},
  };
  for (const LogLine& line : table) expectParsedAs(parseMesaLog(line.text, kPath), line);
}

TEST(ParseMesaLog, FoldsOverloadCandidatesIntoTheirError) {
  const std::string log =
      "0:10(11): error: no matching function for call to `Lambert(vec3)'; candidates are:\n"
      "0:10(11): error:    vec3 Lambert(vec3, vec3)\n"
      "0:10(11): error:    vec3 Lambert(vec4, vec3)\n"
      "0:11(16): error: operands to arithmetic operators must be numeric\n";
  const Diagnostics parsed = parseMesaLog(log, kPath);
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(
      parsed[0].message,
      "no matching function for call to `Lambert(vec3)'; candidates are: vec3 Lambert(vec3, vec3), vec3 "
      "Lambert(vec4, vec3)");
  EXPECT_EQ(parsed[1].where.line, 11);
  EXPECT_EQ(parsed[1].where.column, 16);
}

TEST(ParseMesaLog, DropsEmptyLinesAndUnknownLeadingText) {
  EXPECT_TRUE(parseMesaLog("", kPath).empty());
  EXPECT_TRUE(parseMesaLog("\n\nsome banner\n", kPath).empty());
}

}  // namespace
}  // namespace grader::glsl
