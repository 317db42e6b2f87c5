#include "grader/compare/compare.h"

#include <gtest/gtest.h>

#include <limits>

namespace grader::compare {
namespace {

TEST(Compare, IdenticalColoursMatch) {
  const std::vector<glm::dvec3> c{{0.1, 0.2, 0.3}, {0.5, 0.5, 0.5}};
  const ColourComparison r = compareColours(c, c, {});
  EXPECT_EQ(r.maxError, 0.0);
  EXPECT_EQ(r.shareWithin, 1.0);
  EXPECT_TRUE(r.matches);
}

TEST(Compare, ColoursAreClampedAsAViewerSeesThem) {
  // 1.7 and 1.2 both show as white; -0.3 and 0 both as black.
  const ColourComparison r = compareColours({{1.7, -0.3, 0.5}}, {{1.2, 0.0, 0.5}}, {});
  EXPECT_EQ(r.maxError, 0.0);
  EXPECT_TRUE(r.matches);
}

TEST(Compare, AMissingAmbientTermOfFourHundredthsIsCaught) {
  // ka * Ia = 0.2 * 0.2 at every vertex: small, but everywhere.
  std::vector<glm::dvec3> expected(100, glm::dvec3(0.3)), actual(100, glm::dvec3(0.26));
  const ColourComparison r = compareColours(actual, expected, {});
  EXPECT_NEAR(r.maxError, 0.04, 1e-12);
  EXPECT_NEAR(r.rmsError, 0.04, 1e-12);
  EXPECT_EQ(r.shareWithin, 0.0);
  EXPECT_FALSE(r.matches);
}

TEST(Compare, NaNCountsAsTheLargestError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ColourComparison r = compareColours({{0.5, nan, 0.5}, {0.1, 0.1, 0.1}}, {{0.5, 0.5, 0.5}, {0.1, 0.1, 0.1}}, {});
  EXPECT_EQ(r.maxError, 1.0);
  EXPECT_EQ(r.worstVertex, 0u);
  EXPECT_EQ(r.shareWithin, 0.5);
}

TEST(Compare, NonFiniteVerticesCanBeLeftOut) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<glm::dvec3> a{{nan, 0, 0}, {0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}}, b{{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}};
  EXPECT_FALSE(compareColours(a, b, {}).matches);
  EXPECT_TRUE(compareColours(a, b, {}, NonFinite::Skip).matches);
  const std::vector<glm::dvec3> mostlyNan{{nan, 0, 0}, {nan, 0, 0}, {0.3, 0.3, 0.3}};
  EXPECT_FALSE(compareColours(mostlyNan, b, {}, NonFinite::Skip).matches);  // too few vertices left to judge
}

TEST(Compare, AFewVerticesOffTheTerminatorDoNotFailAScenario) {
  std::vector<glm::dvec3> expected(1000, glm::dvec3(0.5)), actual = expected;
  actual[10] = glm::dvec3(0.9);  // one vertex of 1000: 99.9% within
  const ColourComparison r = compareColours(actual, expected, {});
  EXPECT_FALSE(r.maxError <= kColourTolerance);
  EXPECT_EQ(r.worstVertex, 10u);
  EXPECT_TRUE(r.matches);
  actual[11] = actual[12] = actual[13] = actual[14] = actual[15] = glm::dvec3(0.9);  // 0.6% off
  EXPECT_FALSE(compareColours(actual, expected, {}).matches);
}

TEST(Compare, PositionErrorIsRelativeToTheCoordinateMagnitude) {
  const PositionComparison close = comparePositions({{100.001, 0, 0, 1}}, {{100.0, 0, 0, 1}}, {});
  EXPECT_NEAR(close.maxError, 1e-5, 1e-9);
  EXPECT_TRUE(close.matches);
  const PositionComparison far = comparePositions({{0.5, 0, 0, 1}}, {{0.5, 0, -2.0, 2.0}}, {});
  EXPECT_NEAR(far.maxError, 1.0, 1e-12);
  EXPECT_FALSE(far.matches);
}

TEST(Compare, InfinitePositionsNeverMatch) {
  const double inf = std::numeric_limits<double>::infinity();
  const PositionComparison r = comparePositions({{inf, 0, 0, 1}}, {{0, 0, 0, 1}}, {});
  EXPECT_EQ(r.maxError, inf);
  EXPECT_FALSE(r.matches);
}

TEST(Compare, TolerancesComeFromTheCaller) {
  Tolerances loose;
  loose.colour = 0.05;
  EXPECT_TRUE(compareColours({{0.26, 0.26, 0.26}}, {{0.3, 0.3, 0.3}}, loose).matches);
}

}  // namespace
}  // namespace grader::compare
