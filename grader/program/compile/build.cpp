#include "grader/program/compile/build.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace grader::program {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxBuildErrors = 20;

constexpr const char* kGraderFolderInside = "/work/grader/";
constexpr const char* kGraderSourceHint =
    "this is the grader's own source, built into your program to run it: an error here is a problem of the grader";

std::string displayPath(const std::string& path, const BuildTree& tree, std::string& hint) {
  if (path.rfind(kGraderFolderInside, 0) == 0) {
    hint = kGraderSourceHint;
    return path;
  }
  std::string shown = path;
  for (const auto& [prefix, replacement] : tree.displayPrefixes) {
    if (shown.rfind(prefix, 0) == 0) {
      shown = replacement + shown.substr(prefix.size());
      break;
    }
  }
  const std::string inProject = fs::path(shown).lexically_normal().generic_string();
  for (const std::string& course : tree.courseFiles) {
    if (inProject.find(course + "/") != std::string::npos || fs::path(inProject).filename() == course)
      hint = "this is a course file the grader supplies from the rubric's skeleton (your copy is not used): "
             "the error comes from how your code uses it";
  }
  if (shown.rfind("/usr/", 0) == 0) hint = "this is in a library header: look at the line of your code that uses it";
  return shown;
}

/// A shell word in single quotes.
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool inGraderSource(const Diagnostic& diagnostic) { return diagnostic.where.file.rfind(kGraderFolderInside, 0) == 0; }

Diagnostics parseBuildLog(const std::string& log, const BuildTree& tree) {
  Diagnostics out;
  std::set<std::string> seen;
  std::istringstream lines(log);
  std::string line;
  const std::regex gcc(R"(^(.+?):(\d+):(?:(\d+):)?\s*(fatal error|error|warning):\s*(.*)$)");
  const std::regex linker(R"(^(?:.*?:\s*)?(?:\(\.text.*\):\s*)?(undefined reference to .*)$)");
  const std::regex ld(R"(^/usr/bin/ld:\s*(.*)$)");
  const std::regex make(R"(^make(?:\[\d+\])?: \*\*\* (No rule to make target .*)$)");
  const std::regex qmake(R"(^(?:Project ERROR|WARNING: Failure to find|ERROR):?\s*(.*)$)");
  std::size_t errors = 0;
  while (std::getline(lines, line) && errors < kMaxBuildErrors) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    Diagnostic d;
    if (std::regex_match(line, m, gcc)) {
      const std::string kind = m[4].str();
      if (kind == "warning") continue;  // the build's warnings are not the grader's business
      d.severity = Severity::Error;
      d.where.file = displayPath(m[1].str(), tree, d.hint);
      d.where.line = std::stoi(m[2].str());
      d.where.column = m[3].matched ? std::stoi(m[3].str()) : 0;
      d.message = m[5].str();
    } else if (std::regex_match(line, m, linker)) {
      d.message = "the link fails: " + m[1].str();
      d.hint = "a function declared (in MyGLWidget.h, say) but never defined, or a source missing from the .pro's SOURCES";
    } else if (std::regex_match(line, m, ld)) {
      if (m[1].str().find("undefined reference") != std::string::npos || m[1].str().find("collect2") != std::string::npos) continue;
      d.message = "the link fails: " + m[1].str();
    } else if (std::regex_match(line, m, make)) {
      d.message = m[1].str();
      d.hint = "the .pro names a file that is not in the submission";
    } else if (std::regex_match(line, m, qmake)) {
      d.message = "qmake: " + m[1].str();
    } else {
      continue;
    }
    const std::string key = d.where.file + ":" + std::to_string(d.where.line) + ":" + d.message;
    if (!seen.insert(key).second) continue;
    out.push_back(std::move(d));
    ++errors;
  }
  return out;
}

Result<BuildOutcome> buildProject(const Jail& jail, const BuildTree& tree, const BuildOptions& options) {
  JailCommand command;
  command.workFolder = tree.root;
  command.insideCwd = tree.insideProjectDir;
  // -O0: the build is graded, not timed; the course's Qt flags otherwise.
  // The grader's sources go in after the .pro is read (-after), so a "SOURCES = ..." there keeps them.
  std::string after = " -after 'QT+=widgets'";
  for (const std::string& source : tree.graderSources) after += " " + quoted("SOURCES+=" + source);
  const std::string script = "qmake -o Makefile 'CONFIG+=release' 'CONFIG-=debug_and_release' 'QMAKE_CXXFLAGS_RELEASE=-O0' " +
                             quoted(tree.proFileName) + after + " && make -j" + std::to_string(std::max(1, options.jobs));
  command.argv = {"/bin/sh", "-c", script};
  command.environment = {"PATH=/usr/local/bin:/usr/bin:/bin", "HOME=/tmp", "LANG=C.UTF-8", "LC_ALL=C.UTF-8"};
  command.limits.wallSeconds = options.timeoutSeconds;
  command.limits.cpuSeconds = options.timeoutSeconds;
  command.limits.memoryMiB = options.memoryMiB;
  command.limits.processes = 128;
  Result<JailRun> run = runInJail(jail, command);
  if (!run) return run.failure();
  BuildOutcome outcome;
  outcome.seconds = run->seconds;
  outcome.log = run->output;
  std::error_code ec;
  std::string target = fs::path(tree.proFileName).stem().string();
  {
    // TARGET = name in the .pro renames the executable.
    std::ifstream pro(tree.projectDir / tree.proFileName);
    std::string line;
    const std::regex targetLine(R"(^\s*TARGET\s*=\s*([A-Za-z0-9_.-]+)\s*$)");
    std::smatch m;
    while (std::getline(pro, line))
      if (std::regex_match(line, m, targetLine)) target = m[1].str();
  }
  if (run->exit == JailExit::TimedOut) {
    outcome.status = BuildStatus::TimedOut;
    outcome.diagnostics = parseBuildLog(run->output, tree);
    return outcome;
  }
  outcome.diagnostics = parseBuildLog(run->output, tree);
  if (run->exit == JailExit::Exited && run->code == 0 && fs::is_regular_file(tree.projectDir / target, ec)) {
    outcome.status = BuildStatus::Built;
    outcome.executable = tree.insideProjectDir + "/" + target;
    outcome.diagnostics.clear();
    return outcome;
  }
  outcome.status = BuildStatus::Failed;
  if (!outcome.diagnostics.empty() && std::all_of(outcome.diagnostics.begin(), outcome.diagnostics.end(),
                                                  [](const Diagnostic& d) { return inGraderSource(d); }))
    outcome.status = BuildStatus::GraderFailed;
  if (outcome.diagnostics.empty()) {
    std::string tail = run->output.size() > 600 ? run->output.substr(run->output.size() - 600) : run->output;
    outcome.diagnostics.push_back({Severity::Error, {tree.proFileName, 0, 0},
                                   "the project does not build (" + describeJailExit(*run, options.timeoutSeconds) + "): " + tail,
                                   ""});
  }
  return outcome;
}

}  // namespace grader::program
