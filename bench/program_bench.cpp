// Benchmark of the program path (README: "The whole lab"), on the program samples of tests/program/students/
// that build and run (not build-error, crashing, hostile):
//  1. per student, the program path's stages as grade_program.cpp calls them: build (qmake + make in the
//     sandbox), run (Xvfb, the program, the harness's keys and grabs, in the sandbox), observe (read the GL
//     spy's log and the harness's events, judge the [program] criteria); medians over the students;
//  2. its share of a class run: `grader grade CLASS --no-html --workers N` on a class of those students with
//     the program rubric (tests/program/lab-3.1-program-test.toml) against the same class and rubric without
//     its [program] section, in the same run.
//
// Usage: program_bench [class copies (default 1)] [repetitions of the class runs (default 1)] [workers (default 2)]
// The class is every sample student `copies` times. Prints medians; the machine is shared and noisy.

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/measure.h"
#include "grader/program/compile/build.h"
#include "grader/program/jail/jail.h"
#include "grader/program/judge/judge.h"
#include "grader/program/observe/observation.h"
#include "grader/program/project/project.h"
#include "grader/program/run/run.h"
#include "grader/rubric/load.h"

namespace {

namespace fs = std::filesystem;
using namespace grader;
using bench::median;
using bench::runProcess;
using bench::seconds;

const fs::path kProgramTests = fs::path(GRADER_SOURCE_DIR) / "tests/program";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Sample {
  std::string name;
  fs::path rubric;
};

/// The samples that build and run, each with its rubric (expected.json's "rubric", else the default).
std::vector<Sample> samples() {
  std::vector<Sample> out;
  for (const auto& entry : fs::directory_iterator(kProgramTests / "students")) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name == "build-error" || name == "crashing" || name == "hostile") continue;
    const std::string expected = readFile(entry.path() / "expected.json");
    fs::path rubric = kProgramTests / "lab-3.1-program-test.toml";
    if (expected.find("lab-3.1-program-bl3-test.toml") != std::string::npos) rubric = kProgramTests / "lab-3.1-program-bl3-test.toml";
    out.push_back({name, rubric});
  }
  std::sort(out.begin(), out.end(), [](const Sample& a, const Sample& b) { return a.name < b.name; });
  return out;
}

struct StageTimes {
  double build = 0, run = 0, observe = 0;
};

/// One student through build, run and observe; false (with the reason printed) when a stage failed.
bool timeStudent(const Sample& sample, const program::Jail& jail, StageTimes& times) {
  Result<rubric::Rubric> rubric = rubric::loadRubricFile(sample.rubric.string());
  if (!rubric || !rubric->program) return false;
  const rubric::ProgramSpec& spec = *rubric->program;
  Result<program::StudentProject> project = program::findStudentProject(kProgramTests / "students" / sample.name, spec.skeleton);
  if (!project) return false;
  char pattern[] = "/tmp/grader-program-bench-XXXXXX";
  if (mkdtemp(pattern) == nullptr) return false;
  const fs::path work = pattern;
  Result<program::BuildTree> tree = program::layOutBuildTree(*project, spec.skeleton, program::harnessSource(), GRADER_GL_SPY_PATH, work);
  bool ok = static_cast<bool>(tree);
  Result<program::BuildOutcome> built = Failure{};
  if (ok) times.build = seconds([&] { built = program::buildProject(jail, *tree, {spec.buildTimeoutSeconds, spec.memoryMiB, 2}); });
  ok = ok && built && built->status == program::BuildStatus::Built;
  Result<program::RunOutcome> ran = Failure{};
  if (ok) {
    program::RunOptions options;
    options.timeoutSeconds = spec.runTimeoutSeconds;
    options.memoryMiB = spec.memoryMiB;
    for (const auto& [grab, argument] : program::harnessScript(spec))
      options.script.push_back({grab ? program::ScriptStep::Kind::Grab : program::ScriptStep::Kind::Key, argument});
    times.run = seconds([&] { ran = program::runProgram(jail, *tree, built->executable, options); });
  }
  ok = ok && ran;
  if (ok) {
    std::size_t criteria = 0;
    times.observe = seconds([&] {
      const program::ProgramObservation observation = program::readObservation(ran->eventsFile, ran->spyLog);
      const program::JudgeContext context{*rubric, {}, {}, std::nullopt, program::LightConvention::Unknown};
      Diagnostics notes;
      criteria = program::judgeProgram(observation, context, program::lightConvention(observation, context), notes).size();
    });
    ok = criteria == spec.criteria.size() && ran->process.exit == program::JailExit::Exited && ran->process.code == 0;
  }
  if (!ok) std::fprintf(stderr, "%s: a stage failed\n", sample.name.c_str());
  std::error_code ec;
  fs::remove_all(work, ec);
  return ok;
}

/// `text` without its [program] section and its [program.*] / [[program.criteria]] tables.
std::string withoutProgram(const std::string& text) {
  std::istringstream lines(text);
  std::string line, out;
  bool inProgram = false;
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] == '[') inProgram = line.rfind("[program", 0) == 0 || line.rfind("[[program", 0) == 0;
    if (!inProgram) out += line + "\n";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int copies = argc > 1 ? std::atoi(argv[1]) : 1;
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 1;
  const std::string workers = argc > 3 ? argv[3] : "2";
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  Result<program::Jail> jail = program::findJail();
  if (!jail) {
    std::fprintf(stderr, "%s\n", jail.diagnostics().front().message.c_str());
    return 1;
  }

  // 1. Per student.
  std::vector<double> build, run, observe, total;
  const std::vector<Sample> students = samples();
  std::printf("per student (one run each):\n  %-22s %8s %8s %10s\n", "student", "build s", "run s", "observe ms");
  for (const Sample& s : students) {
    StageTimes t;
    if (!timeStudent(s, *jail, t)) return 1;
    std::printf("  %-22s %8.2f %8.2f %10.1f\n", s.name.c_str(), t.build, t.run, t.observe * 1000.0);
    build.push_back(t.build);
    run.push_back(t.run);
    observe.push_back(t.observe);
    total.push_back(t.build + t.run + t.observe);
  }
  std::printf("medians over %zu students: build %.2f s, run %.2f s, observe %.1f ms; build + run + observe %.2f s\n\n",
              students.size(), median(build), median(run), median(observe) * 1000.0, median(total));

  // 2. A class run with and without [program], on the students of the default rubric.
  char pattern[] = "/tmp/grader-program-class-bench-XXXXXX";
  if (mkdtemp(pattern) == nullptr) return 1;
  const fs::path root = pattern;
  std::size_t classSize = 0;
  for (int c = 0; c < copies; ++c)
    for (const Sample& s : students) {
      if (s.rubric.filename() != "lab-3.1-program-test.toml") continue;
      fs::copy(kProgramTests / "students" / s.name, root / "class" / (s.name + "-" + std::to_string(c)), fs::copy_options::recursive);
      ++classSize;
    }
  const std::string rubricText = readFile(kProgramTests / "lab-3.1-program-test.toml");
  // Without [program] the rubric names no skeleton: its copy can be anywhere.
  const fs::path shaderOnly = root / "shader-only.toml";
  std::ofstream(shaderOnly) << withoutProgram(rubricText);
  std::vector<double> withProgram, withoutProgramRun;
  for (int r = 0; r < repetitions; ++r) {
    const fs::path outProgram = root / ("out-program-" + std::to_string(r)), outShader = root / ("out-shader-" + std::to_string(r));
    withoutProgramRun.push_back(seconds([&] {
      runProcess({GRADER_EXE, "grade", (root / "class").string(), "--rubric", shaderOnly.string(), "--out", outShader.string(), "-q",
                  "--no-html", "--workers", workers},
                 true);
    }));
    withProgram.push_back(seconds([&] {
      runProcess({GRADER_EXE, "grade", (root / "class").string(), "--rubric", (kProgramTests / "lab-3.1-program-test.toml").string(),
                  "--out", outProgram.string(), "-q", "--no-html", "--workers", workers},
                 true);
    }));
  }
  std::error_code ec;
  const double program = median(withProgram), shader = median(withoutProgramRun);
  std::printf("a class of %zu program students, grader grade --no-html --workers %s, %d repetition(s):\n", classSize, workers.c_str(),
              repetitions);
  std::printf("  with [program]          %8.2f s = %.2f s a student\n", program, program / static_cast<double>(classSize));
  std::printf("  without [program]       %8.2f s = %.3f s a student\n", shader, shader / static_cast<double>(classSize));
  std::printf("  with / without          %8.1f x; the program path is %.1f%% of the class run\n", program / shader,
              100.0 * (program - shader) / program);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) std::printf("load average at the end: %.2f %.2f %.2f (2 cores)\n", load[0], load[1], load[2]);
  fs::remove_all(root, ec);
  return 0;
}
