#pragma once
/// The compare stage: student vs reference, per vertex. The one module that decides whether two sets of
/// outputs agree (tolerances in core/tolerances.h). Colours are clamped to [0,1] first, as a viewer sees
/// them; a NaN colour channel counts as the largest possible error (1).

#include <cstddef>
#include <vector>

#include "grader/core/tolerances.h"
#include "grader/core/vertex_outputs.h"

namespace grader::compare {

struct ColourComparison {
  double maxError = 0.0;        ///< max over vertices and channels, [0,1]
  double rmsError = 0.0;        ///< over vertices and channels
  double shareWithin = 1.0;     ///< share of vertices whose three channels are all within tolerance
  std::size_t worstVertex = 0;  ///< scene-order index of the vertex with maxError
  bool matches = true;          ///< shareWithin >= tolerances.vertexShare
};

struct PositionComparison {
  double maxError = 0.0;     ///< relative, see kPositionTolerance; infinite for a NaN or infinite position
  double shareWithin = 1.0;
  std::size_t worstVertex = 0;
  bool matches = true;
};

/// One scenario's comparison of both outputs.
struct ScenarioComparison {
  ColourComparison colour;
  PositionComparison position;
};

/// Clamps each channel to [0,1]; NaN stays NaN.
glm::dvec3 clampColour(const glm::dvec3& colour);

ColourComparison compareColours(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected,
                                const Tolerances& tolerances);
PositionComparison comparePositions(const std::vector<glm::dvec4>& actual,
                                    const std::vector<glm::dvec4>& expected, const Tolerances& tolerances);
ScenarioComparison compareOutputs(const VertexOutputs& actual, const VertexOutputs& expected,
                                  const Tolerances& tolerances);

}  // namespace grader::compare
