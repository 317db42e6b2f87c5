// The fast GL settings (glsl/fast_gl.h) give the same grades as Mesa's defaults, bit for bit: every shader the
// project holds (the samples of every rubric, this stress set, the error model's shaders, the fragment path's
// correct styles) graded under both, its outputs compared bit for bit and its JSON report byte for byte. The
// operations those shaders use are what the grader may run under the fast settings: every operation of
// glsl::fastGlProvenOperations() must be used by a shader found identical here, and a shader with an
// operation outside them is sent to Mesa's defaults (proven at the end).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "grader/diagnose/catalogue.h"
#include "grader/glsl/fast_gl.h"
#include "grader/glsl/source.h"
#include "grader/glsl/validate.h"
#include "grader/pipeline/grade_program.h"
#include "grader/report/report.h"
#include "grader/rubric/load.h"
#include "tests/binding-stress/stress_set.h"

namespace grader {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = GRADER_SOURCE_DIR;

struct Case {
  fs::path path;       ///< a submission folder or a .vert file
  std::string rubric;  ///< "builtin:ID" or a path below the source folder
};

/// Every shader of the project, with the rubric it is graded under.
std::vector<Case> corpus() {
  std::vector<Case> cases;
  const auto folders = [](const fs::path& parent) {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(parent))
      if (entry.is_directory()) out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
  };
  for (const fs::path& sample : folders(kSource / "submissions-sample")) cases.push_back({sample, "builtin:lab-3.1-phong"});
  for (const fs::path& rubric : folders(kSource / "rubrics" / "examples"))
    for (const fs::path& sample : folders(rubric))
      cases.push_back({sample, "rubrics/" + rubric.filename().string() + ".toml"});
  for (const fs::path& style : folders(kSource / "tests" / "e2e" / "fragment-styles"))
    cases.push_back({style, "rubrics/lab-3.2-fragment.toml"});
  for (const stress::StressShader& s : stress::stressShaders()) cases.push_back({stress::stressFolder() / s.path, s.rubric});
  std::vector<fs::path> errorModel;
  for (const auto& entry : fs::directory_iterator(kSource / "tests" / "error-model" / "shaders")) errorModel.push_back(entry.path());
  std::sort(errorModel.begin(), errorModel.end());
  for (const fs::path& shader : errorModel) cases.push_back({shader, "builtin:lab-3.1-phong"});
  return cases;
}

rubric::Rubric loadRubric(const std::string& name) {
  Result<rubric::Rubric> r = name.rfind("builtin:", 0) == 0 ? rubric::builtInRubric(name.substr(8))
                                                            : rubric::loadRubricFile((kSource / name).string());
  if (!r) throw std::runtime_error("cannot load the rubric " + name);
  return std::move(r).value();
}

/// The operations of the shader files a result graded.
std::vector<int> operationsOf(const glsl::GlslangProcess& glslang, const pipeline::SubmissionResult& result) {
  std::vector<int> all;
  for (const auto& [file, stage] : {std::pair{result.shaderFile, glsl::ShaderStage::Vertex},
                                    std::pair{result.fragmentFile, glsl::ShaderStage::Fragment}}) {
    if (file.empty()) continue;
    Result<glsl::PreparedSource> source = glsl::prepareSource(stress::readFile(file), file.string());
    if (!source) continue;
    const glsl::Validation v = glsl::validateShader(glslang, {file.string(), source->text}, stage);
    all.insert(all.end(), v.operations.begin(), v.operations.end());
  }
  return all;
}

/// Where two graded results' outputs differ bit for bit: "" when nowhere.
std::string firstDifference(const pipeline::SubmissionResult& a, const pipeline::SubmissionResult& b) {
  if (a.outputs.size() != b.outputs.size()) return "scenario counts differ";
  for (std::size_t s = 0; s < a.outputs.size(); ++s) {
    const VertexOutputs &x = a.outputs[s], &y = b.outputs[s];
    if (x.colour.size() != y.colour.size() || x.clipPosition.size() != y.clipPosition.size())
      return "scenario " + std::to_string(s) + ": output counts differ";
    if (std::memcmp(x.colour.data(), y.colour.data(), x.colour.size() * sizeof x.colour[0]) != 0)
      return "scenario " + std::to_string(s) + ": colours differ";
    if (std::memcmp(x.clipPosition.data(), y.clipPosition.data(), x.clipPosition.size() * sizeof x.clipPosition[0]) != 0)
      return "scenario " + std::to_string(s) + ": positions differ";
  }
  return "";
}

TEST(FastGl, EveryShaderGradesTheSameUnderBothSettingsAndTheProvenOperationsAreTheirs) {
  const std::vector<Case> cases = corpus();
  ASSERT_GT(cases.size(), 250u);
  const diagnose::Catalogue catalogue = diagnose::Catalogue::builtIn().value();
  const glsl::GlslangProcess glslang;

  struct Graders {
    pipeline::GradingSetup fast, standard;
    std::unique_ptr<sandbox::WorkerProcess> fastWorker, standardWorker;
  };
  std::map<std::string, Graders> graders;
  std::set<int> identical;  // operations of the shaders found identical
  std::size_t ran = 0, floats = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path.string());
    auto found = graders.find(c.rubric);
    if (found == graders.end()) {
      Graders g{pipeline::makeGradingSetup(loadRubric(c.rubric), GRADER_WORKER_EXE), {}, nullptr, nullptr};
      g.fast.glSettings = sandbox::GlSettings::FastUnchecked;
      g.standard = g.fast;
      g.standard.glSettings = sandbox::GlSettings::MesaDefault;
      g.fastWorker = std::make_unique<sandbox::WorkerProcess>(g.fast.workerExecutable, pipeline::workerLimits(g.fast),
                                                              g.fast.scene.vertexCount());
      g.standardWorker = std::make_unique<sandbox::WorkerProcess>(
          g.standard.workerExecutable, pipeline::workerLimits(g.standard), g.standard.scene.vertexCount());
      found = graders.emplace(c.rubric, std::move(g)).first;
    }
    Graders& g = found->second;
    const pipeline::SubmissionResult fast = pipeline::gradeLab(g.fast, c.path, *g.fastWorker, 1);
    const pipeline::SubmissionResult standard = pipeline::gradeLab(g.standard, c.path, *g.standardWorker, 1);
    const report::ReportContext context{g.fast.rubric, catalogue, diagnose::Language::English};
    EXPECT_EQ(report::jsonReport(fast, context), report::jsonReport(standard, context));
    EXPECT_EQ(firstDifference(fast, standard), "");
    if (fast.outputs.empty()) continue;  // never reached the GL: says nothing of the settings
    // The settings asked for are the ones the workers ran under.
    EXPECT_EQ(fast.workerEnvironment.glSettings, "fast-unchecked");
    EXPECT_EQ(standard.workerEnvironment.glSettings, "mesa-default");
    if (firstDifference(fast, standard).empty()) {
      const std::vector<int> ops = operationsOf(glslang, fast);
      identical.insert(ops.begin(), ops.end());
      ++ran;
      for (const VertexOutputs& o : fast.outputs) floats += 3 * o.colour.size() + 4 * o.clipPosition.size();
    }
  }
  for (auto& [name, g] : graders) {
    g.fastWorker->stop();
    g.standardWorker->stop();
  }
  std::printf("%zu shaders of %zu graded under both settings: %zu ran, %zu output floats identical\n", cases.size(),
              cases.size(), ran, floats);
  std::string used;
  for (const int op : identical) used += std::to_string(op) + " ";
  std::printf("operations of the identical shaders: %s\n", used.c_str());
  for (const int op : glsl::fastGlProvenOperations())
    EXPECT_TRUE(identical.count(op)) << "operation " << op << " is listed as proven but no identical shader uses it";
}

TEST(FastGl, AShaderWithAnUnprovenOperationRunsUnderMesaDefaults) {
  // A shader whose outputs go through an operation no shader of the project uses (sinh): graded as ever, by a
  // worker that ran it under Mesa's defaults; the next job goes back to the fast settings.
  const fs::path dir = fs::temp_directory_path() / "grader-fast-gl-test";
  fs::create_directories(dir);
  std::string skeleton = stress::readFile(stress::stressFolder() / "correct/01-skeleton-helpers.vert");
  const std::string target = "gl_Position";
  const std::size_t at = skeleton.rfind(target);
  ASSERT_NE(at, std::string::npos);
  skeleton.insert(at, "fcolor *= 1.0 + 0.0 * sinh(fcolor.x);\n  ");
  std::ofstream(dir / "unproven.vert") << skeleton;

  pipeline::GradingSetup setup = pipeline::makeGradingSetup(loadRubric("builtin:lab-3.1-phong"), GRADER_WORKER_EXE);
  sandbox::WorkerProcess worker(setup.workerExecutable, pipeline::workerLimits(setup), setup.scene.vertexCount());
  const pipeline::SubmissionResult unproven = pipeline::gradeLab(setup, dir / "unproven.vert", worker, 1);
  EXPECT_EQ(unproven.verdict, pipeline::Verdict::Passed) << unproven.summary;
  EXPECT_EQ(unproven.workerEnvironment.glSettings, "mesa-default");
  const pipeline::SubmissionResult proven =
      pipeline::gradeLab(setup, stress::stressFolder() / "correct/01-skeleton-helpers.vert", worker, 1);
  EXPECT_EQ(proven.verdict, pipeline::Verdict::Passed) << proven.summary;
  EXPECT_EQ(proven.workerEnvironment.glSettings, "fast");
  worker.stop();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace grader
