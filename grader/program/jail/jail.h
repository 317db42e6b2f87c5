#pragma once
/// The program path's sandbox: one command of untrusted code (a student's build or program) run with
/// bubblewrap (Debian's `bubblewrap`, the namespaces sandbox Flatpak uses), never a home-made jail:
///  - an unprivileged process: a new user namespace, no capabilities; run by root, the grader first drops to
///    a uid of its own for this run, so the process limit counts this run's processes alone;
///  - no network (a new, empty network namespace), its own PID, IPC and UTS namespaces and a new session;
///  - a read-only view of the system folders it needs (/usr, /etc and the merged-/usr links) and nothing else
///    of the host: other students' folders, the grader's input and output are not there at all;
///  - one writable folder, the run's work folder, at /work; a private /tmp; its own /dev and /proc;
///  - limits on each process: address space, CPU time, file size, number of processes (a fork bomb meets
///    the limit), and a wall-clock limit on the whole (every process of the sandbox is killed at the end).

#include <filesystem>
#include <string>
#include <vector>

#include "grader/core/result.h"

namespace grader::program {

struct JailLimits {
  double wallSeconds = 60.0;   ///< the whole command; then every process in the sandbox is killed
  double cpuSeconds = 120.0;   ///< per process (RLIMIT_CPU)
  double memoryMiB = 4096.0;   ///< address space per process (RLIMIT_AS)
  double fileMiB = 512.0;      ///< largest file a process may write (RLIMIT_FSIZE)
  int processes = 256;         ///< processes and threads of the sandbox (RLIMIT_NPROC in its user namespace)
};

struct JailCommand {
  std::filesystem::path workFolder;     ///< the only writable folder, seen inside as /work
  std::string insideCwd = "/work";      ///< the working directory, inside
  std::vector<std::string> argv;        ///< the command, inside (argv[0] a path inside)
  std::vector<std::string> environment; ///< NAME=VALUE; nothing else of the grader's environment passes
  JailLimits limits;
  std::size_t outputLimitBytes = 256 * 1024;  ///< stdout and stderr together, kept from the start
};

enum class JailExit {
  Exited,     ///< the command ended by itself (see code)
  Signalled,  ///< it was killed by a signal (a crash, or its CPU limit)
  TimedOut,   ///< the wall-clock limit: every process of the sandbox was killed
};

struct JailRun {
  JailExit exit = JailExit::Exited;
  int code = 0;    ///< exit code (Exited)
  int signal = 0;  ///< the signal (Signalled)
  double seconds = 0.0;
  std::string output;  ///< stdout and stderr, interleaved, at most outputLimitBytes
  bool outputCut = false;
};

/// The sandbox tool, found and tried once.
struct Jail {
  std::string bwrap;  ///< path of the bwrap executable
  bool dropToOwnUid = false;  ///< running as root: each run drops to a uid of its own
};

/// Finds bubblewrap ($GRADER_BWRAP, else bwrap on PATH) and tries it with every namespace this sandbox
/// uses. Fails with the reason and what to do when it is missing or cannot make its namespaces here.
Result<Jail> findJail();

/// Runs `command` in the sandbox. The work folder is made the run's uid's (when dropping from root).
/// Fails only when the grader cannot start it (a fork failure, a missing work folder).
Result<JailRun> runInJail(const Jail& jail, const JailCommand& command);

/// "killed by SIGSEGV (Segmentation fault)", "exit code 2", "timed out after 60 s".
std::string describeJailExit(const JailRun& run, double wallSeconds);

}  // namespace grader::program
