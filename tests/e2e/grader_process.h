#pragma once
// The real `grader` as a background process, and as a user that file permissions apply to: what the tests of
// faults outside the student's work need (a second run while the first holds the folder, a worker killed while it
// runs, a folder the grader may not read).

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/e2e/cli_runner.h"
#include "tests/unprivileged.h"

namespace grader::e2e {

/// The grader executable as a user the permissions apply to. As root (CI), copies of grader and grader-worker
/// (the worker is found beside the grader) in a folder of their own run as nobody through setpriv: nobody may
/// not even enter the build folder (a root-owned checkout). Otherwise GRADER_EXE runs as it is.
class GraderCommand {
 public:
  explicit GraderCommand(bool unprivileged) {
    namespace fs = std::filesystem;
    if (!unprivileged || !testing_support::runningAsRoot()) {
      command_ = shellQuote(GRADER_EXE);
      return;
    }
    char folder[] = "/tmp/grader-unprivileged-XXXXXX";
    folder_ = ::mkdtemp(folder);
    fs::permissions(folder_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                 fs::perms::others_read | fs::perms::others_exec);
    const fs::path grader = GRADER_EXE;
    for (const fs::path& exe : {grader, grader.parent_path() / "grader-worker"})
      fs::copy_file(exe, folder_ / exe.filename(), fs::copy_options::overwrite_existing);
    command_ = testing_support::unprivilegedPrefix() + shellQuote((folder_ / "grader").string());
  }
  ~GraderCommand() {
    std::error_code ec;
    if (!folder_.empty()) std::filesystem::remove_all(folder_, ec);
  }
  GraderCommand(const GraderCommand&) = delete;
  GraderCommand& operator=(const GraderCommand&) = delete;

  /// The command line that starts the grader, for /bin/sh.
  const std::string& command() const { return command_; }

  /// Runs the grader with `args` (quoted as needed) to its end.
  CliRun run(const std::string& args) const {
    char errTemplate[] = "/tmp/grader-e2e-stderr-XXXXXX";
    const int errFd = ::mkstemp(errTemplate);
    if (errFd >= 0) ::close(errFd);
    const std::string errFile = errTemplate;
    CliRun result;
    FILE* pipe = ::popen((command_ + " " + args + " 2>" + shellQuote(errFile)).c_str(), "r");
    if (pipe == nullptr) return result;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(errFile, std::ios::binary);
    std::ostringstream text;
    text << err.rdbuf();
    result.err = text.str();
    std::remove(errFile.c_str());
    return result;
  }

 private:
  std::filesystem::path folder_;
  std::string command_;
};

/// A grader run in the background: its pid is the grader's own (sh execs the command).
class BackgroundRun {
 public:
  BackgroundRun(const GraderCommand& grader, const std::string& args, const std::filesystem::path& errFile) {
    const std::string command = "exec " + grader.command() + " " + args + " >/dev/null 2>" + shellQuote(errFile.string());
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~BackgroundRun() {
    if (pid_ > 0 && !ended_) {
      ::kill(pid_, SIGKILL);
      wait(std::chrono::seconds(60));
    }
  }
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  pid_t pid() const { return pid_; }
  bool running() {
    if (ended_) return false;
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) finish(status);
    return !ended_;
  }
  /// Waits for the run to end (at most `guard`: a hang guard, then it is killed); its exit code, or -1 for a
  /// signal.
  int wait(std::chrono::seconds guard) {
    const auto deadline = std::chrono::steady_clock::now() + guard;
    while (running() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!ended_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      finish(status);
    }
    return exitCode_;
  }

 private:
  void finish(int status) {
    ended_ = true;
    exitCode_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  pid_t pid_ = -1;
  bool ended_ = false;
  int exitCode_ = -1;
};

/// The processes whose parent is `parent` and whose command name is `name` ("grader-worker").
inline std::vector<pid_t> childrenNamed(pid_t parent, const std::string& name) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string pidText = entry.path().filename().string();
    if (pidText.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    // pid (comm) state ppid ...: comm may hold spaces, so read from the last ')'.
    const std::size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && line.substr(open + 1, close - open - 1) == name.substr(0, 15))
      found.push_back(static_cast<pid_t>(std::stol(pidText)));
  }
  return found;
}

/// The processor time process `pid` has used, in seconds (user + system, from /proc); 0 when it is gone.
inline double processorSeconds(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && rest >> field; ++i)
    if (i == 14 || i == 15) ticks += std::stod(field);  // utime, stime
  return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

}  // namespace grader::e2e
