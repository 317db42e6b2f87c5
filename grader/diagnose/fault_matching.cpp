#include "grader/diagnose/fault_matching.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "grader/compare/compare.h"
#include "grader/diagnose/constant_material.h"

namespace grader::diagnose {
namespace {

using model::FaultId;
using model::FaultSet;

enum class Output { Colour, Position };

/// |cos(N, L)| under which a vertex is on the edge between lit and unlit: a float shader's N.L there may have
/// either sign (a light in the plane of a flat face), so conditions on it may go either way.
constexpr double kEdge = 1e-5;
/// Fits whose residuals differ by less than this are equally good (float noise): what students are seen to do
/// decides their order.
constexpr double kSameFit = 1e-5;

/// The end of the explanations that fit as well as the first (which fits best), within float noise.
std::vector<FaultMatch>::iterator endOfEquallyGood(std::vector<FaultMatch>& matches) {
  if (matches.empty()) return matches.end();
  const double best = matches.front().residual;
  return std::partition_point(matches.begin(), matches.end(),
                              [&](const FaultMatch& m) { return m.residual <= best + kSameFit; });
}

/// Faults that only touch the specular term: no-ops for a Lambert rubric.
bool specularOnly(FaultId f) {
  switch (model::faultInfo(f).point) {
    case model::MutationPoint::SpecularMaterial:
    case model::MutationPoint::SpecularLight:
    case model::MutationPoint::SpecularTerm:
    case model::MutationPoint::SpecularNDotL:
    case model::MutationPoint::SpecularRDotV:
    case model::MutationPoint::SpecularShininessZero:
    case model::MutationPoint::Exponent:
    case model::MutationPoint::Reflect:
    case model::MutationPoint::V:
    case model::MutationPoint::HalfVector: return true;
    default:
      return f == FaultId::SpecularReplacesColour || f == FaultId::SpecularReplacesLitColour || f == FaultId::OnlySpecularTerm;
  }
}

/// The prior of a fault: what real students do most comes first when two explanations fit as well.
int prior(FaultId f) {
  const model::FaultInfo info = model::faultInfo(f);
  return info.generated ? 2 : info.observed ? 0 : 1;
}

int prior(const FaultSet& faults) {
  int p = 0;
  for (FaultId f : faults.list()) p += prior(f);
  return p;
}

/// Evaluates candidate fault sets against the student, one output kind at a time.
class Matcher {
 public:
  Matcher(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
          const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
          const Tolerances& tolerances, const std::vector<VertexOutputs>* reference)
      : scene_(scene), scenarios_(scenarios), student_(student), correct_(correct), tolerances_(tolerances),
        reference_(reference != nullptr && reference->size() == scenarios.size() ? reference : nullptr) {
    const std::size_t n = scene.vertexCount();
    for (std::size_t o = 0; o < scene.objects.size(); ++o)
      for (std::size_t i = 0; i < scene.objects[o].mesh.positions.size(); ++i) vertexObject_.push_back({o, i});
    // A stride coprime with n visits every vertex once, hopping across objects from the start.
    std::size_t stride = 7919 % n;
    while (stride == 0 || std::gcd(stride, n) != 1) ++stride;
    for (std::size_t k = 0; k < n; ++k) order_.push_back((k * stride) % n);
    allowedMisses_ = static_cast<std::size_t>(std::floor((1.0 - tolerances.vertexShare) * static_cast<double>(n)));
    scenarioOrder_.resize(scenarios.size());
    std::iota(scenarioOrder_.begin(), scenarioOrder_.end(), std::size_t{0});
    hot_.resize(scenarios.size());
    shaders_.resize(scene.objects.size());
    hotMark_.assign(scenarios.size(), std::vector<char>(n, 0));
  }

  /// The RMS error when `faults` explains `output` in every scenario; nullopt as soon as one scenario
  /// has more disagreeing vertices than the tolerance allows.
  std::optional<double> explains(const FaultSet& faults, Output output, bool useReference = true) {
    ++tried_;
    candidate_ = correct_;
    candidate_.faults = faults;
    double sumSquares = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < scenarioOrder_.size(); ++k) {
      const std::size_t s = scenarioOrder_[k];
      const Scenario& scenario = scenarios_[s];
      // The correct model's outputs are known when the caller computed them; any other set is shaded.
      const VertexOutputs* known = faults.empty() && useReference && reference_ != nullptr ? &(*reference_)[s] : nullptr;
      // An object's shader is set up when one of its vertices is first visited: most candidates are dropped
      // within a few vertices, of fewer objects than the scene has.
      for (std::optional<model::ObjectShader>& shader : shaders_) shader.reset();
      missed_.clear();
      // The vertices that rejected the last candidate in this scenario come first: a candidate close to the
      // truth (one of two faults right) agrees almost everywhere, and those vertices are where it does not. Only
      // when the search stops changes; the residual sums every vertex either way.
      const std::vector<std::size_t>& hot = hot_[s];
      const std::size_t visits = hot.size() + order_.size();
      for (std::size_t step = 0; step < visits; ++step) {
        const std::size_t v = step < hot.size() ? hot[step] : order_[step - hot.size()];
        if (step >= hot.size() && hotMark_[s][v]) continue;  // visited first already
        double error = 0.0;
        bool onTheEdge = false;  // dot(N, L) about 0: a float shader may take either side of a condition on it
        if (known != nullptr) {
          error = output == Output::Colour
                      ? compare::vertexColourError(student_[s].colour[v], known->colour[v], compare::NanPolicy::EqualToNan)
                      : compare::vertexPositionError(student_[s].clipPosition[v], known->clipPosition[v],
                                                     compare::NanPolicy::EqualToNan);
        } else {
          const auto [o, i] = vertexObject_[v];
          const scene::Mesh& mesh = scene_.objects[o].mesh;
          if (!shaders_[o]) shaders_[o].emplace(scenario.objects[o], scenario, candidate_);
          const model::ShadedVertex predicted = shaders_[o]->shade(mesh, i);
          onTheEdge = output == Output::Colour && std::abs(predicted.cosNL) < kEdge;
          error = output == Output::Colour
                      ? compare::vertexColourError(student_[s].colour[v], predicted.colour(), compare::NanPolicy::EqualToNan)
                      : compare::vertexPositionError(student_[s].clipPosition[v], predicted.clipPosition,
                                                     compare::NanPolicy::EqualToNan);
        }
        const double tolerance = output == Output::Colour ? tolerances_.colour : tolerances_.position;
        if (!(error <= tolerance) && !onTheEdge) {
          missed_.push_back(v);
          if (missed_.size() > allowedMisses_) {
            // Try this scenario, and these vertices, first next time: they tell candidates apart.
            std::rotate(scenarioOrder_.begin(), scenarioOrder_.begin() + static_cast<std::ptrdiff_t>(k),
                        scenarioOrder_.begin() + static_cast<std::ptrdiff_t>(k) + 1);
            remember(s);
            return std::nullopt;
          }
        }
        if (std::isfinite(error)) {
          sumSquares += error * error;
          ++count;
        }
      }
    }
    return count == 0 ? 0.0 : std::sqrt(sumSquares / static_cast<double>(count));
  }

  /// Every smallest set (up to maxFaults) of `faults` that explains `output`.
  OutputDiagnosis search(const std::vector<FaultId>& faults, Output output, std::size_t maxFaults) {
    OutputDiagnosis result;
    const auto tryCandidate = [&](const FaultSet& candidate) {
      if (std::optional<double> residual = explains(candidate, output))
        result.matches.push_back({candidate, *residual});
    };
    tryCandidate({});
    // The caller's reference outputs cannot tell which vertices are on the edge between lit and unlit: before the
    // correct model is given up, it is shaded and held to the same rule as every fault.
    if (result.matches.empty() && reference_ != nullptr)
      if (std::optional<double> residual = explains({}, output, /*useReference=*/false)) result.matches.push_back({{}, *residual});
    if (result.matches.empty() && maxFaults >= 1) {
      // Every single is tried, to report each one that explains the outputs.
      for (FaultId f : faults) tryCandidate({f});
    }
    if (result.matches.empty() && maxFaults >= 2) {
      for (std::size_t a = 0; a < faults.size(); ++a)
        for (std::size_t b = a + 1; b < faults.size(); ++b) {
          // One point of the equation holds one variant: such a pair is no shader.
          if (model::faultInfo(faults[a]).point == model::faultInfo(faults[b]).point) continue;
          tryCandidate({faults[a], faults[b]});
        }
    }
    // Best fit first; the fits as good as the best (within float noise) are ordered by what students are seen
    // to do.
    std::stable_sort(result.matches.begin(), result.matches.end(),
                     [](const FaultMatch& x, const FaultMatch& y) { return x.residual < y.residual; });
    std::stable_sort(result.matches.begin(), endOfEquallyGood(result.matches),
                     [](const FaultMatch& x, const FaultMatch& y) { return prior(x.faults) < prior(y.faults); });
    return result;
  }

  std::size_t tried() const { return tried_; }

 private:
  struct VertexRef {
    std::size_t object;
    std::size_t index;
  };

  const scene::HarnessScene& scene_;
  const std::vector<Scenario>& scenarios_;
  const std::vector<VertexOutputs>& student_;
  const model::ReferenceSettings& correct_;
  const Tolerances& tolerances_;
  const std::vector<VertexOutputs>* reference_;
  std::vector<VertexRef> vertexObject_;
  std::vector<std::size_t> order_;
  std::vector<std::size_t> scenarioOrder_;
  model::ReferenceSettings candidate_;                       ///< the reference with the candidate's faults
  std::vector<std::optional<model::ObjectShader>> shaders_;  ///< per object, for candidate_ in one scenario
  std::vector<std::vector<std::size_t>> hot_;  ///< per scenario: the vertices that rejected the last candidate
  std::vector<std::vector<char>> hotMark_;     ///< per scenario and vertex: in hot_

  std::vector<std::size_t> missed_;            ///< the vertices the candidate being tried missed, in one scenario

  /// The vertices the candidate just dropped missed in `scenario` come first from now on.
  void remember(std::size_t scenario) {
    for (std::size_t v : hot_[scenario]) hotMark_[scenario][v] = 0;
    hot_[scenario].assign(missed_.begin(), missed_.end());
    for (std::size_t v : missed_) hotMark_[scenario][v] = 1;
  }
  std::size_t allowedMisses_ = 0;
  std::size_t tried_ = 0;
};

}  // namespace

void preferEvidence(OutputDiagnosis& diagnosis, const std::function<bool(FaultId)>& pointed) {
  if (!diagnosis.ambiguous()) return;
  const auto shown = [&](const FaultMatch& m) {
    const std::vector<FaultId> faults = m.faults.list();
    return std::all_of(faults.begin(), faults.end(), pointed);
  };
  std::stable_partition(diagnosis.matches.begin(), endOfEquallyGood(diagnosis.matches), shown);
}

std::vector<FaultId> applicableFaults(const model::ReferenceSettings& settings) {
  std::vector<FaultId> faults;
  for (FaultId f : model::allFaults()) {
    if (model::perFragmentOnly(f) && !settings.perFragment) continue;
    if (settings.model == model::LightingModel::Lambert && specularOnly(f)) continue;
    // With the half vector there is no reflect(); the "blinn-phong" fault would name the reference itself.
    if (settings.model == model::LightingModel::BlinnPhong &&
        (f == FaultId::ReflectWrongSign || f == FaultId::BlinnPhong))
      continue;
    // A light given in eye space has no view product to leave out or to transpose.
    if (settings.lightSpace == LightSpace::Eye && (f == FaultId::LightNotInEyeSpace || f == FaultId::LightRowVector))
      continue;
    if (settings.constants.colour && f == FaultId::LightColourIgnored) continue;
    if (settings.constants.ambient && f == FaultId::AmbientLightIgnored) continue;
    // Tried only with a material fitted to the student's outputs (matchFaults).
    if (f == FaultId::MaterialsConstant) continue;
    faults.push_back(f);
  }
  return faults;
}

Diagnosis matchFaults(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                      const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                      const Tolerances& tolerances, const MatchOptions& options) {
  std::vector<FaultId> colourFaults, positionFaults;
  for (FaultId f : applicableFaults(correct)) (model::affectsPositionOnly(f) ? positionFaults : colourFaults).push_back(f);
  Matcher matcher(scene, scenarios, student, correct, tolerances, options.reference);
  Diagnosis diagnosis;
  diagnosis.colour = matcher.search(colourFaults, Output::Colour, options.maxFaults);
  diagnosis.position = matcher.search(positionFaults, Output::Position, options.maxFaults);
  diagnosis.candidatesTried = matcher.tried();
  if (!diagnosis.colour.explained()) {
    // The objects' materials may never reach the lighting: the shader then has one material of its own.
    if (const std::optional<Material> constant = estimateConstantMaterial(scene, scenarios, student, correct)) {
      model::ReferenceSettings withConstant = correct;
      withConstant.constantMaterial = *constant;
      Matcher constantMatcher(scene, scenarios, student, withConstant, tolerances, options.reference);
      const std::vector<FaultId> faults{FaultId::MaterialsConstant};
      // The fault alone: the fit assumed no other (a pair would need its own fit).
      OutputDiagnosis colour = constantMatcher.search(faults, Output::Colour, 1);
      diagnosis.candidatesTried += constantMatcher.tried();
      if (colour.explained()) {
        diagnosis.colour = std::move(colour);
        diagnosis.constantMaterial = *constant;
      }
    }
  }
  return diagnosis;
}

}  // namespace grader::diagnose
