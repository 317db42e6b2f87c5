// `grader rubric check`: what an instructor sees before grading with a rubric.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace grader::e2e {
namespace {

using testing::HasSubstr;

TEST(RubricCheck, ShowsRolesCriteriaAndWhatTheScenariosCatch) {
  const CliRun run = runGrader("rubric check builtin:lab-3.1-phong");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("light: a scene light in world space (SCA) at (3, 6, 6)"));
  EXPECT_THAT(run.out, HasSubstr("  normal               required  normal, N\n"));
  EXPECT_THAT(run.out, HasSubstr("  sum                   10  (assignment.total = 10)"));
  EXPECT_THAT(run.out, HasSubstr("  normal-matrix-no-inverse-transpose   yes       yes     ambient-diffuse, specular (-6)"));
  EXPECT_THAT(run.out, HasSubstr("  position-without-proj                yes       yes     position (-1)"));
  // The error model: every fault detected; two pairs of faults are the same function of the inputs
  // (reflect(L, N) with V is reflect(-L, N) with -V; normal * NormalMatrix is inverse(mat3(view * TG)) * normal).
  EXPECT_THAT(run.out, HasSubstr("79 of 79 faults detected, 75 named exactly, 4 named together with a fault that "
                                 "gives the same outputs"));
  EXPECT_THAT(run.out, HasSubstr("  v-reversed                           yes       ambiguous specular (-2.75)\n"
                                 "      cannot be told apart from: reflect-wrong-sign\n"));
}

TEST(RubricCheck, ARubricFileWithAnErrorIsAUsageError) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("rubric-check-" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << "[assignment]\nid = \"x\"\ntitle = \"x\"\nmodel = \"gouraud\"\ntotal = 1\n";
  const CliRun run = runGrader("rubric check " + shellQuote(file.string()));
  std::filesystem::remove(file);
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_THAT(run.err, HasSubstr(":4:9: error: 'assignment.model' is \"gouraud\"\n  hint: use \"lambert\", \"phong\" or \"blinn-phong\""));
}

}  // namespace
}  // namespace grader::e2e
