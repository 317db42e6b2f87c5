// Benchmarks of grading one submission, as ratios measured in one run (the machine is shared and noisy:
// every figure is a median over the repetitions, and each ratio compares medians of the same run).
//
//   worker job / GL floor   the worker's whole job for one shader (read, prepare, glslang validate, bind,
//                           build the draws, GL compile + link, every scenario's transform-feedback
//                           captures) against the bare GL work for the same shader: compile + link, first
//                           draw, every capture, with the draws prepared beforehand. Both under the fast GL
//                           settings the workers use (GALLIVM_PERF=nopt, sandbox::GlSettings) and under
//                           Mesa's defaults, each in processes of its own (Mesa reads them once), in
//                           alternating rounds; the grader is set against both floors.
//   grader side             the parent's work after the worker (pipeline::judgeOutputs): reference model,
//                           compare, score, diagnosis, metamorphic checks, per-term split.
//   full grading / floor    the worker job plus the grader side, per repetition: one submission's whole
//                           grading in a warm worker against the bare GL work.
//   diagnosis search        fault matching alone (every single fault and every pair, colour and position)
//                           for a correct shader, a one-fault shader and outputs no fault explains.
//   cold check              `grader check` of one submission, process start to exit (exec of the worker
//                           included), under both settings (GRADER_GL_SETTINGS=mesa-default for Mesa's).
//   binding                 the name pass alone (bind::bindInterface) for the sample, whose names settle
//                           everything, against its whole job; and the whole job of the same shader with every
//                           uniform renamed to names the rubric does not list (and the ambient light written as
//                           a literal), whose binding is settled by experiment (probe/), against the named one.
//
// Usage: grading_bench [repetitions]   (default 15). Run the release build with MESA_SHADER_CACHE_DISABLE=true.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <regex>

#include "bench/measure.h"
#include "grader/bind/binding.h"
#include "grader/glsl/source.h"
#include "grader/sandbox/worker_job.h"
#include "grader/diagnose/fault_matching.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/load.h"
#include "grader/run/harness_run.h"
#include "grader/scene/fragment_samples.h"
#include "grader/scene/scenarios.h"

namespace {

using namespace grader;
using bench::median;
using bench::runProcess;
using bench::seconds;

/// What one process measures under one GL setting: per repetition the worker job, the floor, the grader side
/// and the renamed shader's job; then the experiments its binding took.
struct GlFigures {
  std::vector<double> job, floor, graderSide, renamedJob;
  double experiments = 0.0;
  std::vector<double> flat() const {
    std::vector<double> out;
    for (const std::vector<double>* v : {&job, &floor, &graderSide, &renamedJob}) out.insert(out.end(), v->begin(), v->end());
    out.push_back(experiments);
    return out;
  }
  void addFlat(const std::vector<double>& values, std::size_t repetitions) {
    if (values.size() != 4 * repetitions + 1) return;
    const std::array<std::vector<double>*, 4> into{&job, &floor, &graderSide, &renamedJob};
    for (std::size_t k = 0; k < 4; ++k)
      into[k]->insert(into[k]->end(), values.begin() + static_cast<long>(k * repetitions),
                      values.begin() + static_cast<long>((k + 1) * repetitions));
    experiments = values.back();
  }
};

struct Bench {
  std::string sample, source;
  rubric::Rubric rubric = *rubric::builtInRubric(rubric::kDefaultRubricId);
  scene::HarnessScene scene = scene::makeHarnessScene();
  std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  pipeline::GradingSetup setup = pipeline::makeGradingSetup(rubric, GRADER_WORKER_EXE);
  sandbox::WorkerRequest request() const {
    return {sample, "basicLlumShader.vert", "", "", rubric.roles, rubric.uniforms, scenarios, rubric.derived,
            setup.probe, setup.probeBase, std::nullopt, 256};
  }
};

/// `repetitions` of the GL figures in this process under its GL settings (set before: bench::useFastGl).
GlFigures measureGl(const Bench& b, std::size_t repetitions) {
  GlFigures f;
  const glsl::GlslangProcess glslang;
  const scene::HarnessScene samples = scene::fragmentSampleScene(b.scene);
  sandbox::WorkerContext context{glslang, b.scene, samples, nullptr, std::nullopt};
  const sandbox::WorkerRequest request = b.request();
  // Warm the worker as a batch would be: glslang's tables and the GL context exist before the first job.
  const sandbox::WorkerResult warm = sandbox::performJob(context, request, [](const std::string&) {});
  if (warm.status != sandbox::WorkerStatus::Ok) {
    std::fprintf(stderr, "the sample did not run: %s\n", sandbox::workerStatusName(warm.status));
    std::_Exit(1);
  }
  gl::GlBackend& backend = *context.backend;
  const std::vector<std::vector<gl::DrawBatch>> batches =
      run::harnessDrawBatches(*warm.binding, b.scene, b.scenarios, LightSpace::World);
  const gl::ProgramSource program = run::harnessProgram(b.source, *warm.binding);
  // The same shader under names no rubric lists, its ambient light a literal: bound by experiment.
  std::string renamedSource = b.source;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"proj", "PM"}, {"view", "VM"}, {"TG", "MM"}, {"posFocus", "u_a"}, {"colFocus", "u_b"}}) {
    renamedSource = std::regex_replace(renamedSource, std::regex("\\b" + from + "\\b"), to);
  }
  renamedSource = std::regex_replace(renamedSource, std::regex("uniform vec3 llumAmbient;"), "");
  renamedSource = std::regex_replace(renamedSource, std::regex("\\bllumAmbient\\b"), "vec3(0.2)");
  const std::string renamedFile = "/tmp/grading-bench-renamed-" + std::to_string(::getpid()) + ".vert";
  std::ofstream(renamedFile) << renamedSource;
  sandbox::WorkerRequest renamedRequest = request;
  renamedRequest.shaderFile = renamedFile;
  for (std::size_t i = 0; i < repetitions; ++i) {
    // Alternate the order, so that neither side always runs on a warmer machine.
    const auto measureFloor = [&] {
      f.floor.push_back(seconds([&] {
        const gl::ProgramBuild build = backend.buildProgram(program);
        for (const std::vector<gl::DrawBatch>& scenarioBatches : batches)
          for (const gl::DrawBatch& batch : scenarioBatches) (void)backend.capture(*build.program, batch);
        backend.releaseProgram(*build.program);
      }));
    };
    sandbox::WorkerResult result;
    const auto measureJob = [&] {
      f.job.push_back(seconds([&] { result = sandbox::performJob(context, request, [](const std::string&) {}); }));
    };
    if (i % 2 == 0) {
      measureFloor();
      measureJob();
    } else {
      measureJob();
      measureFloor();
    }
    f.graderSide.push_back(seconds([&] {
      pipeline::SubmissionResult judged;
      pipeline::judgeOutputs(b.setup, result, judged);
      if (judged.score.points != b.rubric.totalPoints) std::fprintf(stderr, "unexpected score %g\n", judged.score.points);
    }));
    f.renamedJob.push_back(seconds([&] {
      const sandbox::WorkerResult renamed = sandbox::performJob(context, renamedRequest, [](const std::string&) {});
      if (renamed.status != sandbox::WorkerStatus::Ok || !renamed.probe.explained)
        std::fprintf(stderr, "the renamed shader was not bound by experiment\n");
      f.experiments = static_cast<double>(renamed.probe.experiments);
    }));
  }
  std::remove(renamedFile.c_str());
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  // Without it a second run compiles nothing (Mesa's disk cache) and the floor falls to a sixth of a real one.
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const int repetitions = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
  Bench b;
  b.sample = std::string(GRADER_SOURCE_DIR) +
             "/submissions-sample/alba-phong-skeleton/Lab3-Illuminacio/shaders/basicLlumShader.vert";
  std::ifstream in(b.sample);
  std::ostringstream text;
  text << in.rdbuf();
  b.source = text.str();

  // The GL figures in child processes, one GL setting each, in alternating rounds.
  constexpr int kRounds = 3;
  const std::size_t perRound = static_cast<std::size_t>((repetitions + kRounds - 1) / kRounds);
  GlFigures fast, standard;
  for (int round = 0; round < kRounds; ++round) {
    for (const bool useFast : {round % 2 == 0, round % 2 != 0}) {
      const std::vector<double> values = bench::inChild([&] {
        bench::useFastGl(useFast);
        return measureGl(b, perRound).flat();
      });
      if (values.empty()) {
        std::fprintf(stderr, "grading_bench: a measuring process failed\n");
        return 1;
      }
      (useFast ? fast : standard).addFlat(values, perRound);
    }
  }

  // The rest in this process, under Mesa's defaults: its outputs feed the search.
  bench::useFastGl(false);
  const glsl::GlslangProcess glslang;
  const scene::HarnessScene samples = scene::fragmentSampleScene(b.scene);
  sandbox::WorkerContext context{glslang, b.scene, samples, nullptr, std::nullopt};
  const sandbox::WorkerResult warm = sandbox::performJob(context, b.request(), [](const std::string&) {});
  const model::ReferenceSettings correct = rubric::referenceSettings(b.rubric, warm.binding->lightConstants());
  // Outputs of a one-fault shader and outputs nothing explains, made from the correct shader's.
  std::vector<VertexOutputs> oneFault, unexplained = warm.outputs;
  {
    model::ReferenceSettings faulty = correct;
    faulty.faults = model::FaultSet{model::FaultId::LNotNormalised};
    oneFault = model::simulateShader(b.scene, b.scenarios, faulty);
    for (VertexOutputs& o : unexplained)
      for (std::size_t v = 0; v < o.size(); v += 3) o.colour[v] = glm::dvec3(0.5, 0.1, 0.9);
  }
  const glsl::Validation validation =
      glsl::validateShader(glslang, {"basicLlumShader.vert", b.source}, glsl::ShaderStage::Vertex);
  std::vector<double> searchCorrect, searchOneFault, searchUnexplained, namePass, coldFast, coldStandard;
  std::size_t candidates[3] = {0, 0, 0};
  for (int i = 0; i < repetitions; ++i) {
    const auto search = [&](const std::vector<VertexOutputs>& student, std::vector<double>& times, std::size_t& tried) {
      times.push_back(seconds([&] {
        tried = diagnose::matchFaults(b.scene, b.scenarios, student, correct, b.rubric.tolerances).candidatesTried;
      }));
    };
    search(warm.outputs, searchCorrect, candidates[0]);
    search(oneFault, searchOneFault, candidates[1]);
    search(unexplained, searchUnexplained, candidates[2]);
    namePass.push_back(seconds([&] { (void)bind::bindInterface(validation.interface, b.rubric.roles, "a.vert", b.rubric.uniforms); }));
  }
  for (int i = 0; i < repetitions; ++i) {
    ::unsetenv("GRADER_GL_SETTINGS");
    coldFast.push_back(seconds([&] { runProcess({GRADER_EXE, "check", b.sample}); }));
    ::setenv("GRADER_GL_SETTINGS", "mesa-default", 1);
    coldStandard.push_back(seconds([&] { runProcess({GRADER_EXE, "check", b.sample}); }));
  }
  ::unsetenv("GRADER_GL_SETTINGS");

  std::vector<double> fullFast, fullStandard;
  for (std::size_t i = 0; i < fast.job.size(); ++i) fullFast.push_back(fast.job[i] + fast.graderSide[i]);
  for (std::size_t i = 0; i < standard.job.size(); ++i) fullStandard.push_back(standard.job[i] + standard.graderSide[i]);
  const double jobFast = median(fast.job), floorFast = median(fast.floor), floorStandard = median(standard.floor);
  const double jobStandard = median(standard.job);
  std::printf("grading_bench: %zu repetitions per setting, %zu scenarios, %zu vertices, %s\n", fast.job.size(),
              b.scenarios.size(), b.scene.vertexCount(), context.backend->description().c_str());
  std::printf("  GL floor, Mesa's defaults       %8.1f ms\n", floorStandard * 1e3);
  std::printf("  GL floor, fast settings         %8.1f ms = %.2f of Mesa's\n", floorFast * 1e3, floorFast / floorStandard);
  std::printf("  worker job, fast settings       %8.1f ms = %.2f x its floor, %.2f x Mesa's floor\n", jobFast * 1e3,
              jobFast / floorFast, jobFast / floorStandard);
  std::printf("  worker job, Mesa's defaults     %8.1f ms = %.2f x its floor\n", jobStandard * 1e3, jobStandard / floorStandard);
  std::printf("  grader side (judgeOutputs)      %8.1f ms = %.2f of the fast floor\n", median(fast.graderSide) * 1e3,
              median(fast.graderSide) / floorFast);
  std::printf("  full grading, fast settings     %8.1f ms = %.2f x the fast floor, %.2f x Mesa's floor (goal <= 1.0)\n",
              median(fullFast) * 1e3, median(fullFast) / floorFast, median(fullFast) / floorStandard);
  std::printf("  full grading, Mesa's defaults   %8.1f ms = %.2f x Mesa's floor\n", median(fullStandard) * 1e3,
              median(fullStandard) / floorStandard);
  std::printf("  diagnosis search, correct shader    %6.2f ms = %.3f of the fast floor (%zu candidates)\n",
              median(searchCorrect) * 1e3, median(searchCorrect) / floorFast, candidates[0]);
  std::printf("  diagnosis search, one fault        %6.2f ms = %.3f of the fast floor (%zu candidates)\n",
              median(searchOneFault) * 1e3, median(searchOneFault) / floorFast, candidates[1]);
  std::printf("  diagnosis search, unexplained      %6.2f ms = %.3f of the fast floor (%zu candidates)\n",
              median(searchUnexplained) * 1e3, median(searchUnexplained) / floorFast, candidates[2]);
  std::printf("  cold grader check, fast settings   %8.1f ms   (goal <= 150)\n", median(coldFast) * 1e3);
  std::printf("  cold grader check, Mesa's defaults %8.1f ms\n", median(coldStandard) * 1e3);
  std::printf("  binding by name (the sample)  %8.3f ms = %.4f of its job   (goal <= 0.10)\n", median(namePass) * 1e3,
              median(namePass) / jobFast);
  std::printf("  worker job, renamed shader    %8.1f ms = %.2f x the named job (%.0f experiments settle its binding)\n",
              median(fast.renamedJob) * 1e3, median(fast.renamedJob) / jobFast, fast.experiments);
  return 0;
}
