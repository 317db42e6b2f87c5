// Benchmark of grading a whole class, as an instructor runs it: `grader grade CLASS --workers N` (the real
// command: intake, N persistent workers, parent-side judging, per-student reports, journal, gradebook; once
// with --no-html, once with the HTML reports and their pictures, the default),
// against the floor, measured in the same run: the bare GL cost of the same shaders (GL compile + link, first
// draw, every scenario's transform-feedback captures), summed over the class and divided by N (perfect
// parallelism), under Mesa's default settings and under the fast ones the workers use (GALLIVM_PERF=nopt,
// sandbox::GlSettings), each in a process of its own. The class is generated from every sample (submissions-sample/ and rubrics/examples/*/),
// repeated with a distinct comment so that no two submissions are byte-identical.
//
// Then the same size of class with a share of copies (default 30 %: students whose shaders are another's but
// for a comment), graded with --no-html: the time the shared runs save (0 leaves it out).
//
// Usage: class_bench [students (default 300)] [repetitions (default 3)] [workers (default 2)] [copies (0.3)]
// Prints medians; the machine is shared and noisy.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/class_generator.h"
#include "bench/measure.h"
#include "grader/bind/binding.h"
#include "grader/glsl/source.h"
#include "grader/glsl/validate.h"
#include "grader/gl/backend.h"
#include "grader/rubric/load.h"
#include "grader/run/harness_run.h"
#include "grader/scene/harness_scene.h"

namespace {

namespace fs = std::filesystem;
using namespace grader;
using bench::median;
using bench::runProcess;
using bench::seconds;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t students = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
  const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const std::size_t workers = argc > 3 ? std::max(1, std::atoi(argv[3])) : 2;
  const double copies = argc > 4 ? std::clamp(std::atof(argv[4]), 0.0, 0.9) : 0.3;
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  ::setenv("LP_NUM_THREADS", "0", 1);  // as in the workers

  const fs::path root = fs::temp_directory_path() / ("class-bench-" + std::to_string(::getpid()));
  const fs::path classFolder = root / "class";
  fs::create_directories(classFolder);
  const std::vector<fs::path> shaders = bench::generateClass(classFolder, students);

  // The floor's set-up, outside any timing: glslang's reflection gives each shader's binding, as the worker's.
  const rubric::Rubric rubric = *rubric::builtInRubric(rubric::kDefaultRubricId);
  const scene::HarnessScene scene = scene::makeHarnessScene();
  const std::vector<Scenario> scenarios = rubric::rubricScenarios(rubric, scene);
  const glsl::GlslangProcess glslang;
  struct FloorJob {
    gl::ProgramSource program;
    std::vector<std::vector<gl::DrawBatch>> batches;
  };
  std::vector<FloorJob> floorJobs;
  for (const fs::path& shader : shaders) {
    Result<glsl::PreparedSource> source = glsl::prepareSource(readFile(shader), shader.filename().string());
    if (!source) continue;
    const glsl::Validation validation =
        glsl::validateShader(glslang, {shader.filename().string(), source->text}, glsl::ShaderStage::Vertex);
    if (!validation.compiled) continue;
    Result<bind::Binding> binding =
        bind::bindInterface(validation.interface, rubric.roles, shader.filename().string(), rubric.uniforms);
    if (!binding) continue;  // the worker does no GL work for these either
    floorJobs.push_back({run::harnessProgram(source->text, *binding), run::harnessDrawBatches(*binding, scene, scenarios, LightSpace::World)});
  }

  std::vector<double> batch, batchHtml, floorFast, floorStandard;
  std::uintmax_t journalBytes = 0;
  nlohmann::json manifest;
  // The floor in a process of its own per GL setting (Mesa reads its settings once, at its first context).
  const auto floorUnder = [&](bool fast) {
    const std::vector<double> seconds_ = bench::inChild([&] {
      bench::useFastGl(fast);
      Result<std::unique_ptr<gl::GlBackend>> backend = gl::createOsMesaBackend();
      if (!backend) std::_Exit(1);
      return std::vector<double>{seconds([&] {
        for (const FloorJob& job : floorJobs) {
          const gl::ProgramBuild build = (*backend)->buildProgram(job.program);
          if (!build.program) continue;
          for (const std::vector<gl::DrawBatch>& scenarioBatches : job.batches)
            for (const gl::DrawBatch& b : scenarioBatches) (void)(*backend)->capture(*build.program, b);
          (*backend)->releaseProgram(*build.program);
        }
      })};
    });
    if (seconds_.empty()) {
      std::fprintf(stderr, "class_bench: the floor's process failed\n");
      std::exit(1);
    }
    return seconds_.front();
  };
  for (int r = 0; r < repetitions; ++r) {
    const auto measureFloor = [&] {
      floorStandard.push_back(floorUnder(false));
      floorFast.push_back(floorUnder(true));
    };
    const auto measureBatch = [&] {
      const fs::path out = root / ("out-" + std::to_string(r));
      batch.push_back(seconds([&] {
        runProcess({GRADER_EXE, "grade", classFolder.string(), "--out", out.string(), "-q", "--no-html", "--workers",
                    std::to_string(workers)}, true);
      }));
      manifest = nlohmann::json::parse(readFile(out / "run-manifest.json"));
      journalBytes = fs::file_size(out / "journal.jsonl");
      const fs::path outHtml = root / ("out-html-" + std::to_string(r));
      batchHtml.push_back(seconds([&] {
        runProcess({GRADER_EXE, "grade", classFolder.string(), "--out", outHtml.string(), "-q", "--workers",
                    std::to_string(workers)}, true);
      }));
    };
    if (r % 2 == 0) {
      measureFloor();
      measureBatch();
    } else {
      measureBatch();
      measureFloor();
    }
    std::fprintf(stderr, "  repetition %d: batch %.2f s, with HTML %.2f s, floor %.2f s (Mesa's defaults), %.2f s (fast)\n",
                 r + 1, batch.back(), batchHtml.back(), floorStandard.back(), floorFast.back());
  }
  const double batchMedian = median(batch), floorMedian = median(floorStandard);
  const double floorParallel = floorMedian / static_cast<double>(workers);
  const double fastParallel = median(floorFast) / static_cast<double>(workers);
  std::printf("class_bench: %zu students (%zu reach the GL), %d repetitions, %zu workers, %zu scenarios, %s\n",
              students, floorJobs.size(), repetitions, workers, scenarios.size(), manifest.value("gl", "").c_str());
  std::printf("  grader grade --no-html, wall clock %7.2f s  = %.1f submissions/s (goal >= 10)\n", batchMedian,
              static_cast<double>(students) / batchMedian);
  std::printf("  grader grade (HTML reports too)   %8.2f s  = %.1f submissions/s\n", median(batchHtml),
              static_cast<double>(students) / median(batchHtml));
  const double perShader = 1e3 / static_cast<double>(std::max<std::size_t>(1, floorJobs.size()));
  std::printf("  GL floor, Mesa's defaults, one process %6.2f s  (%.1f ms per shader that reaches the GL)\n",
              floorMedian, floorMedian * perShader);
  std::printf("  GL floor, fast settings, one process   %6.2f s  (%.1f ms per shader; %.2f of Mesa's)\n",
              median(floorFast), median(floorFast) * perShader, median(floorFast) / floorMedian);
  std::printf("  ratio batch / Mesa's floor / %zu workers   %6.2f   (goal <= 1.0)\n", workers, batchMedian / floorParallel);
  std::printf("  ratio batch / fast floor / %zu workers     %6.2f\n", workers, batchMedian / fastParallel);
  std::printf("  ratio batch with HTML / Mesa's floor   %6.2f; / fast floor %.2f; / --no-html %.2f (goal <= 1.1)\n",
              median(batchHtml) / floorParallel, median(batchHtml) / fastParallel, median(batchHtml) / batchMedian);
  std::printf("  peak resident memory: worker %.0f MiB, parent %.0f MiB; worker processes started: %d\n",
              manifest.value("peakWorkerResidentKiB", 0.0) / 1024.0, manifest.value("peakParentResidentKiB", 0.0) / 1024.0,
              manifest.value("workerStarts", 0));
  std::printf("  journal.jsonl: %.1f MiB, %.1f KiB per student\n", static_cast<double>(journalBytes) / (1024.0 * 1024.0),
              static_cast<double>(journalBytes) / 1024.0 / static_cast<double>(students));
  // The same class size with copies (comments aside) of other students: graded once each (shared runs).
  const fs::path dupFolder = root / "class-with-copies";
  fs::create_directories(dupFolder);
  if (copies > 0.0) bench::generateClass(dupFolder, students, copies);
  std::vector<double> withCopies;
  nlohmann::json dupManifest;
  for (int r = 0; r < repetitions && copies > 0.0; ++r) {
    const fs::path out = root / ("out-copies-" + std::to_string(r));
    withCopies.push_back(seconds([&] {
      runProcess({GRADER_EXE, "grade", dupFolder.string(), "--out", out.string(), "-q", "--no-html", "--workers",
                  std::to_string(workers)}, true);
    }));
    dupManifest = nlohmann::json::parse(readFile(out / "run-manifest.json"));
  }
  if (copies > 0.0)
    std::printf("  class with %.0f%% copies, --no-html %7.2f s  = %.1f submissions/s; %d graded from a copy's run, "
                "%.0f%% of the time saved\n",
                100.0 * copies, median(withCopies), static_cast<double>(students) / median(withCopies),
                dupManifest.value("sharedRuns", 0), 100.0 * (1.0 - median(withCopies) / batchMedian));
  fs::remove_all(root);
  return 0;
}
