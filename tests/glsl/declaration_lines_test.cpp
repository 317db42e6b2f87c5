#include "grader/glsl/declaration_lines.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace grader::glsl {
namespace {

std::optional<int> lineOf(const std::string& text, const std::string& name) {
  const auto lines = findGlobalDeclarationLines(text);
  const auto found = lines.find(name);
  if (found == lines.end()) return std::nullopt;
  return found->second;
}

TEST(FindGlobalDeclarationLines, FindsEachDeclarator) {
  const std::string text =
      "#version 330 core\n"                     // 1
      "in vec3 vertex;\n"                       // 2
      "uniform mat4 proj, view,\n"              // 3
      "             TG;\n"                      // 4
      "layout(location = 0) in vec3 normal;\n"  // 5
      "vec3 a = vec3(1.0), b = a;\n"            // 6
      "uniform float weights[4];\n";            // 7
  EXPECT_EQ(lineOf(text, "vertex"), 2);
  EXPECT_EQ(lineOf(text, "proj"), 3);
  EXPECT_EQ(lineOf(text, "view"), 3);
  EXPECT_EQ(lineOf(text, "TG"), 4);
  EXPECT_EQ(lineOf(text, "normal"), 5);
  EXPECT_EQ(lineOf(text, "location"), std::nullopt);  // inside the layout's parentheses
  EXPECT_EQ(lineOf(text, "a"), 6);
  EXPECT_EQ(lineOf(text, "b"), 6);
  EXPECT_EQ(lineOf(text, "weights"), 7);
}

TEST(FindGlobalDeclarationLines, SkipsCommentsDirectivesBodiesAndParameters) {
  const std::string text =
      "// uniform vec3 posFocus; (old)\n"          // 1
      "/* in vec3 matamb;\n"                       // 2
      "   still a comment */ in vec3 matdiff;\n"   // 3
      "#define posFocus \\\n"                      // 4
      "   colour\n"                                // 5
      "struct Light { vec3 position; };\n"         // 6
      "vec3 Lambert(vec3 NormSCO, vec3 L) {\n"     // 7
      "  vec3 colRes = matdiff; return colRes;\n"  // 8
      "}\n"                                        // 9
      "uniform vec3 posFocus;\n"                   // 10
      "  # pragma debug(on)\n"                     // 11
      "float x = 2.0;\n"                           // 12
      "out vec3 matamb;\n";                        // 13
  EXPECT_EQ(lineOf(text, "matdiff"), 3);
  EXPECT_EQ(lineOf(text, "posFocus"), 10);
  EXPECT_EQ(lineOf(text, "position"), std::nullopt);
  EXPECT_EQ(lineOf(text, "NormSCO"), std::nullopt);
  EXPECT_EQ(lineOf(text, "colRes"), std::nullopt);
  EXPECT_EQ(lineOf(text, "Lambert"), 7);
  EXPECT_EQ(lineOf(text, "x"), 12);
  EXPECT_EQ(lineOf(text, "matamb"), 13);
  EXPECT_EQ(lineOf(text, "debug"), std::nullopt);
}

TEST(FindGlobalDeclarationLines, InitialisersDoNotDeclare) {
  const std::string text =
      "vec3 colFocus = vec3(0.8);\n"
      "vec3 llum = colFocus * 1e-3 + vec3(.5);\n"
      "vec3 colFocusCopy;\n";
  EXPECT_EQ(lineOf(text, "colFocus"), 1);
  EXPECT_EQ(lineOf(text, "llum"), 2);
  EXPECT_EQ(lineOf(text, "colFocusCopy"), 3);
  EXPECT_EQ(lineOf(text, "e"), std::nullopt);  // part of the number 1e-3
}

}  // namespace
}  // namespace grader::glsl
