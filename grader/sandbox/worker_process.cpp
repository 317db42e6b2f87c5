#include "grader/sandbox/worker_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <optional>
#include <vector>

extern char** environ;

namespace grader::sandbox {
namespace {

using Clock = std::chrono::steady_clock;

/// AddressSanitizer reserves terabytes of shadow address space at start-up, so an ASan-built worker cannot
/// start under RLIMIT_AS (nor RLIMIT_DATA). In the asan preset (which builds the worker with ASan too) the
/// memory limit is therefore not applied; every other build applies it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kCanLimitAddressSpace = false;
#else
constexpr bool kCanLimitAddressSpace = true;
#endif

/// Largest response accepted from a worker: the outputs of a few hundred scenarios.
constexpr std::size_t kMaxResponseBytes = 512u * 1024u * 1024u;
constexpr std::size_t kMaxStderrBytes = 16u * 1024u;

/// How often a running job's processor time is read: the budget is kept to within this much wall clock.
constexpr int kCpuPollMilliseconds = 20;

/// The wall-clock guards. A job ends as starved (the machine's doing, never the student's) when its worker has
/// used no processor time for kStallSeconds (it is blocked, or the machine does not run it at all), or after
/// kWallGuardFactor times its processor-time budget plus kWallGuardSlackSeconds in all: a machine that gives the
/// worker less than a tenth of a core. A job that runs alone on a core uses processor time at the wall
/// clock's pace, so on a machine that is only busy, not stopped, the budget is what ends a hanging shader.
constexpr double kStallSeconds = 15.0;
constexpr double kWallGuardFactor = 10.0;
constexpr double kWallGuardSlackSeconds = 30.0;

/// The processor time (user + system, all threads) process `pid` has used so far, in seconds; nullopt when it
/// cannot be read (the process is gone).
std::optional<double> processCpuSeconds(pid_t pid) {
  clockid_t clock{};
  if (::clock_getcpuclockid(pid, &clock) != 0) return std::nullopt;
  timespec now{};
  if (::clock_gettime(clock, &now) != 0) return std::nullopt;
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

/// A job's use of processor time: its budget counts from its first stage frame on (a new worker's start-up is
/// not the student's); whether the worker makes any progress at all counts from the request.
class CpuBudget {
 public:
  CpuBudget(pid_t pid, double seconds)
      : pid_(pid), seconds_(seconds), lastProgress_(Clock::now()), lastReading_(processCpuSeconds(pid).value_or(0.0)) {}
  /// Called when the job's first stage frame arrives: the worker is past its start-up.
  void start() {
    if (started_) return;
    started_ = true;
    begin_ = read();
  }
  /// Reads the worker's clock; true once the job has used its budget.
  bool spent() {
    const double now = read();
    if (!started_) return false;
    used_ = now - begin_;
    return used_ >= seconds_;
  }
  /// True when the worker has used no processor time for kStallSeconds.
  bool stalled() const {
    return std::chrono::duration<double>(Clock::now() - lastProgress_).count() >= kStallSeconds;
  }
  double used() const { return used_; }

 private:
  double read() {
    if (const std::optional<double> now = processCpuSeconds(pid_); now && *now > lastReading_) {
      lastReading_ = *now;
      lastProgress_ = Clock::now();
    }
    return lastReading_;
  }

  pid_t pid_;
  double seconds_;
  bool started_ = false;
  double begin_ = 0.0;
  double used_ = 0.0;
  Clock::time_point lastProgress_;
  double lastReading_ = 0.0;
};
/// Owns a file descriptor.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept {
    reset(other.release());
    return *this;
  }
  ~Fd() { reset(); }
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_ = -1;
};

struct Pipe {
  Fd read;
  Fd write;
};

bool makePipe(Pipe& pipe) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  pipe.read.reset(fds[0]);
  pipe.write.reset(fds[1]);
  return true;
}

/// The worker's environment: the parent's, with a hermetic Mesa (no disk shader cache, no extra threads) under
/// `settings` (the parent's own GALLIVM_PERF never reaches it).
std::vector<std::string> workerEnvironment(GlSettings settings) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    if (entry.rfind("MESA_SHADER_CACHE_DISABLE=", 0) == 0 || entry.rfind("LP_NUM_THREADS=", 0) == 0 ||
        entry.rfind("GALLIVM_PERF=", 0) == 0 || entry.rfind("GRADER_GL_SETTINGS=", 0) == 0)
      continue;
    env.push_back(entry);
  }
  env.emplace_back("MESA_SHADER_CACHE_DISABLE=true");
  env.emplace_back("LP_NUM_THREADS=0");
  if (settings != GlSettings::MesaDefault) env.emplace_back("GALLIVM_PERF=nopt");
  env.emplace_back(std::string("GRADER_GL_SETTINGS=") + glSettingsName(settings));
  return env;
}

/// Why a job run under the fast settings must be run again under Mesa's defaults; empty when it need not.
std::string fallBackReason(const WorkerRun& run) {
  if (run.exit == WorkerExit::Crashed) return "crashed";
  if (run.exit == WorkerExit::TimedOut) return "timed-out";
  if (run.exit == WorkerExit::Finished && run.result->status == WorkerStatus::NeedsMesaDefaults) return "not proven";
  return "";
}

/// write() that cannot raise SIGPIPE in the grader when the worker has already exited: the signal is
/// blocked for this thread during the call and a pending one is consumed.
ssize_t writeWithoutSigpipe(int fd, const char* data, std::size_t size) {
  sigset_t pipeSignal, previous;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &previous);
  const ssize_t n = ::write(fd, data, size);
  const int writeErrno = errno;
  if (n < 0 && writeErrno == EPIPE) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipeSignal, nullptr, &zero) == SIGPIPE) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  errno = writeErrno;
  return n;
}

}  // namespace

double wallGuardSeconds(double cpuSeconds) { return kWallGuardFactor * cpuSeconds + kWallGuardSlackSeconds; }

bool raisedByItself(int signal) {
  switch (signal) {
    case SIGSEGV:
    case SIGBUS:
    case SIGFPE:
    case SIGILL:
    case SIGABRT:
    case SIGTRAP:
    case SIGSYS:
    case SIGXCPU:
    case SIGXFSZ: return true;
    default: return false;
  }
}

const char* glSettingsName(GlSettings settings) {
  switch (settings) {
    case GlSettings::Fast: return "fast";
    case GlSettings::MesaDefault: return "mesa-default";
    case GlSettings::FastUnchecked: return "fast-unchecked";
  }
  return "mesa-default";
}

const char* workerExitName(WorkerExit exit) {
  switch (exit) {
    case WorkerExit::Finished: return "finished";
    case WorkerExit::TimedOut: return "timed-out";
    case WorkerExit::Starved: return "starved";
    case WorkerExit::Crashed: return "crashed";
    case WorkerExit::Killed: return "killed";
    case WorkerExit::FailedToStart: return "failed-to-start";
    case WorkerExit::BadResponse: return "bad-response";
  }
  return "crashed";
}

WorkerProcess::WorkerProcess(std::string executable, WorkerLimits limits, std::size_t vertexCount)
    : executable_(std::move(executable)), limits_(limits), vertexCount_(vertexCount) {}

WorkerProcess::~WorkerProcess() { stop(); }

bool WorkerProcess::start(std::string& detail) {
  Pipe in, out, err;
  if (!makePipe(in) || !makePipe(out) || !makePipe(err)) {
    detail = std::string("cannot create pipes: ") + std::strerror(errno);
    return false;
  }
  // Everything the child needs is prepared before fork: after fork it only calls async-signal-safe functions.
  // The pipes are close-on-exec, so a worker that another thread starts meanwhile does not inherit them.
  std::vector<std::string> env = workerEnvironment(limits_.gl);
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string program = executable_;
  char* argv[] = {program.data(), nullptr};
  const auto memoryBytes = static_cast<rlim_t>(limits_.memoryMiB * 1024.0 * 1024.0);

  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    detail = std::string("cannot fork: ") + std::strerror(errno);
    return false;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    // A grader that dies (even by SIGKILL) takes its workers with it: none is left running a student's shader.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    if (kCanLimitAddressSpace) {
      const rlimit memory{memoryBytes, memoryBytes};
      ::setrlimit(RLIMIT_AS, &memory);
    }
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);
    ::dup2(in.read.get(), STDIN_FILENO);
    ::dup2(out.write.get(), STDOUT_FILENO);
    ::dup2(err.write.get(), STDERR_FILENO);
    ::execve(program.c_str(), argv, envp.data());
    const char message[] = "cannot execute the worker\n";
    (void)!::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from the parent, so the group exists before any kill below
  pid_ = pid;
  stdin_ = in.write.release();
  stdout_ = out.read.release();
  stderr_ = err.read.release();
  ::fcntl(stdin_, F_SETFL, O_NONBLOCK);
  ::fcntl(stderr_, F_SETFL, O_NONBLOCK);
  ++starts_;
  jobs_ = 0;
  return true;
}

void WorkerProcess::killAndReap(int& status) {
  ::kill(-pid_, SIGKILL);
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  for (int* fd : {&stdin_, &stdout_, &stderr_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
  pid_ = -1;
}

void WorkerProcess::stop() {
  if (fallback_) fallback_->stop();
  if (pid_ < 0) return;
  if (stdin_ >= 0) ::close(stdin_);
  stdin_ = -1;
  // An idle worker exits as soon as its stdin ends; one that does not within a second is killed.
  int status = 0;
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < deadline) {
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_ || (done < 0 && errno != EINTR)) {
      ::kill(-pid_, SIGKILL);  // the worker may leave children (none today); make sure its group is gone
      for (int* fd : {&stdout_, &stderr_}) {
        if (*fd >= 0) ::close(*fd);
        *fd = -1;
      }
      pid_ = -1;
      return;
    }
    ::usleep(2000);
  }
  killAndReap(status);
}

WorkerRun WorkerProcess::run(const WorkerRequest& request, bool lastJob) {
  if (pid_ >= 0 && jobs_ >= recycleAfterJobs) stop();
  WorkerRun first = runRetryingIdle(request, lastJob);
  first.gl = limits_.gl;
  if (limits_.gl != GlSettings::Fast) return first;
  const std::string reason = fallBackReason(first);
  if (reason.empty()) return first;
  WorkerRun again = runUnderMesaDefaults(request, lastJob);
  again.fellBack = reason;
  again.seconds += first.seconds;
  return again;
}

WorkerRun WorkerProcess::runUnderMesaDefaults(const WorkerRequest& request, bool lastJob) {
  if (limits_.gl == GlSettings::MesaDefault) return run(request, lastJob);
  if (!fallback_) {
    WorkerLimits standard = limits_;
    standard.gl = GlSettings::MesaDefault;
    fallback_ = std::make_unique<WorkerProcess>(executable_, standard, vertexCount_);
  }
  fallback_->recycleAfterJobs = recycleAfterJobs;
  return fallback_->run(request, lastJob);
}

WorkerRun WorkerProcess::runRetryingIdle(const WorkerRequest& request, bool lastJob) {
  const bool reused = pid_ >= 0;
  WorkerRun first = runOnce(request, lastJob);
  const bool diedIdle = (first.exit == WorkerExit::Crashed || first.exit == WorkerExit::Killed ||
                         first.exit == WorkerExit::BadResponse) &&
                        first.lastStage.empty();
  if (!reused || !diedIdle) return first;
  WorkerRun retried = runOnce(request, lastJob);
  retried.seconds += first.seconds;
  return retried;
}

WorkerRun WorkerProcess::runOnce(const WorkerRequest& request, bool lastJob) {
  WorkerRun run;
  const Clock::time_point began = Clock::now();
  // Moved out, not copied: a run holds every scenario's captured outputs (a megabyte or more).
  const auto finish = [&]() -> WorkerRun {
    run.seconds = std::chrono::duration<double>(Clock::now() - began).count();
    return std::move(run);
  };
  const bool fresh = pid_ < 0;
  if (fresh && !start(run.detail)) return finish();

  const std::string frame = encodeRequestFrame(request);
  std::size_t written = 0;
  std::string response, errors;
  ResponseScan scan;
  bool timedOut = false, tooLarge = false, stdoutEnded = false;
  const double wallSeconds = limits_.wallSeconds > 0.0 ? limits_.wallSeconds : wallGuardSeconds(limits_.cpuSeconds);
  const Clock::time_point deadline =
      began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wallSeconds));
  CpuBudget cpu(pid_, limits_.cpuSeconds);
  if (!fresh) cpu.start();  // an idle worker: what it uses from now on is the job's
  // Whether the job's budget or the wall-clock guard ended it: the first is the shader's doing, the second
  // the machine's.
  const auto outOfTime = [&] {
    if (!scan.lastStage.empty()) cpu.start();
    if (cpu.spent()) return true;
    return cpu.stalled() || Clock::now() >= deadline;
  };
  char buffer[65536];
  while (scan.state == ResponseScan::State::Incomplete && !stdoutEnded && !tooLarge) {
    if (outOfTime()) {
      timedOut = true;
      break;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd fds[3];
    nfds_t count = 0;
    fds[count++] = {stdout_, POLLIN, 0};
    if (stderr_ >= 0) fds[count++] = {stderr_, POLLIN, 0};
    if (stdin_ >= 0 && written < frame.size()) fds[count++] = {stdin_, POLLOUT, 0};
    const int ready = ::poll(fds, count, static_cast<int>(std::clamp<long long>(left, 0, kCpuPollMilliseconds)));
    if (ready < 0 && errno != EINTR) break;
    for (nfds_t i = 0; i < count && ready > 0; ++i) {
      if (fds[i].revents == 0) continue;
      if (fds[i].fd == stdin_) {
        const ssize_t n = writeWithoutSigpipe(stdin_, frame.data() + written, frame.size() - written);
        if (n > 0) written += static_cast<std::size_t>(n);
        const bool closed = n < 0 && errno != EAGAIN;  // the worker closed its stdin: it will say why
        if (closed || (lastJob && written == frame.size())) {
          ::close(stdin_);
          stdin_ = -1;
        }
      } else if (fds[i].fd == stderr_) {
        const ssize_t n = ::read(stderr_, buffer, sizeof buffer);
        if (n > 0) errors.append(buffer, static_cast<std::size_t>(n));
        if (errors.size() > kMaxStderrBytes) errors.erase(0, errors.size() - kMaxStderrBytes);
        if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
          ::close(stderr_);
          stderr_ = -1;
        }
      } else {
        const ssize_t n = ::read(stdout_, buffer, sizeof buffer);
        if (n == 0 || (n < 0 && errno != EINTR)) {
          stdoutEnded = true;
          continue;
        }
        if (n < 0) continue;
        response.append(buffer, static_cast<std::size_t>(n));
        scan = scanResponse(response);
        tooLarge = response.size() > kMaxResponseBytes;
      }
    }
  }
  run.lastStage = scan.lastStage;
  if (!scan.lastStage.empty()) cpu.start();
  cpu.spent();  // the job's processor time so far, for the record
  run.cpuSeconds = cpu.used();

  if (scan.state == ResponseScan::State::Complete) {
    Result<WorkerResult> decoded =
        decodeResponse(std::string_view(response).substr(0, scan.size), request, vertexCount_, run.lastStage);
    if (decoded && response.size() == scan.size) {
      ++jobs_;
      run.exit = WorkerExit::Finished;
      run.result = std::move(decoded).value();
      if (lastJob) stop();
      return finish();
    }
    int status = 0;
    killAndReap(status);
    run.exit = WorkerExit::BadResponse;
    run.detail = decoded ? "the worker sent bytes after its result" : decoded.diagnostics().front().message;
    return finish();
  }
  int status = 0;
  if (timedOut || tooLarge || scan.state == ResponseScan::State::Malformed) {
    const bool spent = cpu.spent();
    run.cpuSeconds = cpu.used();
    killAndReap(status);
    run.exit = !timedOut ? WorkerExit::BadResponse : spent ? WorkerExit::TimedOut : WorkerExit::Starved;
    if (tooLarge) run.detail = "the worker sent more than " + std::to_string(kMaxResponseBytes) + " bytes";
    if (scan.state == ResponseScan::State::Malformed) run.detail = "the worker's response holds an unknown frame";
    return finish();
  }

  // The worker closed its stdout before answering: it is exiting. Wait for it (draining its stderr) until the
  // job's deadline, then kill it.
  bool exited = false;
  bool spent = false;
  while (!exited && !(spent = cpu.spent()) && !cpu.stalled() && Clock::now() < deadline) {
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      exited = true;
      break;
    }
    if (stderr_ >= 0) {
      const ssize_t n = ::read(stderr_, buffer, sizeof buffer);
      if (n > 0) errors.append(buffer, static_cast<std::size_t>(n));
      if (errors.size() > kMaxStderrBytes) errors.erase(0, errors.size() - kMaxStderrBytes);
    }
    ::usleep(1000);
  }
  if (stderr_ >= 0) {
    ssize_t n;
    while ((n = ::read(stderr_, buffer, sizeof buffer)) > 0) errors.append(buffer, static_cast<std::size_t>(n));
    if (errors.size() > kMaxStderrBytes) errors.erase(0, errors.size() - kMaxStderrBytes);
  }
  if (!exited) {
    run.cpuSeconds = cpu.used();
    killAndReap(status);
    run.exit = spent ? WorkerExit::TimedOut : WorkerExit::Starved;
    return finish();
  }
  ::kill(-pid_, SIGKILL);  // the worker may leave children (none today); make sure its group is gone
  for (int* fd : {&stdin_, &stdout_, &stderr_}) {
    if (*fd >= 0) ::close(*fd);
    *fd = -1;
  }
  pid_ = -1;
  if (WIFSIGNALED(status)) {
    run.signal = WTERMSIG(status);
    run.exit = raisedByItself(run.signal) ? WorkerExit::Crashed : WorkerExit::Killed;
    run.detail = errors;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && response.empty()) {
    run.exit = WorkerExit::FailedToStart;
    run.detail = "cannot execute " + executable_;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    run.exit = WorkerExit::Crashed;
    run.exitCode = WEXITSTATUS(status);
    run.detail = errors;
  } else {
    run.exit = WorkerExit::BadResponse;
    run.detail = "the worker exited before it answered";
  }
  return finish();
}

WorkerRun runWorker(const std::string& workerExecutable, const WorkerRequest& request, const WorkerLimits& limits,
                    std::size_t vertexCount) {
  WorkerProcess worker(workerExecutable, limits, vertexCount);
  return worker.run(request, true);
}

}  // namespace grader::sandbox
