#pragma once
/// What the probe stage (probe.h) needs and reports, without the GL: the parent sends the settings to the
/// worker and reads the report back (sandbox/protocol.h).

#include <cstddef>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/tolerances.h"
#include "grader/model/lighting_model.h"

namespace grader::probe {

/// What the experiments need of the rubric: the reference the shader must match.
struct ProbeSettings {
  std::vector<model::LightingModel> models{model::LightingModel::Phong};  ///< the rubric's, then those it accepts
  LightSpace lightSpace = LightSpace::World;
  /// The light values the rubric fixes (rubric::Rubric::FixedLight): the probes do not change them, and the
  /// reference ignores the shader's constants for them.
  bool fixedPosition = false, fixedColour = false, fixedAmbient = false;
  Light rubricLight;
  bool lightMayBeSentInEyeSpace = true;  ///< rubric::Rubric::lightMayBeSentInEyeSpace
  bool perFragment = false;  ///< the fragment path: the probes accept every correct variant (model::correctVariants)
  Tolerances tolerances;
};

/// What the experiments did, for `grader check -v` and the benchmarks.
struct ProbeReport {
  std::size_t experiments = 0;  ///< program runs (one probe set each)
  /// Every probe matched under the settled binding: the shader is right under it (it may still be wrong
  /// elsewhere, in what the probes do not exercise; the scenarios decide).
  bool explained = false;
  bool ran = false;  ///< false when the names left nothing open
};

}  // namespace grader::probe
