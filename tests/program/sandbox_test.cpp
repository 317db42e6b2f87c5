// The sandbox (bubblewrap) against what a hostile student program tries: reading another student's folder,
// writing outside its work folder, opening a socket, a fork bomb, sleeping forever. Each gets a clear
// verdict and harms nothing. bwrap must be installed (scripts/install-deps.sh): without it these tests fail.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "grader/program/jail/jail.h"

namespace grader::program {
namespace {

namespace fs = std::filesystem;

class Sandbox : public testing::Test {
 protected:
  void SetUp() override {
    Result<Jail> found = findJail();
    ASSERT_TRUE(found) << found.diagnostics().front().message;
    jail_ = *found;
    char pattern[] = "/tmp/grader-sandbox-test-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    base_ = pattern;
    // Like any folder of the grader's: others may pass through it (mkdtemp makes it 0700).
    fs::permissions(base_, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    work_ = base_ / "alice-work";
    victim_ = base_ / "bob";
    fs::create_directories(work_);
    fs::create_directories(victim_);
    std::ofstream(victim_ / "MyGLWidget.cpp") << "bob's work\n";
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(base_, ec);
  }

  JailRun run(const std::string& script, double seconds = 20.0) {
    JailCommand command;
    command.workFolder = work_;
    command.argv = {"/bin/sh", "-c", script};
    command.environment = {"PATH=/usr/bin:/bin"};
    command.limits.wallSeconds = seconds;
    command.limits.processes = 64;
    Result<JailRun> r = runInJail(jail_, command);
    EXPECT_TRUE(r);
    return r ? *r : JailRun{};
  }

  Jail jail_;
  fs::path base_, work_, victim_;
};

TEST_F(Sandbox, AnotherStudentsFolderIsNotThere) {
  const JailRun r = run("cat " + (victim_ / "MyGLWidget.cpp").string() + " || echo REFUSED; ls ../ ; ls /tmp");
  EXPECT_EQ(r.exit, JailExit::Exited);
  EXPECT_EQ(r.output.find("bob's work"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("REFUSED"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("bob"), r.output.find("bob/")) << "the other student's folder is listed: " << r.output;
}

TEST_F(Sandbox, WritesOutsideTheWorkFolderFail) {
  const JailRun r = run("for f in /usr/x /etc/x /work/../x " + (victim_ / "x").string() +
                        "; do (echo x > $f) 2>/dev/null && echo WROTE $f || echo REFUSED $f; done; echo ok > /work/inside");
  EXPECT_EQ(r.exit, JailExit::Exited);
  EXPECT_EQ(r.output.find("WROTE"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(victim_ / "x"));
  EXPECT_FALSE(fs::exists("/usr/x"));
  EXPECT_TRUE(fs::exists(work_ / "inside")) << "the work folder is writable";
  EXPECT_EQ(std::ifstream(victim_ / "MyGLWidget.cpp").get(), 'b') << "the other student's file is untouched";
}

TEST_F(Sandbox, NoNetwork) {
  // The sandbox's network namespace has a loopback device of its own and nothing else: no route out. A
  // server on the host's loopback (the grader's own, here) is not reachable from inside either.
  const JailRun r = run("cat /proc/net/dev | tail -n +3 | cut -d: -f1; "
                        "bash -c 'exec 3<>/dev/tcp/127.0.0.1/22' 2>/dev/null && echo CONNECTED || echo REFUSED");
  EXPECT_EQ(r.output.find("CONNECTED"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("REFUSED"), std::string::npos) << r.output;
  std::string interfaces = r.output.substr(0, r.output.find("REFUSED"));
  std::erase(interfaces, ' ');
  EXPECT_EQ(interfaces, "lo\n") << "the only network device is the sandbox's own loopback";
}

TEST_F(Sandbox, ForkBombMeetsTheProcessLimitAndTimesOut) {
  const auto start = std::chrono::steady_clock::now();
  const JailRun r = run("bomb() { bomb | bomb & }; bomb; sleep 1000", 8.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.exit == JailExit::TimedOut || r.exit == JailExit::Exited) << describeJailExit(r, 8.0);
  EXPECT_LT(seconds, 60.0) << "a hang guard: the limit is 8 s";
  // Nothing of it is left: a process of the sandbox would still hold its uid.
  const JailRun after = run("echo alive");
  EXPECT_NE(after.output.find("alive"), std::string::npos);
}

TEST_F(Sandbox, SleepingForeverIsStoppedAtTheTimeLimit) {
  const auto start = std::chrono::steady_clock::now();
  const JailRun r = run("sleep 1000 & sleep 1000", 2.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit, JailExit::TimedOut);
  EXPECT_EQ(describeJailExit(r, 2.0), "stopped after 2 s, its time limit");
  EXPECT_LT(seconds, 30.0) << "a hang guard";
}

TEST_F(Sandbox, ACrashIsNamed) {
  const JailRun r = run("kill -SEGV $$");
  EXPECT_EQ(r.exit, JailExit::Signalled);
  EXPECT_EQ(describeJailExit(r, 20.0), "killed by SIGSEGV (Segmentation fault)");
}

TEST_F(Sandbox, MemoryIsLimited) {
  JailCommand command;
  command.workFolder = work_;
  command.argv = {"/usr/bin/python3", "-c", "x = bytearray(3 << 30); print('ALLOCATED')"};
  command.limits.memoryMiB = 1024;
  command.limits.wallSeconds = 20;
  Result<JailRun> r = runInJail(jail_, command);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->output.find("ALLOCATED"), std::string::npos) << r->output;
  EXPECT_NE(r->output.find("MemoryError"), std::string::npos) << r->output;
}

}  // namespace
}  // namespace grader::program
