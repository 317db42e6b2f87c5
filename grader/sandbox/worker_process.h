#pragma once
/// Running jobs in a worker process under a processor-time, a wall-clock and a memory limit. The parent never
/// makes a GL call and never parses GLSL: all of that happens in the worker executable (grader-worker), which
/// serves one job after another so that its start-up (glslang's tables, the GL context, the scene) is paid once.
///
/// A job's budget is processor time, not wall-clock time: what a shader costs is a property of the shader
/// (and of the machine's speed), while the wall clock also counts every other process the machine runs. A job
/// that uses up its processor time has hung; a job stopped by the wall-clock guard while it still had processor
/// time left was starved by the machine, which is never the student's doing.

#include <sys/types.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "grader/sandbox/protocol.h"

namespace grader::sandbox {

/// The Mesa settings a worker process runs under. Fast: llvmpipe without LLVM's optimisation passes
/// (GALLIVM_PERF=nopt), bit-identical outputs for every shader whose operations are proven (glsl/fast_gl.h) at
/// about half the cost; MesaDefault: Mesa as it comes. FastUnchecked: the fast settings for every shader, proven
/// or not (only for the identity test and the benchmarks, which compare both settings). The worker learns its
/// settings from $GRADER_GL_SETTINGS (glSettingsName).
enum class GlSettings { Fast, MesaDefault, FastUnchecked };
const char* glSettingsName(GlSettings settings);

struct WorkerLimits {
  /// Processor time (user + system, every thread of the worker) one job may use, counted from the job's first
  /// stage frame: a new worker's own start-up is not the student's.
  double cpuSeconds = 20.0;
  double memoryMiB = 2048.0;  ///< RLIMIT_AS of the worker (not applied in AddressSanitizer builds)
  /// Wall clock one job may take, from sending the request to its last frame (a new worker's start included);
  /// 0: wallGuardSeconds(cpuSeconds).
  double wallSeconds = 0.0;
  /// Under Fast, a job is run again under MesaDefault (in a second worker, kept for the next) when the worker says its
  /// shader is not proven for Fast, or when it crashed or timed out (unoptimised code is slower, and another
  /// code generator): no verdict rests on the fast settings alone unless they are proven exact for it.
  GlSettings gl = GlSettings::Fast;
};

/// The wall-clock guard for a processor-time budget: far above it, so that only a machine that gives the worker
/// almost no share of a core reaches it. A worker that uses no processor time at all for 15 s (blocked, or
/// stopped) is starved sooner.
double wallGuardSeconds(double cpuSeconds);

enum class WorkerExit {
  Finished,       ///< answered with a complete response
  TimedOut,       ///< killed once the job had used its processor time (the shader hangs or is far too slow)
  Starved,        ///< killed by the wall-clock guard with processor time left: the machine, not the shader
  Crashed,        ///< died by a signal it raised itself (SIGSEGV, SIGABRT, ...) or exited non-zero (e.g. a stack
                  ///< overflow in the GL compiler)
  Killed,         ///< ended by a signal from outside that the grader did not send (SIGKILL from the kernel's OOM
                  ///< killer, SIGTERM from an administrator): the machine, never the shader
  FailedToStart,  ///< the worker executable could not be started
  BadResponse,    ///< its response was incomplete or malformed
};
const char* workerExitName(WorkerExit exit);

struct WorkerRun {
  WorkerExit exit = WorkerExit::FailedToStart;
  std::optional<WorkerResult> result;  ///< when Finished
  std::string lastStage;               ///< the step the worker was in when it stopped ("validate", "run", ...)
  int signal = 0;                      ///< the signal that ended it, when Crashed or Killed by a signal
  int exitCode = 0;
  std::string detail;       ///< what went wrong, for FailedToStart / BadResponse / Crashed
  double seconds = 0.0;     ///< wall clock of the job, including a worker start when one was needed
  double cpuSeconds = 0.0;  ///< processor time the worker used on the job (from its first stage frame)
  GlSettings gl = GlSettings::Fast;  ///< the settings of the run that answered
  /// Why the job was run again under Mesa's defaults ("not proven", "crashed", "timed-out"); empty if not.
  std::string fellBack;
};

/// One worker process, started on the first job and replaced after one that timed out, crashed or answered
/// badly. Not thread-safe: one thread drives one WorkerProcess. Never throws.
class WorkerProcess {
 public:
  WorkerProcess(std::string executable, WorkerLimits limits, std::size_t vertexCount);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// Runs one job. Never hangs past the job's wall-clock guard (plus the time to kill). A worker that died before it
  /// began the job (no stage frame: it was idle, e.g. killed from outside) is replaced and the job retried
  /// once, so a student is never blamed for it. `lastJob`: the worker's stdin is closed once the request is
  /// sent, and the worker is ended after it answers.
  WorkerRun run(const WorkerRequest& request, bool lastJob = false);
  /// run() under Mesa's defaults whatever the settings (the picture job of a shader whose grading needed them).
  WorkerRun runUnderMesaDefaults(const WorkerRequest& request, bool lastJob = false);

  /// Ends the worker: closes its stdin, waits a moment for it to exit, then kills it.
  void stop();

  /// The current worker's process id, or -1 when none runs.
  pid_t pid() const { return pid_; }
  /// Processes started so far (the first one, every replacement, and the Mesa-defaults worker's).
  std::size_t starts() const { return starts_ + (fallback_ ? fallback_->starts() : 0); }
  /// Jobs the current process has served; it is replaced after `recycleAfterJobs` of them.
  std::size_t recycleAfterJobs = 500;

 private:
  bool start(std::string& detail);
  WorkerRun runRetryingIdle(const WorkerRequest& request, bool lastJob);
  WorkerRun runOnce(const WorkerRequest& request, bool lastJob);
  void killAndReap(int& status);

  std::string executable_;
  WorkerLimits limits_;
  std::size_t vertexCount_;
  /// Under Fast: the worker under Mesa's defaults that runs what the fast settings may not, started on first need.
  std::unique_ptr<WorkerProcess> fallback_;
  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1, stderr_ = -1;
  std::size_t starts_ = 0;
  std::size_t jobs_ = 0;  ///< served by the current process
};

/// Whether a worker that died by `signal` (the grader having sent none) raised it itself: a fault of the code it
/// ran (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS, SIGXCPU, SIGXFSZ). Any other signal came
/// from outside: SIGKILL is what the kernel's out-of-memory killer sends, SIGTERM and SIGINT what people and
/// service managers send; the code a shader makes can raise none of them.
bool raisedByItself(int signal);

/// Starts a worker for one job and ends it afterwards (`grader check`, tests).
WorkerRun runWorker(const std::string& workerExecutable, const WorkerRequest& request, const WorkerLimits& limits,
                    std::size_t vertexCount);

}  // namespace grader::sandbox
