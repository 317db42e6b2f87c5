#include "grader/compare/compare.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace grader::compare {
namespace {

double channelError(double actual, double expected) {
  if (std::isnan(actual) || std::isnan(expected)) return 1.0;
  return std::abs(actual - expected);
}

}  // namespace

glm::dvec3 clampColour(const glm::dvec3& c) {
  const auto clamp01 = [](double v) { return std::isnan(v) ? v : std::clamp(v, 0.0, 1.0); };
  return {clamp01(c.x), clamp01(c.y), clamp01(c.z)};
}

ColourComparison compareColours(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected,
                                const Tolerances& tolerances) {
  assert(actual.size() == expected.size());
  ColourComparison out;
  if (expected.empty()) return out;
  double sumSquares = 0.0;
  std::size_t within = 0;
  for (std::size_t v = 0; v < expected.size(); ++v) {
    const glm::dvec3 a = clampColour(actual[v]);
    const glm::dvec3 e = clampColour(expected[v]);
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double error = channelError(a[c], e[c]);
      sumSquares += error * error;
      worst = std::max(worst, error);
    }
    if (worst <= tolerances.colour) ++within;
    if (worst > out.maxError) {
      out.maxError = worst;
      out.worstVertex = v;
    }
  }
  out.rmsError = std::sqrt(sumSquares / (3.0 * static_cast<double>(expected.size())));
  out.shareWithin = static_cast<double>(within) / static_cast<double>(expected.size());
  out.matches = out.shareWithin >= tolerances.vertexShare;
  return out;
}

PositionComparison comparePositions(const std::vector<glm::dvec4>& actual,
                                    const std::vector<glm::dvec4>& expected, const Tolerances& tolerances) {
  assert(actual.size() == expected.size());
  PositionComparison out;
  if (expected.empty()) return out;
  std::size_t within = 0;
  for (std::size_t v = 0; v < expected.size(); ++v) {
    const double scale = std::max({1.0, std::abs(expected[v].x), std::abs(expected[v].y), std::abs(expected[v].z),
                                   std::abs(expected[v].w)});
    double worst = 0.0;
    for (int c = 0; c < 4; ++c) {
      const double error = std::abs(actual[v][c] - expected[v][c]) / scale;
      worst = std::isfinite(error) ? std::max(worst, error) : std::numeric_limits<double>::infinity();
    }
    if (worst <= tolerances.position) ++within;
    if (worst > out.maxError) {
      out.maxError = worst;
      out.worstVertex = v;
    }
  }
  out.shareWithin = static_cast<double>(within) / static_cast<double>(expected.size());
  out.matches = out.shareWithin >= tolerances.vertexShare;
  return out;
}

ScenarioComparison compareOutputs(const VertexOutputs& actual, const VertexOutputs& expected,
                                  const Tolerances& tolerances) {
  return {compareColours(actual.colour, expected.colour, tolerances),
          comparePositions(actual.clipPosition, expected.clipPosition, tolerances)};
}

}  // namespace grader::compare
