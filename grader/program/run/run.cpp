#include "grader/program/run/run.h"

namespace grader::program {

std::string scriptText(const std::vector<ScriptStep>& steps) {
  std::string out;
  for (const ScriptStep& step : steps)
    out += (out.empty() ? "" : ";") + std::string(step.kind == ScriptStep::Kind::Grab ? "grab:" : "key:") + step.argument;
  return out;
}

Result<RunOutcome> runProgram(const Jail& jail, const BuildTree& tree, const std::string& executable, const RunOptions& options) {
  // Xvfb first, then the program once its socket is there; Xvfb is stopped with the program's status kept.
  const std::string script =
      "mkdir -p /tmp/xdg && chmod 700 /tmp/xdg; "
      "Xvfb :7 -screen 0 800x600x24 -nolisten tcp -nolisten local >/work/out/xvfb.log 2>&1 & xvfb=$!; "
      "i=0; while [ ! -S /tmp/.X11-unix/X7 ] && [ $i -lt 400 ]; do sleep 0.025; i=$((i+1)); done; "
      "[ -S /tmp/.X11-unix/X7 ] || { echo 'grader: Xvfb did not start' >&2; cat /work/out/xvfb.log >&2; exit 90; }; "
      "DISPLAY=:7 LD_PRELOAD=/work/grader/gl_spy.so \"$0\"; status=$?; kill $xvfb 2>/dev/null; exit $status";
  JailCommand command;
  command.workFolder = tree.root;
  command.insideCwd = tree.insideProjectDir;
  command.argv = {"/bin/sh", "-c", script, executable};
  command.environment = {"PATH=/usr/local/bin:/usr/bin:/bin",
                         "HOME=/tmp",
                         "XDG_RUNTIME_DIR=/tmp/xdg",
                         "LANG=C.UTF-8",
                         "QT_QPA_PLATFORM=xcb",
                         "QT_XCB_GL_INTEGRATION=xcb_glx",
                         "LIBGL_ALWAYS_SOFTWARE=1",
                         "GALLIVM_PERF=nopt",
                         "LP_NUM_THREADS=1",
                         "MESA_SHADER_CACHE_DISABLE=true",
                         "GRADER_SPY_LOG=/work/out/spy.jsonl",
                         "GRADER_HARNESS_OUT=/work/out",
                         "GRADER_HARNESS_SCRIPT=" + scriptText(options.script)};
  command.limits.wallSeconds = options.timeoutSeconds;
  command.limits.cpuSeconds = options.timeoutSeconds;
  command.limits.memoryMiB = options.memoryMiB;
  command.limits.processes = 256;
  command.limits.fileMiB = 256;
  Result<JailRun> run = runInJail(jail, command);
  if (!run) return run.failure();
  RunOutcome outcome;
  outcome.process = *run;
  outcome.eventsFile = tree.root / "out" / "events.jsonl";
  outcome.spyLog = tree.root / "out" / "spy.jsonl";
  outcome.framesFolder = tree.root / "out";
  return outcome;
}

}  // namespace grader::program
