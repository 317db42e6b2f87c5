// The fragment path's cost, as ratios measured in one run (medians over the repetitions):
//
//   worker job / GL floor   the worker's whole job for a vertex + fragment pair (read, prepare, glslang
//                           validate of both stages, bind, GL compile + link of the pair as the atlas runs it,
//                           every scenario's atlas draw, read-back and gl_Position capture) against the bare GL
//                           work for the same pair: compile + link, and every scenario's draw, read-back and
//                           capture, with the draws prepared beforehand.
//   full grading / floor    the worker job plus the grader side (pipeline::judgeOutputs: reference at every
//                           sample point, compare, diagnosis, checks, per-term split, score).
//   picture job / job       the picture-only worker job report.html asks for once a pair is graded (the pair
//                           compiled as the student's program runs it, three scenarios drawn at 256 x 256 with
//                           the surface pass) against the grading job.
//   class throughput        `grader grade` of the lab-3.2-fragment rubric's sample students on 2 workers, with
//                           --no-html and with the HTML reports (their pictures included), in submissions per
//                           second; and the ratio of the two runs' times.
//
// The job and its floor run in this process, under its GL settings: Mesa's defaults as it comes, the fast ones
// the workers use with GALLIVM_PERF=nopt set (`GALLIVM_PERF=nopt fragment_bench`); the class throughput is the
// real `grader grade`, under the workers' own settings either way.
//
// Usage: fragment_bench [repetitions]   (default 9). Run the release build.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/measure.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/pipeline/pictures.h"
#include "grader/raster/atlas_run.h"
#include "grader/rubric/load.h"
#include "grader/run/harness_run.h"
#include "grader/sandbox/worker_job.h"
#include "grader/scene/fragment_samples.h"

namespace {

using namespace grader;
using bench::median;
using bench::runProcess;
using bench::seconds;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const int repetitions = argc > 1 ? std::max(3, std::atoi(argv[1])) : 9;
  const std::string source = GRADER_SOURCE_DIR;
  const std::string rubricFile = source + "/rubrics/lab-3.2-fragment.toml";
  const std::string student = source + "/rubrics/examples/lab-3.2-fragment/frag-skeleton/Lab3-2/shaders/basicLlumShader";
  const std::string vertex = read(student + ".vert"), fragment = read(student + ".frag");

  const rubric::Rubric rubric = *rubric::loadRubricFile(rubricFile);
  const pipeline::GradingSetup setup = pipeline::makeGradingSetup(rubric, GRADER_WORKER_EXE);
  const scene::HarnessScene scene = scene::makeHarnessScene();
  const scene::HarnessScene& samples = setup.scene;
  const glsl::GlslangProcess glslang;
  sandbox::WorkerContext context{glslang, scene, samples, nullptr, std::nullopt};
  const sandbox::WorkerRequest request{student + ".vert", "basicLlumShader.vert", student + ".frag",
                                       "basicLlumShader.frag", rubric.roles, rubric.uniforms, setup.scenarios,
                                       rubric.derived, setup.probe, setup.probeBase, std::nullopt, 256};
  sandbox::WorkerResult warm = sandbox::performJob(context, request, [](const std::string&) {});
  if (warm.status != sandbox::WorkerStatus::Ok) {
    std::fprintf(stderr, "the sample did not run: %s\n", sandbox::workerStatusName(warm.status));
    return 1;
  }
  gl::GlBackend& backend = *context.backend;

  sandbox::WorkerRequest pictures = request;
  pictures.scenarios.clear();
  for (const char* id : {"base", "camera-orbit-60", "light-left"})
    if (const std::optional<std::size_t> s = findScenario(setup.scenarios, id)) pictures.scenarios.push_back(setup.scenarios[*s]);
  for (std::size_t s = 0; pictures.scenarios.size() < 3 && s < setup.scenarios.size(); ++s)
    pictures.scenarios.push_back(setup.scenarios[s]);
  pictures.pictureBinding = *warm.binding;
  pictures.pictureSize = pipeline::kPictureSize;

  std::vector<double> job, floor, graderSide, fullGrading, pictureJob, throughput, throughputHtml;
  for (int i = 0; i < repetitions; ++i) {
    const auto measureFloor = [&] {
      floor.push_back(seconds([&] {
        const run::ProgramBuildOutcome build =
            raster::buildAtlasProgram(backend, vertex, "a.vert", fragment, "a.frag", *warm.binding);
        (void)raster::captureScenarios(backend, *build.program, *warm.binding, scene, samples, setup.scenarios,
                                       rubric.lightSpace);
        backend.releaseProgram(build.program->id);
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
    pictureJob.push_back(seconds([&] {
      const sandbox::WorkerResult drawn = sandbox::performJob(context, pictures, [](const std::string&) {});
      if (drawn.status != sandbox::WorkerStatus::Ok || drawn.pictures.size() != pictures.scenarios.size())
        std::fprintf(stderr, "the picture job failed\n");
    }));
  }
  const std::string classFolder = source + "/rubrics/examples/lab-3.2-fragment";
  std::size_t students = 0;
  for (const auto& entry : std::filesystem::directory_iterator(classFolder)) students += entry.is_directory() ? 1 : 0;
  const std::string out = "/tmp/fragment-bench-" + std::to_string(::getpid());
  for (int i = 0; i < std::max(3, repetitions / 3); ++i) {
    for (const bool html : {false, true}) {
      std::filesystem::remove_all(out);
      std::vector<std::string> command{GRADER_EXE, "grade", classFolder, "--rubric", rubricFile, "--workers", "2", "-q", "--out", out};
      if (!html) command.push_back("--no-html");
      const double s = seconds([&] { runProcess(command, true); });
      (html ? throughputHtml : throughput).push_back(static_cast<double>(students) / s);
    }
  }
  std::filesystem::remove_all(out);

  const double floorMedian = median(floor);
  const char* perf = std::getenv("GALLIVM_PERF");
  std::printf("fragment path, %d repetitions (medians), %zu scenarios x %zu sample points; this process's GL: %s\n",
              repetitions, setup.scenarios.size(), samples.vertexCount(),
              perf != nullptr && std::string(perf).find("nopt") != std::string::npos ? "fast settings (nopt)"
                                                                                      : "Mesa's defaults");
  std::printf("  worker job (pair)           %8.1f ms\n", median(job) * 1e3);
  std::printf("  GL floor (same pair)        %8.1f ms\n", floorMedian * 1e3);
  std::printf("  ratio job / floor           %8.2f   (goal <= 1.3)\n", median(job) / floorMedian);
  std::printf("  grader side (judgeOutputs)  %8.1f ms = %.2f of the floor\n", median(graderSide) * 1e3,
              median(graderSide) / floorMedian);
  std::printf("  full grading / floor        %8.2f   (goal <= 1.3)\n", median(fullGrading) / floorMedian);
  std::printf("  picture job (3 x 256^2)     %8.1f ms = %.2f of the grading job\n", median(pictureJob) * 1e3,
              median(pictureJob) / median(job));
  std::printf("  class of %zu pairs on 2 workers: %.2f submissions/s --no-html, %.2f with the HTML reports (%.2f x the time)\n",
              students, median(throughput), median(throughputHtml), median(throughput) / median(throughputHtml));
  return 0;
}
