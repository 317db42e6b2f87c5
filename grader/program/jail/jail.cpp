#include "grader/program/jail/jail.h"

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>

namespace grader::program {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Where bwrap is: $GRADER_BWRAP, else the first bwrap on PATH.
std::string bwrapPath() {
  if (const char* forced = std::getenv("GRADER_BWRAP"); forced != nullptr && *forced != '\0') return forced;
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty()) {
      const fs::path candidate = fs::path(dir) / "bwrap";
      if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

/// A uid of this run's own (root only): distinct between concurrent runs of this grader, never a real user's.
uid_t runUid() {
  static std::atomic<unsigned> counter{0};
  const unsigned slot = counter.fetch_add(1) % 1024u;
  return static_cast<uid_t>(0x30000000u + ((static_cast<unsigned>(getpid()) & 0xffffu) << 10) + slot);
}

/// bwrap's arguments for `command`, up to and including "--" and the command.
std::vector<std::string> bwrapArguments(const Jail& jail, const JailCommand& command) {
  std::vector<std::string> args = {jail.bwrap, "--unshare-all", "--unshare-user", "--die-with-parent", "--new-session",
                                   "--cap-drop", "ALL", "--clearenv", "--ro-bind", "/usr", "/usr"};
  // Debian's merged /usr: /bin, /lib, ... are links into it; a system without the link keeps its folder.
  for (const char* top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
    std::error_code ec;
    if (fs::is_symlink(top, ec)) {
      args.insert(args.end(), {"--symlink", fs::read_symlink(top, ec).string(), top});
    } else if (fs::is_directory(top, ec)) {
      args.insert(args.end(), {"--ro-bind", top, top});
    }
  }
  args.insert(args.end(), {"--ro-bind", "/etc", "/etc", "--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp",
                           "--bind", command.workFolder.string(), "/work", "--remount-ro", "/", "--chdir",
                           command.insideCwd});
  for (const std::string& variable : command.environment) {
    const std::size_t eq = variable.find('=');
    if (eq == std::string::npos) continue;
    args.insert(args.end(), {"--setenv", variable.substr(0, eq), variable.substr(eq + 1)});
  }
  args.emplace_back("--");
  args.insert(args.end(), command.argv.begin(), command.argv.end());
  return args;
}

void setLimit(int resource, rlim_t value) {
  const struct rlimit limit{value, value};
  setrlimit(resource, &limit);
}

/// Gives the work folder to `uid`, recursively (root only).
void chownTree(const fs::path& folder, uid_t uid) {
  std::error_code ec;
  lchown(folder.c_str(), uid, uid);
  for (fs::recursive_directory_iterator it(folder, fs::directory_options::none, ec), end; it != end; it.increment(ec)) {
    if (ec) break;
    lchown(it->path().c_str(), uid, uid);
  }
}

}  // namespace

Result<Jail> findJail() {
  Jail jail;
  jail.bwrap = bwrapPath();
  if (jail.bwrap.empty())
    return fail("bubblewrap (bwrap) is not installed, so the grader cannot run student programs safely", {},
                "install it: scripts/install-deps.sh, or apt-get install bubblewrap");
  jail.dropToOwnUid = geteuid() == 0;
  // Try every namespace and mount this sandbox uses once, on an empty work folder.
  char pattern[] = "/tmp/grader-jail-probe-XXXXXX";
  const char* probeFolder = mkdtemp(pattern);
  if (probeFolder == nullptr) return fail("the grader cannot make a temporary folder to try bubblewrap in", {});
  JailCommand probe;
  probe.workFolder = probeFolder;
  probe.argv = {"/bin/sh", "-c", "echo ok > /work/probe"};
  probe.limits.wallSeconds = 20.0;
  Result<JailRun> run = runInJail(jail, probe);
  std::error_code ec;
  const bool wrote = fs::exists(fs::path(probeFolder) / "probe", ec);
  fs::remove_all(probeFolder, ec);
  if (!run) return run.failure();
  if (run->exit != JailExit::Exited || run->code != 0 || !wrote) {
    std::string output = run->output.substr(0, 400);
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
    return fail("bubblewrap cannot make its sandbox on this machine (" + describeJailExit(*run, 20.0) +
                    (output.empty() ? "" : ": " + output) + ")",
                {},
                "it needs unprivileged user namespaces (sysctl kernel.unprivileged_userns_clone=1, "
                "user.max_user_namespaces > 0); inside a container, allow them or run the grader on the host");
  }
  return jail;
}

Result<JailRun> runInJail(const Jail& jail, const JailCommand& command) {
  std::error_code ec;
  if (!fs::is_directory(command.workFolder, ec))
    return fail("the sandbox's work folder " + command.workFolder.string() + " does not exist");
  const uid_t uid = jail.dropToOwnUid ? runUid() : getuid();
  if (jail.dropToOwnUid) chownTree(command.workFolder, uid);

  std::vector<std::string> args = bwrapArguments(jail, command);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  char* noEnvironment[] = {nullptr};

  int pipeFds[2];
  if (pipe2(pipeFds, O_CLOEXEC) != 0) return fail(std::string("the grader cannot make a pipe: ") + std::strerror(errno));
  const JailLimits& limits = command.limits;
  const Clock::time_point start = Clock::now();
  const pid_t child = fork();
  if (child < 0) {
    close(pipeFds[0]);
    close(pipeFds[1]);
    return fail(std::string("the grader cannot start the sandbox: ") + std::strerror(errno));
  }
  if (child == 0) {
    // Only async-signal-safe calls from here to exec.
    setpgid(0, 0);
    dup2(pipeFds[1], 1);
    dup2(pipeFds[1], 2);
    const int devNull = open("/dev/null", O_RDONLY);
    if (devNull >= 0) dup2(devNull, 0);
    setLimit(RLIMIT_AS, static_cast<rlim_t>(limits.memoryMiB * 1024.0 * 1024.0));
    setLimit(RLIMIT_CPU, static_cast<rlim_t>(limits.cpuSeconds));
    setLimit(RLIMIT_FSIZE, static_cast<rlim_t>(limits.fileMiB * 1024.0 * 1024.0));
    setLimit(RLIMIT_CORE, 0);
    // Counted per user namespace: the sandbox's processes and threads, bwrap's own two included.
    setLimit(RLIMIT_NPROC, static_cast<rlim_t>(limits.processes));
    if (jail.dropToOwnUid) {
      const gid_t gid = static_cast<gid_t>(uid);
      if (setgroups(0, nullptr) != 0 || setresgid(gid, gid, gid) != 0 || setresuid(uid, uid, uid) != 0) _exit(126);
    }
    execve(argv[0], argv.data(), noEnvironment);
    _exit(127);
  }
  close(pipeFds[1]);
  JailRun run;
  const int readFd = pipeFds[0];
  fcntl(readFd, F_SETFL, O_NONBLOCK);
  bool open = true;
  int status = 0;
  bool exited = false;
  bool killed = false;
  while (!exited) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (!killed && elapsed > limits.wallSeconds) {
      // bwrap's own process group; the sandbox's processes die with it (--die-with-parent, PID namespace).
      kill(-child, SIGKILL);
      kill(child, SIGKILL);
      killed = true;
    }
    if (open) {
      pollfd p{readFd, POLLIN, 0};
      poll(&p, 1, 20);
      char buffer[8192];
      for (;;) {
        const ssize_t n = read(readFd, buffer, sizeof buffer);
        if (n > 0) {
          const std::size_t room = command.outputLimitBytes > run.output.size() ? command.outputLimitBytes - run.output.size() : 0;
          run.output.append(buffer, std::min<std::size_t>(room, static_cast<std::size_t>(n)));
          if (static_cast<std::size_t>(n) > room) run.outputCut = true;
          continue;
        }
        if (n == 0) open = false;
        break;
      }
    } else {
      usleep(10000);
    }
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) exited = true;
  }
  close(readFd);
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (killed) {
    run.exit = JailExit::TimedOut;
  } else if (WIFSIGNALED(status)) {
    run.exit = JailExit::Signalled;
    run.signal = WTERMSIG(status);
  } else {
    run.exit = JailExit::Exited;
    run.code = WEXITSTATUS(status);
    // bwrap passes on the command's status: a command killed by signal N exits 128 + N.
    if (run.code > 128 && run.code < 128 + 65) {
      run.exit = JailExit::Signalled;
      run.signal = run.code - 128;
    }
  }
  return run;
}

std::string describeJailExit(const JailRun& run, double wallSeconds) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", wallSeconds);
  switch (run.exit) {
    case JailExit::Exited: return "exit code " + std::to_string(run.code);
    case JailExit::Signalled: {
      const char* name = sigabbrev_np(run.signal);
      return std::string("killed by SIG") + (name != nullptr ? name : std::to_string(run.signal)) + " (" +
             strsignal(run.signal) + ")";
    }
    case JailExit::TimedOut: return std::string("stopped after ") + seconds + " s, its time limit";
  }
  return "";
}

}  // namespace grader::program
