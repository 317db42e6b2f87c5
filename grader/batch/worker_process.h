#pragma once
/// Running one job in a worker process under a wall-clock and a memory limit. The parent never makes a
/// GL call and never parses GLSL: all of that happens in the worker executable (grader-worker).

#include <string>

#include "grader/batch/protocol.h"

namespace grader::batch {

struct WorkerLimits {
  double timeoutSeconds = 20.0;  ///< wall clock, from start to exit
  double memoryMiB = 2048.0;     ///< RLIMIT_AS of the worker (not applied in AddressSanitizer builds)
};

enum class WorkerExit {
  Finished,       ///< exited 0 with a complete response
  TimedOut,       ///< killed after timeoutSeconds
  Crashed,        ///< died by a signal or exited non-zero (e.g. a stack overflow in the GL compiler)
  FailedToStart,  ///< the worker executable could not be started
  BadResponse,    ///< exited 0 but its response was incomplete or malformed
};
const char* workerExitName(WorkerExit exit);

struct WorkerRun {
  WorkerExit exit = WorkerExit::FailedToStart;
  std::optional<WorkerResult> result;  ///< when Finished
  std::string lastStage;               ///< the step the worker was in when it stopped ("validate", "run", ...)
  int signal = 0;                      ///< the signal that ended it, when Crashed by a signal
  int exitCode = 0;
  std::string detail;       ///< what went wrong, for FailedToStart / BadResponse / Crashed
  double seconds = 0.0;     ///< wall clock of the whole run
};

/// Starts `workerExecutable`, sends it `request`, collects its response and reaps it. Never hangs past
/// limits.timeoutSeconds (plus the time to kill), never throws.
WorkerRun runWorker(const std::string& workerExecutable, const WorkerRequest& request, const WorkerLimits& limits,
                    std::size_t vertexCount);

}  // namespace grader::batch
