#include "grader/glsl/explain.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace grader::glsl {
namespace {

using ::testing::HasSubstr;

Diagnostic errorAt(int line, std::string message) {
  return Diagnostic{Severity::Error, {"shaders/basicLlumShader.vert", line, 0}, std::move(message), ""};
}

struct HintCase {
  std::string message;  ///< as parseGlslangLog / parseMesaLog leave it (measured wording)
  std::string hintPart;
};

TEST(HintFor, ExplainsTheMessagesStudentsMeetMost) {
  const std::vector<HintCase> table = {
      // glslang 12
      {"'normall' : undeclared identifier", "'normall' is not declared before this line: check its spelling"},
      {"'*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' in "
       "3-component vector of float' and a right operand of type ' uniform 4X4 matrix of float' (or there is "
       "no "
       "acceptable conversion)",
       "with the matrix on the left: write M * vec4(v, 1.0)"},
      {"'*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' uniform "
       "4X4 "
       "matrix of float' and a right operand of type ' in 3-component vector of float' (or there is no "
       "acceptable conversion)",
       "a mat4 multiplies a vec4: write vec4(v, 1.0)"},
      {"'*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' temp 3X3 "
       "matrix of float' and a right operand of type ' temp 4-component vector of float' (or there is no "
       "acceptable conversion)",
       "a mat3 multiplies a vec3: take the .xyz"},
      {"'+' : wrong operand types: no operation '+' exists that takes a left-hand operand of type ' temp "
       "3-component vector of float' and a right operand of type ' temp 4-component vector of float' (or "
       "there "
       "is no acceptable conversion)",
       "check the vector sizes"},
      {"'=' : cannot convert from ' temp 4-component vector of float' to ' temp 3-component vector of float'",
       "take .xyz"},
      {"'assign' : cannot convert from ' temp 4-component vector of float' to ' smooth out 3-component "
       "vector of "
       "float'",
       "take .xyz"},
      {"'=' : cannot convert from ' in 3-component vector of float' to ' temp 4-component vector of float'",
       "write vec4(v, 1.0)"},
      {"'=' : cannot convert from ' const float' to ' temp int'", "convert with int(...)"},
      {"syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON",
       "a ';' is missing at the end of the statement before this point (often the end of line 9)"},
      {"syntax error, unexpected RIGHT_BRACE, expecting COMMA or SEMICOLON", "(often the end of line 9)"},
      {"syntax error, unexpected end of file", "a '}' is missing"},
      {"syntax error, unexpected RIGHT_PAREN", "look for a missing ';', ')' or '}'"},
      {"'Lambert' : no matching overloaded function found",
       "no declaration of Lambert() takes these arguments"},
      {"'normalize' : no matching overloaded function found", "no declaration of normalize()"},
      {"'proj' : redefinition", "'proj' is declared twice"},
      {"'Lambert' : function already has a body", "Lambert() is defined twice"},
      {"Linking vertex stage: Missing entry point: Each stage requires one entry point",
       "the shader has no void main()"},
      {"'gl_FragColor' : undeclared identifier", "gl_FragColor exists only in fragment shaders"},
      {"'gl_Position' : undeclared identifier", "gl_Position exists only in vertex shaders"},
      {"'assign' : l-value required \"vertex\" (can't modify shader input)", "'vertex' is an input"},
      {"'assign' : l-value required \"posFocus\" (can't modify a uniform)", "'posFocus' is a uniform"},
      {"'xyzw' : vector swizzle selection out of range", "a vec3 has .x .y .z but no .w"},
      {"'constructor' : not enough data provided for construction", "write vec4(v, 1.0)"},
      {"function does not return a value: Phong", "must end with return"},
      {"'#version' : must occur first in shader", "#version must be the first line"},
      {"version not supported", "#version 330 core"},
      {"'#version' : bad profile name; use es, core, or compatibility", "#version 330 core"},
      {"'#' : invalid directive: versio", "#version 330 core"},
      {"attribute deprecated in version 130; may be removed in future release", "write `in` instead"},
      // Mesa 22.3
      {"`normall' undeclared", "'normall' is not declared"},
      {"size mismatch for matrix multiplication", "a mat4 multiplies a vec4"},
      {"initializer of type vec4 cannot be assigned to variable of type vec3", "take .xyz"},
      {"syntax error, unexpected IDENTIFIER, expecting ',' or ';'", "a ';' is missing"},
      {"no matching function for call to `Lambert(vec3)'; candidates are: vec3 Lambert(vec3, vec3)",
       "no declaration of Lambert()"},
      {"`proj' redeclared", "'proj' is declared twice"},
      {"vertex shader lacks `main'", "no void main()"},
      {"#version must appear on the first line", "#version must be the first line"},
  };
  for (const HintCase& hintCase : table) {
    EXPECT_THAT(hintFor(errorAt(10, hintCase.message)), HasSubstr(hintCase.hintPart)) << hintCase.message;
  }
}

TEST(HintFor, NamesTheLineBeforeOnlyWhenThereIsOne) {
  EXPECT_EQ(hintFor(errorAt(1, "syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON")),
            "a ';' is missing at the end of the statement before this point");
  EXPECT_EQ(hintFor(errorAt(0, "syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON")),
            "a ';' is missing at the end of the statement before this point");
}

TEST(HintFor, GivesNothingForMessagesItDoesNotKnow) {
  EXPECT_EQ(hintFor(errorAt(3, "'discard' : not supported in this stage: vertex")), "");
  EXPECT_EQ(hintFor(errorAt(3,
                            "'assign' : cannot convert from ' temp float' to ' smooth out 3-component "
                            "vector of float'")),
            "");
  EXPECT_EQ(hintFor(errorAt(3, "")), "");
}

}  // namespace
}  // namespace grader::glsl
