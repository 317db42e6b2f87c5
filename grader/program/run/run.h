#pragma once
/// The program path's run stage: the built program in the sandbox on its own X server (Xvfb, Mesa
/// llvmpipe through GLX), with the GL spy preloaded and the harness main following a script of key presses
/// and frame grabs. Xvfb runs inside the same sandbox: the program reaches no display of the host.

#include <filesystem>
#include <string>
#include <vector>

#include "grader/program/jail/jail.h"
#include "grader/program/project/project.h"

namespace grader::program {

/// One step of the harness's script.
struct ScriptStep {
  enum class Kind { Grab, Key } kind = Kind::Grab;
  std::string argument;  ///< the grab's name, or the key
};

/// "grab:initial;key:K;..." as the harness main reads it.
std::string scriptText(const std::vector<ScriptStep>& steps);

struct RunOptions {
  double timeoutSeconds = 60.0;
  double memoryMiB = 4096.0;
  std::vector<ScriptStep> script;
};

struct RunOutcome {
  JailRun process;                      ///< how the sandbox ended
  std::filesystem::path eventsFile;     ///< the harness's events (out/events.jsonl)
  std::filesystem::path spyLog;         ///< the GL spy's log (out/spy.jsonl)
  std::filesystem::path framesFolder;   ///< out/: NAME.png for each grab
};

/// Runs the program built at `executable` (a path inside the sandbox) with its working directory the
/// project's folder (where the program finds models/ and shaders/). Fails only when the sandbox cannot start.
Result<RunOutcome> runProgram(const Jail& jail, const BuildTree& tree, const std::string& executable, const RunOptions& options);

}  // namespace grader::program
