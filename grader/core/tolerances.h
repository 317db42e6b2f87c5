#pragma once
/// Every tolerance the grader compares with: its name, its unit and why it has this value. A rubric can
/// override them ([tolerances] in rubrics/README.md); nothing else in the code holds a tolerance.

namespace grader {

/// Per colour channel, on colours clamped to [0,1] (what a viewer sees). A correct shader in float
/// precision differs from the double-precision model by < 1e-5; a missing ambient term (ka*Ia) can be
/// as small as 0.01-0.04, so the tolerance must stay well below that.
inline constexpr double kColourTolerance = 2e-3;

/// Per clip-space coordinate, relative: |student - reference| / max(1, |reference|). Float gl_Position
/// agrees with the model to ~1e-6.
inline constexpr double kPositionTolerance = 1e-4;

/// Share of a scenario's vertices that must be within tolerance for the scenario to match. Not 1: a
/// vertex exactly on the terminator (dot(N,L) ~ 0) may switch the specular test either way in float.
inline constexpr double kVertexShareToMatch = 0.995;

/// Agreement the reference GLSL shaders must reach against the CPU model (tests only), per channel and
/// per clip coordinate. Measured ~3e-6.
inline constexpr double kReferenceAgreement = 1e-4;

struct Tolerances {
  double colour = kColourTolerance;          ///< per channel, [0,1] clamped colours
  double position = kPositionTolerance;      ///< relative, per clip coordinate
  double vertexShare = kVertexShareToMatch;  ///< in (0,1]
};

}  // namespace grader
