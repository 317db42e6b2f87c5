#pragma once
/// Power analysis of a rubric: for each catalogue fault, would this rubric's scenarios catch it, name it,
/// and which criteria would it cost? Each fault is switched on in the CPU model, its outputs (in a GL's
/// float precision) are handed to the fault matcher and the scorer as if a student's, and the outcome is
/// compared with the truth. Pairs of faults (at different points of the equation) can be analysed too.

#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/diagnose/fault_matching.h"
#include "grader/rubric/rubric.h"
#include "grader/scene/harness_scene.h"

namespace grader::score {

struct FaultPower {
  model::FaultSet faults;                      ///< the truth
  bool detected = false;                       ///< the outputs differ from the correct shader's somewhere
  bool recognised = false;                     ///< the diagnosis is exactly the truth, with no alternative
  bool explainedBySmaller = false;             ///< a smaller set explains it (a pair acting as one fault)
  std::vector<model::FaultSet> alternatives;   ///< other sets that explain it equally (indistinguishable)
  std::vector<std::string> failedCriteria;     ///< criterion ids it fails
  double pointsLost = 0.0;
  double searchSeconds = 0.0;                  ///< the fault matcher's time for this case
};

struct PowerAnalysis {
  std::vector<FaultPower> singles;  ///< one per applicable fault, in catalogue order
  std::vector<FaultPower> pairs;    ///< every pair of applicable faults at two points, when asked for
};

PowerAnalysis analysePower(const rubric::Rubric& rubric, const scene::HarnessScene& scene,
                           const std::vector<Scenario>& scenarios, bool includePairs);

}  // namespace grader::score
