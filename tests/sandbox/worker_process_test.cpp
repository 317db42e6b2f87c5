#include "grader/sandbox/worker_process.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>

namespace grader::sandbox {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

/// A hang guard for the tests below: far above any limit they set, so that only a grader that hangs reaches it.
constexpr double kHangGuardSeconds = 120.0;

/// Fake workers: small shell scripts that misbehave in one way each.
class WorkerProcessTest : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("worker-process-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string script(const std::string& name, const std::string& body) {
    const fs::path path = dir / name;
    std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(path, fs::perms::owner_all);
    return path.string();
  }

  fs::path dir;
  WorkerRequest request{"/dev/null", "a.vert", "", "", {}, {}, {}, {}, {}, {}, std::nullopt, 256};
};

TEST_F(WorkerProcessTest, AWorkerThatSpendsItsProcessorTimeHasTimedOut) {
  // Reports a stage, then spins (also ignoring SIGTERM): it uses processor time until SIGKILL ends it.
  const WorkerRun run = runWorker(
      script("spin", "trap '' TERM\nprintf 'S\\010\\000\\000\\000validate'\nwhile :; do :; done"), request,
      {.cpuSeconds = 0.5, .memoryMiB = 2048, .wallSeconds = kHangGuardSeconds}, 0);
  EXPECT_EQ(run.exit, WorkerExit::TimedOut);
  EXPECT_EQ(run.lastStage, "validate");
  EXPECT_GE(run.cpuSeconds, 0.5);
  EXPECT_LT(run.seconds, kHangGuardSeconds);  // the processor-time budget ended it, not the wall-clock guard
}

TEST_F(WorkerProcessTest, AWorkerThatWaitsWithoutWorkingIsStarvedNotTimedOut) {
  // Reports a stage, then sleeps: the wall-clock guard ends it with its processor time unspent, which is what a
  // machine too busy to run the worker looks like. It is not the shader's doing.
  const WorkerRun run =
      runWorker(script("sleepy", "trap '' TERM\nprintf 'S\\010\\000\\000\\000validate'\nsleep 600"), request,
                {.cpuSeconds = 60.0, .memoryMiB = 2048, .wallSeconds = 1.0}, 0);
  EXPECT_EQ(run.exit, WorkerExit::Starved);
  EXPECT_EQ(run.lastStage, "validate");
  EXPECT_LT(run.cpuSeconds, 1.0);
}

TEST(WallGuard, IsFarAboveTheProcessorTimeBudget) {
  for (const double budget : {0.5, 2.0, 20.0, 600.0}) EXPECT_GE(wallGuardSeconds(budget), 10.0 * budget);
}

TEST_F(WorkerProcessTest, AWorkerKilledByASignalHasCrashed) {
  const WorkerRun run = runWorker(script("segv", "printf 'S\\012\\000\\000\\000gl-compile'\nkill -SEGV $$"), request,
                                  {10.0, 2048}, 0);
  EXPECT_EQ(run.exit, WorkerExit::Crashed);
  EXPECT_EQ(run.signal, SIGSEGV);
  EXPECT_EQ(run.lastStage, "gl-compile");
}

TEST_F(WorkerProcessTest, AWorkerKilledFromOutsideWasKilledNotCrashed) {
  // SIGKILL is what the kernel's out-of-memory killer sends; SIGTERM what an administrator does. Neither is raised
  // by the code a shader makes, so neither is the shader's crash.
  for (const auto& [name, signal] : {std::pair{"KILL", SIGKILL}, {"TERM", SIGTERM}, {"INT", SIGINT}}) {
    const WorkerRun run = runWorker(
        script(std::string("killed-") + name, std::string("printf 'S\\007\\000\\000\\000gl-draw'\nkill -") + name + " $$"),
        request,
        {10.0, 2048}, 0);
    EXPECT_EQ(run.exit, WorkerExit::Killed) << name;
    EXPECT_EQ(run.signal, signal) << name;
    EXPECT_EQ(run.lastStage, "gl-draw") << name;
  }
}

TEST(RaisedByItself, TellsTheShadersFaultsFromSignalsSentFromOutside) {
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) EXPECT_TRUE(raisedByItself(signal)) << signal;
  for (const int signal : {SIGKILL, SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGUSR1}) EXPECT_FALSE(raisedByItself(signal)) << signal;
}

TEST_F(WorkerProcessTest, AWorkerThatExitsWithAnErrorHasCrashed) {
  const WorkerRun run = runWorker(script("fail", "echo 'out of memory' >&2\nexit 3"), request, {10.0, 2048}, 0);
  EXPECT_EQ(run.exit, WorkerExit::Crashed);
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_THAT(run.detail, HasSubstr("out of memory"));
}

TEST_F(WorkerProcessTest, GarbageIsABadResponse) {
  const WorkerRun run = runWorker(script("garbage", "cat > /dev/null\necho hello"), request, {10.0, 2048}, 0);
  EXPECT_EQ(run.exit, WorkerExit::BadResponse);
}

TEST_F(WorkerProcessTest, AMissingExecutableFailsToStart) {
  const WorkerRun run = runWorker((dir / "nothing-here").string(), request, {10.0, 2048}, 0);
  EXPECT_EQ(run.exit, WorkerExit::FailedToStart);
}

TEST_F(WorkerProcessTest, AWorkerThatNeverReadsItsRequestDoesNotBlockTheGrader) {
  // A request far larger than a pipe's buffer, to a worker that exits without reading it.
  request.displayPath = std::string(4 * 1024 * 1024, 'x');
  const WorkerRun run = runWorker(script("deaf", "exit 0"), request, {5.0, 2048}, 0);
  EXPECT_EQ(run.exit, WorkerExit::BadResponse);
}

TEST_F(WorkerProcessTest, TheMemoryLimitApplies) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer builds apply no address-space limit (see worker_process.cpp); the default "
                  "and dev presets run this test";
#endif
  // With a 256 MiB address-space limit, dd cannot allocate its 1 GiB buffer; without it, it can.
  const std::string hog = script("hog", "exec dd if=/dev/zero of=/dev/null bs=1G count=1");
  const WorkerRun limited = runWorker(hog, request, {10.0, 256}, 0);
  EXPECT_EQ(limited.exit, WorkerExit::Crashed);
  EXPECT_THAT(limited.detail, HasSubstr("memory exhausted"));
  const WorkerRun roomy = runWorker(hog, request, {10.0, 4096}, 0);
  EXPECT_THAT(roomy.detail, testing::Not(HasSubstr("memory exhausted")));
}

}  // namespace
}  // namespace grader::sandbox
