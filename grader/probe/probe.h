#pragma once
/// The probe stage: settles by experiment what the names leave open in a binding (bind::Binding::open). The
/// student's program is built once; the harness then runs it on a few probe scenarios with each candidate
/// assignment of roles to the shader's open inputs and uniforms (and, for the light roles, to the values the
/// shader holds: its code constants), and keeps the assignment under which the shader's outputs are the
/// reference's. Each probe isolates a part of the lab's equation, so that the roles are settled a few at a time
/// instead of all at once:
///   geometry   gl_Position in the base scene and under another camera: the position input and the matrices
///   ambient    every material's kd = ks = 0, two ambient lights: the ambient light and matamb
///   diffuse    ka = ks = 0, the light moved and coloured, a non-uniform scale: the light position (given in
///              world space, or sent already in eye space), its colour, kd, the normal and the normal matrix
///   specular   ka = kd = 0, another camera: ks, the shininess, the camera position
/// A candidate that explains its probe is kept ("found by experiment"); when none does (the shader is wrong,
/// not only renamed), the roles stay as the names and the words in them suggest, and the grade shows the
/// mistake. Setting uniforms and drawing again costs about a millisecond a scenario: the names settle most
/// shaders without any experiment, and a shader whose names say nothing costs some tens of experiments.
/// Runs only in the worker process (it calls the GL through ProgramRunner).

#include <cstddef>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/core/result.h"
#include "grader/core/scenario.h"
#include "grader/core/shader_interface.h"
#include "grader/gl/backend.h"
#include "grader/probe/settings.h"
#include "grader/run/harness_run.h"
#include "grader/scene/harness_scene.h"

namespace grader::probe {

/// Runs the student's program with a candidate binding. The worker's runs it on the GL (HarnessRunner); tests
/// give a fake.
class ProgramRunner {
 public:
  virtual ~ProgramRunner() = default;
  /// The captures of `scenarios` under `binding` (one per captured output, see run::BuiltProgram), or the GL's
  /// error.
  virtual Result<std::vector<run::CapturedScenario>> run(const bind::Binding& binding,
                                                         const std::vector<Scenario>& scenarios) = 0;
  /// The captured output colours, in capture order.
  virtual const std::vector<InterfaceVariable>& outputs() const = 0;
};

/// ProgramRunner on a program the GL built (run::buildHarnessProgram).
class HarnessRunner : public ProgramRunner {
 public:
  HarnessRunner(gl::GlBackend& backend, run::BuiltProgram program, const scene::HarnessScene& scene,
                LightSpace lightSpace)
      : backend_(backend), program_(std::move(program)), scene_(scene), lightSpace_(lightSpace) {}
  Result<std::vector<run::CapturedScenario>> run(const bind::Binding& binding,
                                                 const std::vector<Scenario>& scenarios) override;
  const std::vector<InterfaceVariable>& outputs() const override { return program_.outputs; }

 private:
  gl::GlBackend& backend_;
  run::BuiltProgram program_;
  const scene::HarnessScene& scene_;
  LightSpace lightSpace_;
};

/// ProgramRunner on a vertex + fragment pair the GL built for the atlas (raster::buildAtlasProgram): its captures
/// are at the sample scene's points (`samples`), which is the scene the probes must then be given.
class FragmentRunner : public ProgramRunner {
 public:
  FragmentRunner(gl::GlBackend& backend, run::BuiltProgram program, const scene::HarnessScene& scene,
                 const scene::HarnessScene& samples, LightSpace lightSpace)
      : backend_(backend), program_(std::move(program)), scene_(scene), samples_(samples), lightSpace_(lightSpace) {}
  Result<std::vector<run::CapturedScenario>> run(const bind::Binding& binding,
                                                 const std::vector<Scenario>& scenarios) override;
  const std::vector<InterfaceVariable>& outputs() const override { return program_.outputs; }

 private:
  gl::GlBackend& backend_;
  run::BuiltProgram program_;
  const scene::HarnessScene& scene_;
  const scene::HarnessScene& samples_;
  LightSpace lightSpace_;
};

/// Every scenario's outputs under the settled `binding`: the bound output colour, and gl_Position.
run::HarnessRun runScenarios(ProgramRunner& runner, const bind::Binding& binding, const std::vector<Scenario>& scenarios);

/// The probe scenarios made from `base` (the rubric's base scenario): what each step of the search runs.
struct ProbeScenarios {
  std::vector<Scenario> geometry, ambient, diffuse, specular, full;
};
ProbeScenarios makeProbeScenarios(const Scenario& base, const ProbeSettings& settings);

/// Settles binding.open by experiment. Roles bound by name are never changed. Fails only with the GL's error
/// (a draw that failed).
Result<bind::Binding> settleBinding(bind::Binding binding, const ShaderInterface& shader, ProgramRunner& runner,
                                    const scene::HarnessScene& scene, const Scenario& base,
                                    const ProbeSettings& settings, ProbeReport* report = nullptr);

/// The toggles (bool and int uniforms no role binds, and that no scenario of the rubric sets) that change the
/// shader's outputs when flipped from the value the harness gives them (0, or the rubric's). The rubric does not
/// say what each value must do, so the shader is graded in one value, and the student is told which and why:
/// the value given, unless only the other one makes the shader compute the lab's lighting (a `phong` toggle
/// whose false is Lambert: the toggle is then set to it in `binding`) and the value given is not the rubric's
/// ([interface.uniforms] stays the instructor's word). A value that does not match while the
/// graded one does is a warning: that branch was not graded. Fails only with the GL's error.
Result<Diagnostics> settleToggles(bind::Binding& binding, ProgramRunner& runner, const scene::HarnessScene& scene,
                                  const Scenario& base, const std::vector<Scenario>& rubricScenarios,
                                  const ProbeSettings& settings, const std::string& file);

}  // namespace grader::probe
