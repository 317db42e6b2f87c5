// Benchmarks of grading one submission, as ratios measured in one run (the machine is shared and noisy:
// every figure is a median over the repetitions, and each ratio compares medians of the same run).
//
//   worker job / GL floor   the worker's whole job for one shader (read, prepare, glslang validate, bind,
//                           build the draws, GL compile + link, every scenario's transform-feedback
//                           captures) against the bare GL work for the same shader: compile + link, first
//                           draw, every capture, with the draws prepared beforehand.
//   grader side             the parent's work after the worker (pipeline::judgeOutputs): reference model,
//                           compare, score, diagnosis, metamorphic checks, per-term split.
//   full grading / floor    the worker job plus the grader side, per repetition: one submission's whole
//                           grading in a warm worker against the bare GL work.
//   diagnosis search        fault matching alone (every single fault and every pair, colour and position)
//                           for a correct shader, a one-fault shader and outputs no fault explains.
//   cold check              `grader check` of one submission, process start to exit (exec of the worker
//                           included), against the goal of 1 s.
//   binding                 the name pass alone (bind::bindInterface) for the sample, whose names settle
//                           everything, against its whole job; and the whole job of the same shader with every
//                           uniform renamed to names the rubric does not list (and the ambient light written as
//                           a literal), whose binding is settled by experiment (probe/), against the named one.
//
// Usage: grading_bench [repetitions]   (default 15). Run the release build with MESA_SHADER_CACHE_DISABLE=true.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

}  // namespace

int main(int argc, char** argv) {
  // Without it a second run compiles nothing (Mesa's disk cache) and the floor falls to a sixth of a real one.
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const int repetitions = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
  const std::string sample = std::string(GRADER_SOURCE_DIR) +
                             "/submissions-sample/alba-phong-skeleton/Lab3-Illuminacio/shaders/basicLlumShader.vert";
  std::ifstream in(sample);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string source = text.str();

  const rubric::Rubric rubric = *rubric::builtInRubric(rubric::kDefaultRubricId);
  const scene::HarnessScene scene = scene::makeHarnessScene();
  const std::vector<Scenario> scenarios = scene::defaultScenarios(scene, rubric.light, rubric.lightSpace);
  const pipeline::GradingSetup setup = pipeline::makeGradingSetup(rubric, GRADER_WORKER_EXE);
  const glsl::GlslangProcess glslang;
  const grader::scene::HarnessScene samples = grader::scene::fragmentSampleScene(scene);
  sandbox::WorkerContext context{glslang, scene, samples, nullptr, std::nullopt};
  const sandbox::WorkerRequest request{sample, "basicLlumShader.vert", "", "", rubric.roles, rubric.uniforms, scenarios,
                                       rubric.derived, setup.probe, setup.probeBase, std::nullopt, 256};

  // Warm the worker as a batch would be: glslang's tables and the GL context exist before the first job.
  sandbox::WorkerResult warm = sandbox::performJob(context, request, [](const std::string&) {});
  if (warm.status != sandbox::WorkerStatus::Ok) {
    std::fprintf(stderr, "the sample did not run: %s\n", sandbox::workerStatusName(warm.status));
    return 1;
  }
  gl::GlBackend& backend = *context.backend;
  const std::vector<std::vector<gl::DrawBatch>> batches = run::harnessDrawBatches(*warm.binding, scene, scenarios, LightSpace::World);
  const gl::ProgramSource program = run::harnessProgram(source, *warm.binding);

  std::vector<double> job, floor, graderSide, fullGrading, cold;
  std::vector<double> searchCorrect, searchOneFault, searchUnexplained;
  const model::ReferenceSettings correct = rubric::referenceSettings(rubric, warm.binding->lightConstants());
  // Outputs of a one-fault shader and outputs nothing explains, made from the correct shader's.
  std::vector<VertexOutputs> oneFault, unexplained = warm.outputs;
  {
    model::ReferenceSettings faulty = correct;
    faulty.faults = model::FaultSet{model::FaultId::LNotNormalised};
    oneFault = model::simulateShader(scene, scenarios, faulty);
    for (VertexOutputs& o : unexplained)
      for (std::size_t v = 0; v < o.size(); v += 3) o.colour[v] = glm::dvec3(0.5, 0.1, 0.9);
  }
  // The same shader under names no rubric lists, its ambient light a literal: bound by experiment.
  std::string renamedSource = source;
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
  std::vector<double> renamedJob, namePass;
  std::size_t experiments = 0;
  const glsl::Validation validation = glsl::validateShader(glslang, {"basicLlumShader.vert", source}, glsl::ShaderStage::Vertex);

  std::size_t candidates[3] = {0, 0, 0};
  for (int i = 0; i < repetitions; ++i) {
    // Alternate the order, so that neither side always runs on a warmer machine.
    const auto measureFloor = [&] {
      floor.push_back(seconds([&] {
        const gl::ProgramBuild build = backend.buildProgram(program);
        for (const std::vector<gl::DrawBatch>& scenarioBatches : batches)
          for (const gl::DrawBatch& b : scenarioBatches) (void)backend.capture(*build.program, b);
        backend.releaseProgram(*build.program);
      }));
    };
    sandbox::WorkerResult result;
    const auto measureJob = [&] {
      job.push_back(seconds([&] { result = sandbox::performJob(context, request, [](const std::string&) {}); }));
    };
    if (i % 2 == 0) {
      measureFloor();
      measureJob();
    } else {
      measureJob();
      measureFloor();
    }
    graderSide.push_back(seconds([&] {
      pipeline::SubmissionResult judged;
      pipeline::judgeOutputs(setup, result, judged);
      if (judged.score.points != rubric.totalPoints) std::fprintf(stderr, "unexpected score %g\n", judged.score.points);
    }));
    fullGrading.push_back(job.back() + graderSide.back());
    renamedJob.push_back(seconds([&] {
      const sandbox::WorkerResult renamed = sandbox::performJob(context, renamedRequest, [](const std::string&) {});
      if (renamed.status != sandbox::WorkerStatus::Ok || !renamed.probe.explained)
        std::fprintf(stderr, "the renamed shader was not bound by experiment\n");
      experiments = renamed.probe.experiments;
    }));
    namePass.push_back(seconds([&] { (void)bind::bindInterface(validation.interface, rubric.roles, "a.vert", rubric.uniforms); }));
  }
  std::remove(renamedFile.c_str());
  for (int i = 0; i < repetitions; ++i) {
    const auto search = [&](const std::vector<VertexOutputs>& student, std::vector<double>& times, std::size_t& tried) {
      times.push_back(seconds([&] {
        tried = diagnose::matchFaults(scene, scenarios, student, correct, rubric.tolerances).candidatesTried;
      }));
    };
    search(warm.outputs, searchCorrect, candidates[0]);
    search(oneFault, searchOneFault, candidates[1]);
    search(unexplained, searchUnexplained, candidates[2]);
  }
  for (int i = 0; i < repetitions; ++i)
    cold.push_back(seconds([&] { runProcess({GRADER_EXE, "check", sample}); }));

  const double jobMedian = median(job), floorMedian = median(floor);
  std::printf("grading_bench: %d repetitions, %zu scenarios, %zu vertices, %s\n", repetitions, scenarios.size(),
              scene.vertexCount(), backend.description().c_str());
  std::printf("  worker job (warm)        %8.1f ms\n", jobMedian * 1e3);
  std::printf("  GL floor (same shader)   %8.1f ms\n", floorMedian * 1e3);
  std::printf("  ratio job / floor        %8.2f   (goal <= 1.3)\n", jobMedian / floorMedian);
  std::printf("  grader side (judgeOutputs)  %8.1f ms = %.2f of the floor\n", median(graderSide) * 1e3,
              median(graderSide) / floorMedian);
  std::printf("  full grading (job + judging) %7.1f ms = %.2f x the floor   (goal <= 1.3)\n", median(fullGrading) * 1e3,
              median(fullGrading) / floorMedian);
  std::printf("  diagnosis search, correct shader    %6.2f ms = %.3f of the floor (%zu candidates)\n",
              median(searchCorrect) * 1e3, median(searchCorrect) / floorMedian, candidates[0]);
  std::printf("  diagnosis search, one fault        %6.2f ms = %.3f of the floor (%zu candidates)\n",
              median(searchOneFault) * 1e3, median(searchOneFault) / floorMedian, candidates[1]);
  std::printf("  diagnosis search, unexplained      %6.2f ms = %.3f of the floor (%zu candidates)\n",
              median(searchUnexplained) * 1e3, median(searchUnexplained) / floorMedian, candidates[2]);
  std::printf("  cold grader check        %8.1f ms   (goal < 1000)\n", median(cold) * 1e3);
  std::printf("  binding by name (the sample)  %8.3f ms = %.4f of its job   (goal <= 0.10)\n", median(namePass) * 1e3,
              median(namePass) / jobMedian);
  std::printf("  worker job, renamed shader    %8.1f ms = %.2f x the named job (%zu experiments settle its binding)\n",
              median(renamedJob) * 1e3, median(renamedJob) / jobMedian, experiments);
  return 0;
}
