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
  std::size_t nonFiniteVertices = 0;  ///< vertices whose raw `actual` colour has a NaN or infinite channel
};

struct PositionComparison {
  double maxError = 0.0;     ///< relative, see kPositionTolerance; infinite for a NaN or infinite position
  double shareWithin = 1.0;
  std::size_t worstVertex = 0;
  bool matches = true;
  std::size_t nonFiniteVertices = 0;  ///< vertices whose `actual` position has a NaN or infinite coordinate
};

/// One scenario's comparison of both outputs.
struct ScenarioComparison {
  ColourComparison colour;
  PositionComparison position;
};

/// Clamps each channel to [0,1]; NaN stays NaN.
glm::dvec3 clampColour(const glm::dvec3& colour);

/// How a NaN counts. Grading: as the largest error (a viewer sees garbage where the reference has a
/// colour). Fault matching: a NaN the faulty model predicts explains a NaN the student's shader produced.
enum class NanPolicy { LargestError, EqualToNan };

/// The error at one vertex: the largest channel difference of the clamped colours, in [0,1].
double vertexColourError(const glm::dvec3& actual, const glm::dvec3& expected, NanPolicy nan);
/// The error at one vertex: the largest clip-coordinate difference / max(1, |expected|); infinite for a
/// non-finite position (unless both are the same non-finite value and nan is EqualToNan).
double vertexPositionError(const glm::dvec4& actual, const glm::dvec4& expected, NanPolicy nan);

/// How compareColours treats vertices whose raw colour is NaN or infinite on either side.
enum class NonFinite {
  Compare,  ///< compared as they are: a NaN is the largest error (grading against the reference)
  Skip,     ///< left out (relations between a student's own outputs, where a NaN another term made says
            ///< nothing about the relation); with fewer than half the vertices left, nothing matches
};

ColourComparison compareColours(const std::vector<glm::dvec3>& actual, const std::vector<glm::dvec3>& expected,
                                const Tolerances& tolerances, NonFinite nonFinite = NonFinite::Compare);
PositionComparison comparePositions(const std::vector<glm::dvec4>& actual,
                                    const std::vector<glm::dvec4>& expected, const Tolerances& tolerances);
ScenarioComparison compareOutputs(const VertexOutputs& actual, const VertexOutputs& expected,
                                  const Tolerances& tolerances);

}  // namespace grader::compare
