#include "grader/batch/worker_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <vector>

extern char** environ;

namespace grader::batch {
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

/// The worker's environment: the parent's, with a hermetic Mesa (no disk shader cache, no extra threads).
std::vector<std::string> workerEnvironment() {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    if (entry.rfind("MESA_SHADER_CACHE_DISABLE=", 0) == 0 || entry.rfind("LP_NUM_THREADS=", 0) == 0) continue;
    env.push_back(entry);
  }
  env.emplace_back("MESA_SHADER_CACHE_DISABLE=true");
  env.emplace_back("LP_NUM_THREADS=0");
  return env;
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

const char* workerExitName(WorkerExit exit) {
  switch (exit) {
    case WorkerExit::Finished: return "finished";
    case WorkerExit::TimedOut: return "timed-out";
    case WorkerExit::Crashed: return "crashed";
    case WorkerExit::FailedToStart: return "failed-to-start";
    case WorkerExit::BadResponse: return "bad-response";
  }
  return "crashed";
}

WorkerRun runWorker(const std::string& workerExecutable, const WorkerRequest& request, const WorkerLimits& limits,
                    std::size_t vertexCount) {
  WorkerRun run;
  const Clock::time_point start = Clock::now();
  const std::string requestText = encodeRequest(request);

  Pipe in, out, err;
  if (!makePipe(in) || !makePipe(out) || !makePipe(err)) {
    run.detail = std::string("cannot create pipes: ") + std::strerror(errno);
    return run;
  }
  // Everything the child needs is prepared before fork: after fork it only calls async-signal-safe functions.
  std::vector<std::string> env = workerEnvironment();
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string program = workerExecutable;
  char* argv[] = {program.data(), nullptr};
  const auto memoryBytes = static_cast<rlim_t>(limits.memoryMiB * 1024.0 * 1024.0);

  const pid_t pid = ::fork();
  if (pid < 0) {
    run.detail = std::string("cannot fork: ") + std::strerror(errno);
    return run;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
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
  in.read.reset();
  out.write.reset();
  err.write.reset();
  ::fcntl(in.write.get(), F_SETFL, O_NONBLOCK);

  std::string response, errors;
  std::size_t written = 0;
  bool timedOut = false, tooLarge = false;
  const Clock::time_point deadline =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.timeoutSeconds));
  char buffer[65536];
  while (out.read.get() >= 0 || err.read.get() >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd fds[3];
    nfds_t count = 0;
    const auto watch = [&](const Fd& fd, short events) {
      if (fd.get() >= 0) fds[count++] = {fd.get(), events, 0};
    };
    watch(out.read, POLLIN);
    watch(err.read, POLLIN);
    watch(in.write, POLLOUT);
    const int ready = ::poll(fds, count, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) break;
    for (nfds_t i = 0; i < count && ready > 0; ++i) {
      if (fds[i].revents == 0) continue;
      if (fds[i].fd == in.write.get()) {
        const ssize_t n = writeWithoutSigpipe(in.write.get(), requestText.data() + written, requestText.size() - written);
        if (n > 0) written += static_cast<std::size_t>(n);
        if (n < 0 && errno != EAGAIN) in.write.reset();  // the worker closed its stdin: it will say why
        if (written == requestText.size()) in.write.reset();
        continue;
      }
      Fd& source = fds[i].fd == out.read.get() ? out.read : err.read;
      const ssize_t n = ::read(source.get(), buffer, sizeof buffer);
      if (n <= 0) {
        if (n == 0 || errno != EINTR) source.reset();
        continue;
      }
      std::string& sink = &source == &out.read ? response : errors;
      sink.append(buffer, static_cast<std::size_t>(n));
      if (errors.size() > kMaxStderrBytes) errors.erase(0, errors.size() - kMaxStderrBytes);
      if (response.size() > kMaxResponseBytes) {
        tooLarge = true;
        break;
      }
    }
    if (tooLarge) break;
  }
  in.write.reset();
  if (timedOut || tooLarge) ::kill(-pid, SIGKILL);

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  // The worker may leave children (none today); make sure its whole group is gone.
  ::kill(-pid, SIGKILL);
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();

  std::string stage;
  Result<WorkerResult> decoded =
      decodeResponse(response, request.scenarios.size(), vertexCount, stage);
  run.lastStage = stage;
  if (timedOut) {
    run.exit = WorkerExit::TimedOut;
  } else if (tooLarge) {
    run.exit = WorkerExit::BadResponse;
    run.detail = "the worker sent more than " + std::to_string(kMaxResponseBytes) + " bytes";
  } else if (WIFSIGNALED(status)) {
    run.exit = WorkerExit::Crashed;
    run.signal = WTERMSIG(status);
    run.detail = errors;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && response.empty()) {
    run.exit = WorkerExit::FailedToStart;
    run.detail = "cannot execute " + workerExecutable;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    run.exit = WorkerExit::Crashed;
    run.exitCode = WEXITSTATUS(status);
    run.detail = errors;
  } else if (!decoded) {
    run.exit = WorkerExit::BadResponse;
    run.detail = decoded.diagnostics().front().message;
  } else {
    run.exit = WorkerExit::Finished;
    run.result = std::move(decoded).value();
  }
  return run;
}

}  // namespace grader::batch
