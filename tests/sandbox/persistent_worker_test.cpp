// The real grader-worker serving many jobs: one process for many shaders, replaced when a shader hangs it or
// when it dies between jobs, without the next student paying for it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "grader/rubric/load.h"
#include "grader/sandbox/worker_process.h"
#include "grader/scene/harness_scene.h"

namespace grader::sandbox {
namespace {

namespace fs = std::filesystem;

class PersistentWorkerTest : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("persistent-worker-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    Result<rubric::Rubric> rubric = rubric::builtInRubric(rubric::kDefaultRubricId);
    ASSERT_TRUE(rubric.ok());
    const std::vector<Scenario> all = rubric::rubricScenarios(*rubric, scene);
    correct = {std::string(GRADER_SOURCE_DIR) + "/reference/phong.vert", "phong.vert", "", "", rubric->roles,
               rubric->uniforms, {all.begin(), all.begin() + 2}, {}, {}, all.front(), std::nullopt, 256};
    // A local array this large makes llvmpipe's first draw take far longer than any limit (PLATFORM-NOTES.md).
    std::ifstream in(correct.shaderFile);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t body = text.find("void main()");
    ASSERT_NE(body, std::string::npos);
    text.insert(text.find('{', body) + 1,
                "\n  float big[100000];\n  for (int i = 0; i < 100000; ++i) big[i] = float(i);\n"
                "  if (big[99999] < 0.0) return;\n");
    hanging = correct;
    hanging.shaderFile = (dir / "hang.vert").string();
    hanging.displayPath = "hang.vert";
    std::ofstream(hanging.shaderFile) << text;
  }
  void TearDown() override { fs::remove_all(dir); }

  fs::path dir;
  const scene::HarnessScene scene = scene::makeHarnessScene();
  WorkerRequest correct, hanging;
};

TEST_F(PersistentWorkerTest, OneProcessServesManyJobs) {
  WorkerProcess worker(GRADER_WORKER_EXE, {20.0, 2048}, scene.vertexCount());
  for (int job = 0; job < 3; ++job) {
    const WorkerRun run = worker.run(correct);
    ASSERT_EQ(run.exit, WorkerExit::Finished) << run.detail;
    EXPECT_EQ(run.result->status, WorkerStatus::Ok);
    EXPECT_EQ(run.result->outputs.size(), 2u);
  }
  EXPECT_EQ(worker.starts(), 1u);
}

TEST_F(PersistentWorkerTest, AHangingShaderCostsItsWorkerAndTheNextJobGetsANewOne) {
  // The array's first draw takes over 40 s of processor time on the build machine: far past a 2 s budget.
  WorkerProcess worker(GRADER_WORKER_EXE, {2.0, 2048}, scene.vertexCount());
  const WorkerRun hung = worker.run(hanging);
  EXPECT_EQ(hung.exit, WorkerExit::TimedOut);
  EXPECT_EQ(hung.lastStage, "gl-draw");
  EXPECT_GE(hung.cpuSeconds, 2.0);
  // Never judged hanging under the fast GL settings alone: this one is not proven for them (its array), and
  // one that is would be run again under Mesa's defaults once it timed out.
  EXPECT_EQ(hung.gl, GlSettings::MesaDefault);
  EXPECT_THAT(hung.fellBack, testing::AnyOf("not proven", "timed-out"));
  const WorkerRun next = worker.run(correct);
  ASSERT_EQ(next.exit, WorkerExit::Finished) << next.detail;
  EXPECT_EQ(next.result->status, WorkerStatus::Ok);
  EXPECT_EQ(next.gl, GlSettings::Fast);  // the next student is back on the fast settings
  EXPECT_EQ(next.result->environment.glSettings, "fast");
  // The fast worker, which refused the array unrun and stayed, and the Mesa-defaults one, killed by the hang.
  EXPECT_EQ(worker.starts(), 2u);
}

TEST_F(PersistentWorkerTest, AProvenShaderThatTimesOutUnderTheFastSettingsIsRunAgainUnderMesaDefaults) {
  // Unoptimised code is slower: a time-out under the fast settings is not believed until Mesa's defaults time
  // out too. (llvmpipe ends every loop after 65535 iterations, so no shader of proven operations hangs: a
  // budget far too small for any shader's compile stands in for one.)
  WorkerProcess worker(GRADER_WORKER_EXE, {0.01, 2048}, scene.vertexCount());
  const WorkerRun run = worker.run(correct);
  EXPECT_EQ(run.exit, WorkerExit::TimedOut);
  EXPECT_EQ(run.gl, GlSettings::MesaDefault);
  EXPECT_EQ(run.fellBack, "timed-out");
  EXPECT_EQ(worker.starts(), 2u);
}

TEST_F(PersistentWorkerTest, UnderMesaDefaultsAHangingShaderRunsOnce) {
  WorkerLimits limits{2.0, 2048};
  limits.gl = GlSettings::MesaDefault;
  WorkerProcess worker(GRADER_WORKER_EXE, limits, scene.vertexCount());
  const WorkerRun hung = worker.run(hanging);
  EXPECT_EQ(hung.exit, WorkerExit::TimedOut);
  EXPECT_EQ(hung.fellBack, "");
  const WorkerRun next = worker.run(correct);
  ASSERT_EQ(next.exit, WorkerExit::Finished) << next.detail;
  EXPECT_EQ(next.result->environment.glSettings, "mesa-default");
  EXPECT_EQ(worker.starts(), 2u);
}

TEST_F(PersistentWorkerTest, AWorkerKilledWhileIdleDoesNotFailTheNextStudent) {
  WorkerProcess worker(GRADER_WORKER_EXE, {20.0, 2048}, scene.vertexCount());
  ASSERT_EQ(worker.run(correct).exit, WorkerExit::Finished);
  ASSERT_GT(worker.pid(), 0);
  ::kill(worker.pid(), SIGKILL);  // e.g. the machine's OOM killer, between two students
  const WorkerRun next = worker.run(correct);
  ASSERT_EQ(next.exit, WorkerExit::Finished) << next.detail;
  EXPECT_EQ(next.result->status, WorkerStatus::Ok);
  EXPECT_EQ(worker.starts(), 2u);
}

TEST_F(PersistentWorkerTest, AWorkerIsRecycledAfterItsQuotaOfJobs) {
  WorkerProcess worker(GRADER_WORKER_EXE, {20.0, 2048}, scene.vertexCount());
  worker.recycleAfterJobs = 2;
  for (int job = 0; job < 3; ++job) ASSERT_EQ(worker.run(correct).exit, WorkerExit::Finished);
  EXPECT_EQ(worker.starts(), 2u);
}

TEST_F(PersistentWorkerTest, StoppingLeavesNoProcessBehind) {
  WorkerProcess worker(GRADER_WORKER_EXE, {20.0, 2048}, scene.vertexCount());
  ASSERT_EQ(worker.run(correct).exit, WorkerExit::Finished);
  const pid_t pid = worker.pid();
  worker.stop();
  EXPECT_EQ(worker.pid(), -1);
  EXPECT_EQ(::kill(pid, 0), -1);  // reaped: no such process
}

}  // namespace
}  // namespace grader::sandbox
