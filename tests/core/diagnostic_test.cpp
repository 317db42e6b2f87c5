#include "grader/core/diagnostic.h"

#include <gtest/gtest.h>

#include "grader/core/glsl_type.h"
#include "grader/core/result.h"

namespace grader {
namespace {

TEST(Diagnostic, FormatsFileLineColumnAndHint) {
  Diagnostic d{Severity::Error, {"shaders/basicLlumShader.vert", 12, 5}, "'L' : undeclared identifier",
               "declare it"};
  EXPECT_EQ(formatDiagnostic(d),
            "shaders/basicLlumShader.vert:12:5: error: 'L' : undeclared identifier\n  hint: declare it");
}

TEST(Diagnostic, LeavesOutUnknownLineAndColumn) {
  Diagnostic d{Severity::Warning, {"a.vert", 0, 0}, "something", ""};
  EXPECT_EQ(formatDiagnostic(d), "a.vert: warning: something");
}

TEST(Result, CarriesValueOrDiagnostics) {
  Result<int> good = 3;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  Result<int> bad = fail("no shader found", {"student/", 0, 0});
  ASSERT_FALSE(bad.ok());
  EXPECT_TRUE(hasErrors(bad.diagnostics()));
  EXPECT_EQ(bad.diagnostics().front().message, "no shader found");
}

TEST(GlslType, NamesRoundTrip) {
  for (GlslType t : {GlslType::Float, GlslType::Vec3, GlslType::Vec4, GlslType::Mat3, GlslType::Mat4}) {
    EXPECT_EQ(parseGlslType(glslTypeName(t)), t);
  }
  EXPECT_EQ(parseGlslType("sampler2D"), std::nullopt);
  EXPECT_EQ(componentCount(GlslType::Mat4), 16);
}

}  // namespace
}  // namespace grader
