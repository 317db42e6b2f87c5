#include "grader/compare/compare.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace grader::compare {
namespace {

double channelError(double actual, double expected, NanPolicy nan) {
  if (std::isnan(actual) || std::isnan(expected)) {
    return nan == NanPolicy::EqualToNan && std::isnan(actual) && std::isnan(expected) ? 0.0 : 1.0;
  }
  return std::abs(actual - expected);
}

}  // namespace

double vertexColourError(const glm::dvec3& actual, const glm::dvec3& expected, NanPolicy nan) {
  const glm::dvec3 a = clampColour(actual);
  const glm::dvec3 e = clampColour(expected);
  return std::max({channelError(a.x, e.x, nan), channelError(a.y, e.y, nan), channelError(a.z, e.z, nan)});
}

double vertexPositionError(const glm::dvec4& actual, const glm::dvec4& expected, NanPolicy nan) {
  double worst = 0.0;
  double scale = 1.0;
  for (int c = 0; c < 4; ++c)
    if (std::isfinite(expected[c])) scale = std::max(scale, std::abs(expected[c]));
  for (int c = 0; c < 4; ++c) {
    if (nan == NanPolicy::EqualToNan && !std::isfinite(actual[c]) &&
        (actual[c] == expected[c] || (std::isnan(actual[c]) && std::isnan(expected[c])))) {
      continue;
    }
    const double error = std::abs(actual[c] - expected[c]) / scale;
    if (!std::isfinite(error)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, error);
  }
  return worst;
}

glm::dvec3 clampColour(const glm::dvec3& c) {
  const auto clamp01 = [](double v) { return std::isnan(v) ? v : std::clamp(v, 0.0, 1.0); };
  return {clamp01(c.x), clamp01(c.y), clamp01(c.z)};
}

ColourComparison compareColours(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected,
                                const Tolerances& tolerances, NonFinite nonFinite) {
  assert(actual.size() == expected.size());
  ColourComparison out;
  if (expected.empty()) return out;
  const auto finite = [](const glm::dvec3& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); };
  double sumSquares = 0.0;
  std::size_t within = 0, judged = 0;
  for (std::size_t v = 0; v < expected.size(); ++v) {
    if (!finite(actual[v])) ++out.nonFiniteVertices;
    if (nonFinite == NonFinite::Skip && (!finite(actual[v]) || !finite(expected[v]))) continue;
    ++judged;
    const glm::dvec3 a = clampColour(actual[v]);
    const glm::dvec3 e = clampColour(expected[v]);
    for (int c = 0; c < 3; ++c) {
      const double error = channelError(a[c], e[c], NanPolicy::LargestError);
      sumSquares += error * error;
    }
    const double worst = vertexColourError(actual[v], expected[v], NanPolicy::LargestError);
    if (worst <= tolerances.colour) ++within;
    if (worst > out.maxError) {
      out.maxError = worst;
      out.worstVertex = v;
    }
  }
  if (2 * judged < expected.size()) {  // only reachable with NonFinite::Skip
    out.shareWithin = 0.0;
    out.matches = false;
    return out;
  }
  out.rmsError = std::sqrt(sumSquares / (3.0 * static_cast<double>(judged)));
  out.shareWithin = static_cast<double>(within) / static_cast<double>(judged);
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
    const glm::dvec4& p = actual[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w)) ++out.nonFiniteVertices;
    const double worst = vertexPositionError(actual[v], expected[v], NanPolicy::LargestError);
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
