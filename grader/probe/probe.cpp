#include "grader/probe/probe.h"

#include "grader/raster/atlas_run.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "grader/compare/compare.h"
#include "grader/scene/scenarios.h"

namespace grader::probe {
namespace {

using bind::Binding;
using bind::BindingKind;
using bind::Evidence;
using rubric::Role;

/// Most program runs one step may try before it leaves its questions to the names.
constexpr std::size_t kMaxRunsPerStep = 48;
/// Most candidate assignments one step weighs (constants cost no program run, only the reference's).
constexpr std::size_t kMaxCombinationsPerStep = 4096;
/// Most assignments of the open inputs to the attribute roles tried (4 open inputs: 4! = 24).
constexpr std::size_t kMaxAttributeAssignments = 24;
/// The prior of a slot candidate: above every constant's (a uniform the program sets is what the lab asks
/// for), plus what its name suggests.
constexpr double kSlotPrior = 0.5;
constexpr double kNamedConstantPrior = 0.4;  ///< a constant the shader holds in a named variable
constexpr double kLiteralPrior = 0.3;        ///< a literal, a macro
/// How strongly a name must suggest a role for it to be bound by its name alone when no experiment explains
/// the outputs.
constexpr double kHintToBind = 0.7;
/// Colours closer than this are alike (Search::sameColours): float arithmetic of the same expressions gives the
/// same bits; this only absorbs a GL that reorders them.
constexpr double kViewIndependence = 1e-6;

/// One candidate answer to a question: bind a slot (an open variable) to a role, a role to a constant the
/// shader holds, or nothing.
struct Choice {
  enum class Kind { Slot, Constant, None } kind = Kind::None;
  Role role = Role::Position;  ///< the role bound (a light position slot may be bound as LightPositionEye)
  std::string slot;
  CodeConstant constant;
  double prior = 0.0;
};

/// Which source plays `role`: one of `choices`.
struct Question {
  Role role = Role::Position;
  std::vector<Choice> choices;
};

/// A step: questions settled together on the same probes.
struct Step {
  const char* name = "";
  std::vector<Question> questions;
  const std::vector<Scenario>* probes = nullptr;
  bool geometry = false;  ///< compares gl_Position (else the output colour)
};

const InterfaceVariable* variableNamed(const ShaderInterface& shader, const std::string& name) {
  for (const std::vector<InterfaceVariable>* list : {&shader.inputs, &shader.uniforms})
    for (const InterfaceVariable& v : *list)
      if (v.name == name) return &v;
  return nullptr;
}

bool isOpen(const std::vector<Role>& roles, Role role) {
  return std::find(roles.begin(), roles.end(), role) != roles.end();
}

bool fits(Role role, GlslType type) {
  const std::vector<GlslType>& types = bind::typesFor(role);
  return std::find(types.begin(), types.end(), type) != types.end();
}

/// The open slots (inputs when `inputs`, else uniforms) that can play `role`, as choices.
std::vector<Choice> slotChoices(const Binding& binding, const ShaderInterface& shader, Role role, bool inputs,
                                Role boundAs) {
  std::vector<Choice> choices;
  for (const std::string& name : inputs ? binding.open.inputs : binding.open.uniforms) {
    const InterfaceVariable* v = variableNamed(shader, name);
    if (v == nullptr || !fits(boundAs, v->type)) continue;
    Choice c;
    c.kind = Choice::Kind::Slot;
    c.role = boundAs;
    c.slot = name;
    c.prior = kSlotPrior + bind::nameHint(boundAs, name) + (boundAs == role ? 0.0 : -0.01);
    choices.push_back(std::move(c));
  }
  return choices;
}

/// The shader's constants that can hold `role`: vec3 values, vec4 ones (a point with w = 1 for the light
/// position; any for a colour) and, for a colour, a float as vec3(x).
std::vector<Choice> constantChoices(const Binding& binding, const ShaderInterface& shader, Role role) {
  std::vector<Choice> choices;
  for (const CodeConstant& k : binding.constants) {
    CodeConstant value = k;
    if (k.type == GlslType::Vec4) {
      if (role == Role::LightPosition && k.value[3] != 1.0) continue;
      value.type = GlslType::Vec3;
      value.value.resize(3);
    } else if (k.type == GlslType::Float) {
      if (role == Role::LightPosition) continue;
      value.type = GlslType::Vec3;
      value.value = {k.value[0], k.value[0], k.value[0]};
    }
    if (role != Role::LightPosition &&
        std::any_of(value.value.begin(), value.value.end(), [](double v) { return v < 0.0 || v > 1.0; }))
      continue;  // not a colour
    if (std::all_of(value.value.begin(), value.value.end(), [](double v) { return v == 0.0; })) continue;
    Choice c;
    c.kind = Choice::Kind::Constant;
    c.role = role;
    c.constant = std::move(value);
    c.prior = kLiteralPrior;
    for (const ConstantGlobal& g : shader.constants)
      if (g.value == k.value) c.prior = kNamedConstantPrior + 0.05 * bind::nameHint(role, g.name);
    // Dedupe: a vec4 and a vec3 of the same xyz, a float and its vec3.
    const bool seen = std::any_of(choices.begin(), choices.end(),
                                  [&](const Choice& other) { return other.constant.value == c.constant.value; });
    if (!seen) choices.push_back(std::move(c));
  }
  return choices;
}

Choice noneChoice(Role role) {
  Choice c;
  c.role = role;
  return c;
}

/// The candidate binding a combination gives.
Binding applied(const Binding& from, const ShaderInterface& shader, const std::vector<const Choice*>& combination,
                const std::vector<Question>& questions, Evidence evidence) {
  Binding b = from;
  for (std::size_t q = 0; q < questions.size(); ++q) {
    const Choice& c = *combination[q];
    switch (c.kind) {
      case Choice::Kind::Slot: bind::bindVariable(b, shader, c.role, c.slot, evidence); break;
      case Choice::Kind::Constant: bind::bindConstant(b, c.role, c.constant, evidence); break;
      case Choice::Kind::None: break;
    }
  }
  return b;
}

/// What a candidate binding feeds the program: which slot plays which role (constants change only the
/// reference, so candidates that differ only in them share one program run).
std::string runKey(const Binding& b) {
  std::string key;
  for (const bind::RoleBinding& r : b.roles)
    if (r.kind == BindingKind::Attribute || r.kind == BindingKind::Uniform || r.kind == BindingKind::Output)
      key += std::string(rubric::roleKey(r.role)) + "=" + r.name + ";";
  if (b.normalMatrixSpace == bind::NormalMatrixSpace::World) key += "normal-matrix-space=world;";
  return key;
}

model::ReferenceSettings referenceFor(const Binding& b, const ProbeSettings& settings, model::LightingModel m) {
  model::ReferenceSettings reference;
  reference.model = m;
  reference.lightSpace = settings.lightSpace;
  reference.constants = b.lightConstants();
  if (settings.fixedPosition) reference.constants.position.reset();
  if (settings.fixedColour) reference.constants.colour.reset();
  if (settings.fixedAmbient) reference.constants.ambient.reset();
  reference.rubricLight = settings.rubricLight;
  reference.perFragment = settings.perFragment;
  return reference;
}

std::size_t outputIndex(const Binding& b, const ProgramRunner& runner) {
  const std::string& name = b.of(Role::OutputColour).name;
  for (std::size_t o = 0; o < runner.outputs().size(); ++o)
    if (runner.outputs()[o].name == name) return o;
  return 0;
}

/// How well a candidate explains one step's probes.
struct Fit {
  std::size_t matched = 0;   ///< probes that match
  double error = 0.0;        ///< summed RMS error over the probes (colour, or position)
  bool all(std::size_t probes) const { return matched == probes; }
};

void enumerate(const std::vector<Question>& questions, std::size_t at, std::vector<const Choice*>& chosen,
               std::set<std::string>& usedSlots, std::size_t limit, std::vector<std::vector<const Choice*>>& out) {
  if (out.size() >= limit) return;
  if (at == questions.size()) {
    out.push_back(chosen);
    return;
  }
  for (const Choice& c : questions[at].choices) {
    const bool slot = c.kind == Choice::Kind::Slot;
    if (slot && !usedSlots.insert(c.slot).second) continue;
    chosen.push_back(&c);
    enumerate(questions, at + 1, chosen, usedSlots, limit, out);
    chosen.pop_back();
    if (slot) usedSlots.erase(c.slot);
  }
}

/// Every combination of one choice per question (no slot used twice), at most `limit`, the most likely first
/// (the highest summed prior).
std::vector<std::vector<const Choice*>> combinationsByPrior(const std::vector<Question>& questions, std::size_t limit) {
  std::vector<std::vector<const Choice*>> out;
  std::vector<const Choice*> chosen;
  std::set<std::string> used;
  enumerate(questions, 0, chosen, used, limit, out);
  const auto priorOf = [](const std::vector<const Choice*>& combination) {
    double sum = 0.0;
    for (const Choice* c : combination) sum += c->prior;
    return sum;
  };
  std::stable_sort(out.begin(), out.end(), [&](const auto& a, const auto& b) { return priorOf(a) > priorOf(b); });
  return out;
}

class Search {
 public:
  Search(const ShaderInterface& shader, ProgramRunner& runner, const scene::HarnessScene& scene,
         const ProbeSettings& settings, ProbeReport& report)
      : shader_(shader), runner_(runner), scene_(scene), settings_(settings), report_(report) {}

  /// The step's settled binding: the first candidate (by prior) that explains every probe of the step
  /// (evidence Experiment), else the questions left to what the names suggest (byNames). Fails only with the
  /// GL's error.
  Result<Binding> settle(const Binding& from, const Step& step, bool* explained) {
    *explained = step.questions.empty();
    if (step.questions.empty()) return from;
    const std::vector<std::vector<const Choice*>> combinations =
        combinationsByPrior(step.questions, kMaxCombinationsPerStep);

    std::size_t runs = 0;
    for (const std::vector<const Choice*>& combination : combinations) {
      Binding candidate = applied(from, shader_, combination, step.questions, Evidence::Experiment);
      const std::string key = runKey(candidate);
      if (captures_.count(key + step.name) == 0) {
        if (runs >= kMaxRunsPerStep) continue;
        ++runs;
        ++report_.experiments;
        Result<std::vector<run::CapturedScenario>> captured = runner_.run(candidate, *step.probes);
        if (!captured) return captured.failure();
        captures_[key + step.name] = std::move(captured).value();
      }
      const Fit fit = judge(candidate, captures_.at(key + step.name), step);
      if (fit.all(step.probes->size())) {
        *explained = true;
        return candidate;
      }
    }
    return byNames(from, step);
  }

  /// The binding `b` explains every probe of `probes` (colour), for the final check.
  Result<bool> explains(const Binding& b, const std::vector<Scenario>& probes) {
    ++report_.experiments;
    Result<std::vector<run::CapturedScenario>> captured = runner_.run(b, probes);
    if (!captured) return captured.failure();
    Step step;
    step.probes = &probes;
    return judge(b, *captured, step).all(probes.size());
  }

  /// A NormalMatrix uniform is sent in eye space (the lab's), unless that does not explain the diffuse probes and
  /// the shader lights in world space: with the world-space normal matrix (which does not depend on the view),
  /// its diffuse shading does not depend on the view matrix at all, not even on a view that stretches space, and
  /// the normal matrix changes it. An eye-space NormalMatrix would then be the only thing of its lighting that
  /// the view reaches: normals in eye space against a light and vertex in world space, which no program means.
  /// A shader that brings the product to eye space itself (mat3(view) * NormalMatrix * normal), or whose light
  /// or vertex is in eye space, reads the view: it is graded with the lab's NormalMatrix, as its name promises.
  /// Asked only once every other role is settled (an open view or TG reads as 0, and a shader reading nothing of
  /// the view would look as if it lit in world space), and only of a shader with a model matrix uniform; the
  /// world-space matrix must explain at least as many probes as the eye-space one.
  Result<Binding> settleNormalMatrixSpace(Binding b, const std::vector<Scenario>& diffuseProbes) {
    if (b.of(Role::NormalMatrix).kind != BindingKind::Uniform || b.of(Role::Model).kind != BindingKind::Uniform ||
        b.normalMatrixSpace == bind::NormalMatrixSpace::World)
      return b;
    Result<std::vector<run::CapturedScenario>> eye = runner_.run(b, diffuseProbes);
    if (!eye) return eye.failure();
    ++report_.experiments;
    Step step;
    step.probes = &diffuseProbes;
    const Fit eyeFit = judge(b, *eye, step);
    if (eyeFit.all(diffuseProbes.size())) return b;

    Binding world = b;
    world.normalMatrixSpace = bind::NormalMatrixSpace::World;
    std::vector<Scenario> stretched = diffuseProbes;
    for (const Scenario& s : diffuseProbes) {
      stretched.push_back(s);
      stretched.back().view = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.7, 0.6)) * s.view;
    }
    Result<std::vector<run::CapturedScenario>> inWorld = runner_.run(world, stretched);
    if (!inWorld) return inWorld.failure();
    ++report_.experiments;
    const std::size_t output = outputIndex(b, runner_);
    bool normalMatrixMatters = false, readsTheView = false;
    for (std::size_t p = 0; p < diffuseProbes.size(); ++p) {
      const std::vector<glm::dvec3>& asEye = (*eye)[p].colours[output];
      const std::vector<glm::dvec3>& asWorld = (*inWorld)[p].colours[output];
      const std::vector<glm::dvec3>& viewStretched = (*inWorld)[p + diffuseProbes.size()].colours[output];
      normalMatrixMatters = normalMatrixMatters || !sameColours(asEye, asWorld);
      readsTheView = readsTheView || !sameColours(asWorld, viewStretched);
    }
    const std::vector<run::CapturedScenario> worldProbes(inWorld->begin(),
                                                         inWorld->begin() + static_cast<std::ptrdiff_t>(diffuseProbes.size()));
    const bool noWorse = judge(world, worldProbes, step).matched >= eyeFit.matched;
    return normalMatrixMatters && !readsTheView && noWorse ? world : b;
  }

  /// Of the slots `settled` bound in this step, those the step's output does not depend on (setting them to
  /// 0 changes nothing) are left open again: the step only proves what it exercises.
  Result<Binding> keepOnlyWhatMatters(const Binding& before, Binding settled, const Step& step) {
    Result<std::vector<run::CapturedScenario>> reference = runner_.run(settled, *step.probes);
    if (!reference) return reference.failure();
    ++report_.experiments;
    for (const Role role : rubric::allRoles()) {
      const bind::RoleBinding& now = settled.of(role);
      if (now.kind != BindingKind::Uniform || before.of(role).kind == now.kind) continue;
      Binding without = settled;
      bind::RoleBinding& r = without.of(role);
      const std::string name = r.name;
      const GlslType type = r.type;
      r = bind::RoleBinding{};
      r.role = role;
      without.extraUniforms.push_back({name, type, 0, {}, true, {}});
      Result<std::vector<run::CapturedScenario>> captured = runner_.run(without, *step.probes);
      if (!captured) return captured.failure();
      ++report_.experiments;
      if (samePositions(*captured, *reference)) {
        settled = std::move(without);
        settled.open.uniforms.push_back(name);
        settled.open.roles.push_back(role);
      }
    }
    return settled;
  }

 private:
  /// Colours alike up to float reordering; a NaN is alike only to a NaN.
  static bool sameColours(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t v = 0; v < a.size(); ++v)
      for (int c = 0; c < 3; ++c) {
        const double x = a[v][c], y = b[v][c];
        if (std::isnan(x) || std::isnan(y) ? std::isnan(x) != std::isnan(y) : !(std::abs(x - y) <= kViewIndependence || x == y))
          return false;
      }
    return true;
  }

  static bool samePositions(const std::vector<run::CapturedScenario>& a, const std::vector<run::CapturedScenario>& b) {
    for (std::size_t s = 0; s < a.size(); ++s)
      if (a[s].clipPositions != b[s].clipPositions) return false;
    return true;
  }

  /// Leaves the step's questions to the names: each role takes its strongest-hinted slot (evidence Hint),
  /// when one is strong enough.
  Binding byNames(const Binding& from, const Step& step) {
    Binding b = from;
    for (const Question& q : step.questions) {
      const Choice* best = nullptr;
      for (const Choice& c : q.choices)
        if (c.kind == Choice::Kind::Slot && c.prior >= kSlotPrior + kHintToBind && (best == nullptr || c.prior > best->prior))
          best = &c;
      if (best == nullptr || b.of(best->role).kind != BindingKind::Absent) continue;
      const bool stillOpen = std::find(b.open.inputs.begin(), b.open.inputs.end(), best->slot) != b.open.inputs.end() ||
                             std::find(b.open.uniforms.begin(), b.open.uniforms.end(), best->slot) != b.open.uniforms.end();
      if (stillOpen) bind::bindVariable(b, shader_, best->role, best->slot, Evidence::Hint);
    }
    return b;
  }

  Fit judge(const Binding& candidate, const std::vector<run::CapturedScenario>& captured, const Step& step) const {
    Fit fit;
    const std::size_t output = outputIndex(candidate, runner_);
    for (std::size_t p = 0; p < step.probes->size(); ++p) {
      const Scenario& probe = (*step.probes)[p];
      const VertexOutputs actual = run::outputsOf(captured[p], output);
      double best = std::numeric_limits<double>::infinity();
      bool matched = false;
      std::vector<model::ReferenceSettings> references;
      for (const model::LightingModel m : settings_.models)
        for (model::ReferenceSettings& r : model::correctVariants(referenceFor(candidate, settings_, m)))
          references.push_back(std::move(r));
      for (const model::ReferenceSettings& reference : references) {
        const VertexOutputs expected = model::evaluateScenario(scene_, probe, reference);
        if (step.geometry) {
          const compare::PositionComparison c = compare::comparePositions(actual.clipPosition, expected.clipPosition,
                                                                          settings_.tolerances);
          matched = matched || c.matches;
          best = std::min(best, std::isfinite(c.maxError) ? c.maxError : 1e30);
        } else {
          const compare::ColourComparison c = compare::compareColours(actual.colour, expected.colour, settings_.tolerances);
          matched = matched || c.matches;
          best = std::min(best, c.rmsError);
        }
        if (matched) break;
      }
      fit.matched += matched ? 1 : 0;
      fit.error += best;
    }
    return fit;
  }

  const ShaderInterface& shader_;
  ProgramRunner& runner_;
  const scene::HarnessScene& scene_;
  const ProbeSettings& settings_;
  ProbeReport& report_;
  std::map<std::string, std::vector<run::CapturedScenario>> captures_;
};

/// A question with the open slots that can play `role` (as `boundAs`), the shader's constants when the role
/// may be one, and "nothing" last.
Question question(const Binding& b, const ShaderInterface& shader, Role role, bool inputs, bool constants) {
  Question q;
  q.role = role;
  q.choices = slotChoices(b, shader, role, inputs, role);
  if (constants) {
    std::vector<Choice> held = constantChoices(b, shader, role);
    q.choices.insert(q.choices.end(), held.begin(), held.end());
  }
  q.choices.push_back(noneChoice(role));
  return q;
}

bool hasChoices(const Question& q) { return q.choices.size() > 1; }

void zeroMaterials(Scenario& s, bool ambient, bool diffuse, bool specular) {
  for (ObjectPose& o : s.objects) {
    if (ambient) o.material.ambient = glm::dvec3(0.0);
    if (diffuse) o.material.diffuse = glm::dvec3(0.0);
    if (specular) o.material.specular = glm::dvec3(0.0);
  }
}

}  // namespace

Result<std::vector<run::CapturedScenario>> HarnessRunner::run(const bind::Binding& binding,
                                                              const std::vector<Scenario>& scenarios) {
  return run::captureScenarios(backend_, program_, binding, scene_, scenarios, lightSpace_);
}

Result<std::vector<run::CapturedScenario>> FragmentRunner::run(const bind::Binding& binding,
                                                               const std::vector<Scenario>& scenarios) {
  return raster::captureScenarios(backend_, program_, binding, scene_, samples_, scenarios, lightSpace_);
}

run::HarnessRun runScenarios(ProgramRunner& runner, const bind::Binding& binding, const std::vector<Scenario>& scenarios) {
  return run::collectOutputs(runner.run(binding, scenarios), runner.outputs(), binding);
}

ProbeScenarios makeProbeScenarios(const Scenario& base, const ProbeSettings& settings) {
  // Another camera, another light (when the rubric lets the harness move it), a non-uniform scale: each
  // changes what a wrong role assignment would get wrong.
  scene::ScenarioChange orbit;
  orbit.id = "probe-camera";
  orbit.camera = scene::ScenarioChange::Camera{75.0, 35.0, 10.0, 12.0};
  scene::ScenarioChange moved = orbit;
  moved.id = "probe-moved";
  if (!settings.fixedPosition)
    moved.lightPosition = settings.lightSpace == LightSpace::World ? glm::dvec3(-5.0, 4.0, 2.5) : glm::dvec3(1.5, 2.0, -1.0);
  if (!settings.fixedColour) moved.lightColour = glm::dvec3(0.9, 0.55, 0.3);
  if (!settings.fixedAmbient) moved.ambient = glm::dvec3(0.35, 0.25, 0.3);
  moved.scale = glm::dvec3(1.5, 0.6, 1.1);

  ProbeScenarios p;
  const Scenario camera = scene::changedScenario(base, orbit);
  const Scenario other = scene::changedScenario(base, moved);
  p.geometry = {base, other};
  for (const Scenario& s : {base, other}) {
    Scenario ambient = s, diffuse = s, specular = s;
    zeroMaterials(ambient, false, true, true);
    zeroMaterials(diffuse, true, false, true);
    zeroMaterials(specular, true, true, false);
    p.ambient.push_back(std::move(ambient));
    p.diffuse.push_back(std::move(diffuse));
    p.specular.push_back(std::move(specular));
  }
  p.specular.push_back(camera);
  zeroMaterials(p.specular.back(), true, true, false);
  p.full = {base, other};
  return p;
}

Result<bind::Binding> settleBinding(bind::Binding binding, const ShaderInterface& shader, ProgramRunner& runner,
                                    const scene::HarnessScene& scene, const Scenario& base,
                                    const ProbeSettings& settings, ProbeReport* reportOut) {
  ProbeReport report;
  const auto finish = [&](Binding b) -> Result<bind::Binding> {
    if (reportOut != nullptr) *reportOut = report;
    return b;
  };
  const bool namedNormalMatrix = binding.of(Role::NormalMatrix).kind == BindingKind::Uniform;
  if (binding.open.empty() && !namedNormalMatrix) return finish(std::move(binding));
  report.ran = true;
  const ProbeScenarios probes = makeProbeScenarios(base, settings);
  Search search(shader, runner, scene, settings, report);
  if (namedNormalMatrix && binding.open.empty()) {
    Result<Binding> spaced = search.settleNormalMatrixSpace(std::move(binding), probes.diffuse);
    if (!spaced) return spaced.failure();
    binding = std::move(spaced).value();
    Result<bool> full = search.explains(binding, probes.full);
    if (!full) return full.failure();
    report.explained = *full;
    return finish(std::move(binding));
  }

  // The output colour: the one named, else each candidate in turn (by what its name suggests).
  std::vector<std::string> outputs = binding.open.outputs;
  std::stable_sort(outputs.begin(), outputs.end(), [](const std::string& a, const std::string& b) {
    return bind::nameHint(Role::OutputColour, a) > bind::nameHint(Role::OutputColour, b);
  });
  if (outputs.empty()) outputs.push_back("");

  std::optional<Binding> fallback;
  for (const std::string& output : outputs) {
    Binding b = binding;
    if (!output.empty()) bind::bindVariable(b, shader, Role::OutputColour, output, Evidence::Experiment);
    bool everyStep = true;

    // Geometry: the position input and the matrices gl_Position is made of.
    Step geometry;
    geometry.name = "geometry";
    geometry.probes = &probes.geometry;
    geometry.geometry = true;
    if (isOpen(b.open.roles, Role::Position)) geometry.questions.push_back(question(b, shader, Role::Position, true, false));
    for (const Role m : {Role::Projection, Role::View, Role::Model, Role::ModelView, Role::ModelViewProjection}) {
      if (b.of(m).kind != BindingKind::Absent) continue;
      Question q = question(b, shader, m, false, false);
      if (hasChoices(q)) geometry.questions.push_back(std::move(q));
    }
    bool explained = false;
    if (!geometry.questions.empty()) {
      Result<Binding> settled = search.settle(b, geometry, &explained);
      if (!settled) return settled.failure();
      if (explained) {
        settled = search.keepOnlyWhatMatters(b, std::move(settled).value(), geometry);
        if (!settled) return settled.failure();
      }
      b = std::move(settled).value();
      everyStep = everyStep && explained;
    }

    // The lighting: attributes first (each assignment of the open inputs), then the steps that isolate terms.
    Step attributes;
    for (const Role a : {Role::Normal, Role::MaterialAmbient, Role::MaterialDiffuse, Role::MaterialSpecular,
                         Role::MaterialShininess}) {
      if (!isOpen(b.open.roles, a)) continue;
      Question q = question(b, shader, a, true, false);
      if (hasChoices(q)) attributes.questions.push_back(std::move(q));
    }
    const std::vector<std::vector<const Choice*>> assignments =
        combinationsByPrior(attributes.questions, kMaxAttributeAssignments);

    std::optional<Binding> firstTry;
    bool lightingExplained = false;
    for (const std::vector<const Choice*>& assignment : assignments) {
      Binding l = applied(b, shader, assignment, attributes.questions, Evidence::Experiment);
      bool all = true;

      Step ambient;
      ambient.name = "ambient";
      ambient.probes = &probes.ambient;
      if (isOpen(l.open.roles, Role::AmbientLight)) ambient.questions.push_back(question(l, shader, Role::AmbientLight, false, true));
      if (isOpen(l.open.roles, Role::MaterialAmbient)) {
        Question q = question(l, shader, Role::MaterialAmbient, false, false);
        if (hasChoices(q)) ambient.questions.push_back(std::move(q));
      }
      Result<Binding> a = search.settle(l, ambient, &explained);
      if (!a) return a.failure();
      l = std::move(a).value();
      all = all && explained;

      Step diffuse;
      diffuse.name = "diffuse";
      diffuse.probes = &probes.diffuse;
      if (isOpen(l.open.roles, Role::LightPosition) && l.of(Role::LightPositionEye).kind == BindingKind::Absent) {
        Question q = question(l, shader, Role::LightPosition, false, true);
        if (settings.lightSpace == LightSpace::World && settings.lightMayBeSentInEyeSpace) {
          std::vector<Choice> eye = slotChoices(l, shader, Role::LightPosition, false, Role::LightPositionEye);
          q.choices.insert(q.choices.begin() + static_cast<std::ptrdiff_t>(q.choices.size() - 1), eye.begin(), eye.end());
        }
        diffuse.questions.push_back(std::move(q));
      }
      if (isOpen(l.open.roles, Role::LightColour)) diffuse.questions.push_back(question(l, shader, Role::LightColour, false, true));
      for (const Role r : {Role::MaterialDiffuse, Role::NormalMatrix, Role::View, Role::Model, Role::ModelView}) {
        if (l.of(r).kind != BindingKind::Absent) continue;
        Question q = question(l, shader, r, false, false);
        if (hasChoices(q)) diffuse.questions.push_back(std::move(q));
      }
      Result<Binding> d = search.settle(l, diffuse, &explained);
      if (!d) return d.failure();
      l = std::move(d).value();
      all = all && explained;

      Step specular;
      specular.name = "specular";
      specular.probes = &probes.specular;
      for (const Role r : {Role::MaterialSpecular, Role::MaterialShininess, Role::CameraPosition}) {
        if (l.of(r).kind != BindingKind::Absent) continue;
        Question q = question(l, shader, r, false, false);
        if (hasChoices(q)) specular.questions.push_back(std::move(q));
      }
      Result<Binding> s = search.settle(l, specular, &explained);
      if (!s) return s.failure();
      l = std::move(s).value();
      all = all && explained;

      if (!firstTry) firstTry = l;
      if (all) {
        b = std::move(l);
        lightingExplained = true;
        break;
      }
    }
    if (!lightingExplained && firstTry) b = std::move(*firstTry);
    everyStep = everyStep && lightingExplained;

    if (everyStep) {
      Result<bool> full = search.explains(b, probes.full);
      if (!full) return full.failure();
      if (*full) {
        report.explained = true;
        return finish(std::move(b));
      }
    }
    if (!fallback) fallback = std::move(b);
  }
  // The normal matrix was tried in eye space only, while the other roles were being settled.
  const bool wasEye = fallback->normalMatrixSpace == bind::NormalMatrixSpace::Eye;
  Result<Binding> spaced = search.settleNormalMatrixSpace(std::move(*fallback), probes.diffuse);
  if (!spaced) return spaced.failure();
  if (wasEye && spaced->normalMatrixSpace == bind::NormalMatrixSpace::World) {
    Result<bool> full = search.explains(*spaced, probes.full);
    if (!full) return full.failure();
    report.explained = *full;
  }
  return finish(std::move(spaced).value());
}

Result<Diagnostics> settleToggles(bind::Binding& binding, ProgramRunner& runner, const scene::HarnessScene& scene,
                                  const Scenario& base, const std::vector<Scenario>& rubricScenarios,
                                  const ProbeSettings& settings, const std::string& file) {
  Diagnostics notes;
  const ProbeScenarios probes = makeProbeScenarios(base, settings);
  ProbeReport unused;
  const ShaderInterface noQuestions;  // the search only judges here: it asks nothing of the shader
  Search search(noQuestions, runner, scene, settings, unused);
  for (bind::ExtraUniform& extra : binding.extraUniforms) {
    if (!extra.live || (extra.type != GlslType::Bool && extra.type != GlslType::Int)) continue;
    const bool setByRubric = std::any_of(rubricScenarios.begin(), rubricScenarios.end(), [&](const Scenario& s) {
      return std::any_of(s.uniforms.begin(), s.uniforms.end(), [&](const UniformOverride& u) { return u.name == extra.name; });
    });
    if (setByRubric) continue;
    const bool givenByRubric = !extra.value.empty();  // [interface.uniforms]: the instructor's value stays
    const double given = givenByRubric ? extra.value[0] : 0.0;
    const double other = given == 0.0 ? 1.0 : 0.0;
    Scenario flipped = base;
    flipped.uniforms.push_back({extra.name, {other}});
    Result<std::vector<run::CapturedScenario>> captured = runner.run(binding, {base, flipped});
    if (!captured) return captured.failure();
    const run::CapturedScenario& a = (*captured)[0];
    const run::CapturedScenario& b = (*captured)[1];
    if (a.colours == b.colours && a.clipPositions == b.clipPositions) continue;

    // The toggle matters: which of its values gives the lab's lighting? Its value is set either way, so the
    // note below is the only one about it (an unset toggle gets "the harness sets it to 0").
    extra.value = {given};
    const auto explainsWith = [&](double value) -> Result<bool> {
      bind::Binding with = binding;
      for (bind::ExtraUniform& e : with.extraUniforms)
        if (e.name == extra.name) e.value = {value};
      return search.explains(with, probes.full);
    };
    Result<bool> givenExplains = explainsWith(given);
    if (!givenExplains) return givenExplains.failure();
    Result<bool> otherExplains = explainsWith(other);
    if (!otherExplains) return otherExplains.failure();
    const auto text = [&](double value) {
      return extra.type == GlslType::Bool ? std::string(value == 0.0 ? "false" : "true")
                                          : std::to_string(static_cast<long long>(value));
    };
    const std::string is = extra.name + " = ";
    if (*givenExplains && !*otherExplains) {
      notes.push_back({Severity::Warning, {extra.file.empty() ? file : extra.file, extra.line, 0},
                       "uniform '" + extra.name + "' changes what your shader computes: with " + is + text(given) +
                           " it matches the reference and was graded so; with " + is + text(other) + " it does not, "
                           "and the rubric does not say what that value must do, so that branch was not graded "
                           "(your instructor may look at it)",
                       ""});
    } else if (!*givenExplains && *otherExplains && givenByRubric) {
      notes.push_back({Severity::Note, {extra.file.empty() ? file : extra.file, extra.line, 0},
                       "uniform '" + extra.name + "' changes what your shader computes: it was graded with " + is +
                           text(given) + ", the value the rubric gives it (with " + is + text(other) + " your "
                           "shader would compute the lab's lighting)",
                       ""});
    } else if (!*givenExplains && *otherExplains) {
      extra.value = {other};
      notes.push_back({Severity::Note, {extra.file.empty() ? file : extra.file, extra.line, 0},
                       "uniform '" + extra.name + "' changes what your shader computes: it was graded with " + is +
                           text(other) + ", the value with which it computes the lab's lighting (with " + is +
                           text(given) + " it does not, and the rubric does not say what that value must do)",
                       ""});
    } else if (*givenExplains) {
      notes.push_back({Severity::Note, {extra.file.empty() ? file : extra.file, extra.line, 0},
                       "uniform '" + extra.name + "' changes how your shader computes, and with either value it "
                           "matches the reference: it was graded with " + is + text(given),
                       ""});
    } else {
      notes.push_back({Severity::Note, {extra.file.empty() ? file : extra.file, extra.line, 0},
                       "uniform '" + extra.name + "' changes what your shader computes, and the rubric does not say "
                           "what each of its values must do: it was graded with " + is + text(given) + " only",
                       ""});
    }
  }
  return notes;
}

}  // namespace grader::probe
