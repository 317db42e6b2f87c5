#include "grader/glsl/explain.h"

#include <array>
#include <regex>
#include <string_view>
#include <vector>

namespace grader::glsl {
namespace {

// Patterns follow glslang 12's wording (measured), with Mesa 22's where it is easy to add:
//   glslang "'normall' : undeclared identifier"                      Mesa "`normall' undeclared"
//   glslang "'*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type
//            ' in 3-component vector of float' and a right operand of type ' uniform 4X4 matrix of float'
//            (or there is no acceptable conversion)"                 Mesa "size mismatch for matrix
//            multiplication"
//   glslang "'=' : cannot convert from ' temp 4-component vector of float' to ' temp 3-component vector of
//            float'"            Mesa "initializer of type vec4 cannot be assigned to variable of type vec3"
//   glslang "syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON" (parseGlslangLog drops the
//            leading "'' : "), reported on the line AFTER the missing ';'
//   glslang "Linking vertex stage: Missing entry point: Each stage requires one entry point"
// The first rule that matches wins, so specific rules come before general ones.

/// A hint with placeholders: {name} is the identifier the pattern captured (group 1 for glslang's wording,
/// group 2 for Mesa's), {lineBefore} is " (often the end of line N-1)" when the diagnostic has a line.
struct HintRule {
  std::string_view pattern;
  std::string_view hint;
};

// glslang spells types "in 3-component vector of float" or "uniform 4X4 matrix of float"; Mesa "vec3".
#define GRADER_VEC3 "(?:3-component vector of float|vec3)"
#define GRADER_VEC4 "(?:4-component vector of float|vec4)"
#define GRADER_MAT3 "(?:3X3 matrix of float|mat3)"
#define GRADER_MAT4 "(?:4X4 matrix of float|mat4)"
#define GRADER_OPERANDS(left, right)                                                                  \
  "wrong operand types: no operation '\\*' exists that takes a left-hand operand of type '[^']*" left \
  "' and a right operand of type '[^']*" right "'"

constexpr std::array kRules = {
    HintRule{R"(^'(gl_Frag\w+)' : undeclared identifier|^`(gl_Frag\w+)' undeclared)",
             "{name} exists only in fragment shaders: is this the fragment shader handed in as the vertex "
             "shader?"},
    HintRule{
        R"(^'(gl_Position|gl_VertexID|gl_PointSize)' : undeclared identifier|^`(gl_Position)' undeclared)",
        "{name} exists only in vertex shaders: is this the vertex shader handed in as the fragment shader?"},
    HintRule{R"(^'(\w+)' : undeclared identifier|^`(\w+)' undeclared)",
             "'{name}' is not declared before this line: check its spelling (GLSL tells capitals apart), or "
             "declare it (as a uniform, an in, or a local variable) before using it"},

    HintRule{GRADER_OPERANDS(GRADER_VEC3, GRADER_MAT4),
             "a mat4 multiplies a vec4, with the matrix on the left: write M * vec4(v, 1.0) for a point "
             "(vec4(v, 0.0) for a direction)"},
    HintRule{GRADER_OPERANDS(GRADER_MAT4, GRADER_VEC3),
             "a mat4 multiplies a vec4: write vec4(v, 1.0) for a point (vec4(v, 0.0) for a direction), or "
             "mat3(M) * v for a direction"},
    HintRule{GRADER_OPERANDS(GRADER_MAT3, GRADER_VEC4),
             "a mat3 multiplies a vec3: take the .xyz of the vec4, or use a mat4"},
    HintRule{
        "size mismatch for matrix multiplication",
        "the sizes do not fit: a mat4 multiplies a vec4 (write vec4(v, 1.0)) and a mat3 a vec3, with the "
        "matrix on the left"},
    HintRule{
        "wrong operand types",
        "the two operands do not combine: check the vector sizes (vec3 or vec4) and write float constants "
        "with a point (2.0, not 2)"},

    HintRule{"cannot convert from '[^']*" GRADER_VEC4 "' to '[^']*" GRADER_VEC3
             "'|of type vec4 cannot be assigned to variable of type vec3",
             "a vec4 does not fit in a vec3: take .xyz of it, e.g. (view * TG * vec4(vertex, 1.0)).xyz"},
    HintRule{"cannot convert from '[^']*" GRADER_VEC3 "' to '[^']*" GRADER_VEC4
             "'|of type vec3 cannot be assigned to variable of type vec4",
             "a vec3 does not fill a vec4: write vec4(v, 1.0) for a point or vec4(v, 0.0) for a direction"},
    HintRule{"cannot convert from '[^']*float' to '[^']*int'|of type float cannot be assigned to variable of "
             "type int",
             "a float does not fit in an int: declare the variable as float, or convert with int(...)"},

    HintRule{"syntax error.*expecting (?:COMMA or SEMICOLON|',' or ';')",
             "a ';' is missing at the end of the statement before this point{lineBefore}"},
    HintRule{"syntax error, unexpected end of file",
             "the file ends inside a function: a '}' is missing (count the braces of each function)"},
    HintRule{"syntax error",
             "look for a missing ';', ')' or '}' on this line or at the end of the line before{lineBefore}"},

    HintRule{
        R"(^'(\w+)' : no matching overloaded function found|no matching function for call to `(\w+))",
        "no declaration of {name}() takes these arguments: check how many you pass and their types (vec3 "
        "or vec4, float or int)"},
    HintRule{R"(^'(\w+)' : redefinition|`(\w+)' redeclared)",
             "'{name}' is declared twice in the same scope: keep one declaration, or rename one of them"},
    HintRule{R"(^'(\w+)' : function already has a body|function `(\w+)' redefined)",
             "{name}() is defined twice: keep one of the two bodies"},
    HintRule{"Missing entry point|lacks `main'",
             "the shader has no void main(): every shader needs one (check its spelling)"},
    HintRule{R"re(l-value required "(\w+)" \(can't modify shader input\)|read-only variable '(\w+)')re",
             "'{name}' is an input and cannot be changed: copy it into a local variable and change the copy"},
    HintRule{R"re(l-value required "(\w+)" \(can't modify a uniform\))re",
             "'{name}' is a uniform and cannot be changed in the shader: copy it into a local variable and "
             "change the copy"},
    HintRule{"vector swizzle selection out of range|invalid swizzle",
             "the vector has fewer components than the swizzle asks for: a vec3 has .x .y .z but no .w"},
    HintRule{"not enough data provided for construction|too few components to construct",
             "the constructor gets too few components, e.g. vec4(v) with a vec3 v: write vec4(v, 1.0)"},
    HintRule{"function does not return a value|but no return statement",
             "a function with a result type must end with return <value>;"},

    HintRule{
        "'#version' : must occur first|#version must appear on the first line",
        "#version must be the first line of the file, and appear once (only comments and blank lines may "
        "come before it)"},
    HintRule{"version not supported|bad profile name|Supported versions are|not a valid shading language "
             "profile|must be followed by version number|invalid directive: vers",
             "write the first line as #version 330 core"},
    HintRule{"^(?:attribute|varying) deprecated",
             "in #version 330 write `in` instead of `attribute`, and `out` (vertex shader) or `in` (fragment "
             "shader) instead of `varying`"},
    // glslang's parser runs out of stack on thousands of nested parentheses or blocks.
    HintRule{"memory exhausted",
             "the shader nests too deep for the compiler (thousands of nested parentheses or blocks): write it "
             "with fewer levels of nesting"},
};

#undef GRADER_OPERANDS
#undef GRADER_MAT4
#undef GRADER_MAT3
#undef GRADER_VEC4
#undef GRADER_VEC3

struct CompiledRule {
  std::regex pattern;
  std::string_view hint;
};

std::vector<CompiledRule> compileRules() {
  std::vector<CompiledRule> compiled;
  compiled.reserve(kRules.size());
  for (const HintRule& rule : kRules) {
    compiled.push_back(
        {std::regex(rule.pattern.begin(), rule.pattern.end(), std::regex::optimize), rule.hint});
  }
  return compiled;
}

void replaceAll(std::string& text, std::string_view placeholder, const std::string& value) {
  for (std::size_t at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder, at)) {
    text.replace(at, placeholder.size(), value);
    at += value.size();
  }
}

std::string fillIn(std::string_view hint, const std::smatch& match, const Diagnostic& diagnostic) {
  std::string text(hint);
  std::string name;
  for (std::size_t group = 1; group < match.size() && name.empty(); ++group) {
    if (match[group].matched) name = match[group].str();
  }
  const int line = diagnostic.where.line;
  const std::string lineBefore = line > 1 ? " (often the end of line " + std::to_string(line - 1) + ")" : "";
  replaceAll(text, "{name}", name);
  replaceAll(text, "{lineBefore}", lineBefore);
  return text;
}

}  // namespace

std::string hintFor(const Diagnostic& diagnostic) {
  // Compiled once, never changed afterwards.
  static const std::vector<CompiledRule> kCompiledRules = compileRules();
  for (const CompiledRule& rule : kCompiledRules) {
    std::smatch match;
    if (std::regex_search(diagnostic.message, match, rule.pattern))
      return fillIn(rule.hint, match, diagnostic);
  }
  return "";
}

}  // namespace grader::glsl
