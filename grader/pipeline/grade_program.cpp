#include "grader/pipeline/grade_program.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <mutex>
#include <sstream>

#include "grader/intake/submission_hash.h"
#include "grader/program/compile/build.h"
#include "grader/program/jail/jail.h"
#include "grader/program/judge/judge.h"
#include "grader/program/observe/observation.h"
#include "grader/program/project/project.h"
#include "grader/program/run/run.h"

namespace grader::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxShaderFiles = 64;
constexpr std::uintmax_t kMaxShaderFileBytes = 1u << 20;

std::string readFile(const fs::path& file, std::uintmax_t limit) {
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(limit), '\0');
  in.read(text.data(), static_cast<std::streamsize>(limit));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::string executableFolder() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

/// The folders of the grader's PATH that the sandbox sees too (it shows the host's /usr and the merged-/usr
/// links, nothing else): a tool found elsewhere could not run inside.
std::vector<std::string> sandboxVisiblePath() {
  std::vector<std::string> out;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (dir.rfind("/usr/", 0) == 0 || dir == "/bin" || dir == "/sbin") out.push_back(dir);
  return out;
}

bool onPath(const std::vector<std::string>& dirs, const char* tool) {
  for (const std::string& dir : dirs)
    if (access((dir + "/" + tool).c_str(), X_OK) == 0) return true;
  return false;
}

/// The first line a command prints, "" when it fails (run once per process, by the parent).
std::string firstLineOf(const std::string& command) {
  std::FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return "";
  char line[256] = {0};
  const bool read = std::fgets(line, sizeof line, pipe) != nullptr;
  pclose(pipe);
  std::string out = read ? line : "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

ProgramTools findTools() {
  ProgramTools tools;
  const char* spy = std::getenv("GRADER_GL_SPY");
  tools.spyLibrary = spy != nullptr && *spy != '\0' ? spy : executableFolder() + "/gl_spy.so";
  const std::vector<std::string> dirs = sandboxVisiblePath();
  std::vector<std::string> missing;
  if (!onPath(dirs, "qmake") || (!fs::exists("/usr/include/x86_64-linux-gnu/qt5/QtWidgets") && !fs::exists("/usr/include/qt5/QtWidgets")))
    missing.emplace_back("Qt 5 (qmake and its headers: qtbase5-dev)");
  if (!fs::exists("/usr/lib/x86_64-linux-gnu/libQt5OpenGL.so") && !fs::exists("/usr/lib/libQt5OpenGL.so"))
    missing.emplace_back("Qt 5 OpenGL (libqt5opengl5-dev)");
  if (!onPath(dirs, "Xvfb")) missing.emplace_back("Xvfb (xvfb)");
  if (!onPath(dirs, "make") || !onPath(dirs, "g++")) missing.emplace_back("make and g++ (build-essential)");
  if (!fs::exists(tools.spyLibrary)) missing.push_back("the grader's GL spy (" + tools.spyLibrary + ")");
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    const char* path = std::getenv("PATH");
    tools.problem = "this machine lacks what the program criteria need: " + list + " (looked for on PATH=" +
                    (path != nullptr ? path : "") + "; scripts/install-deps.sh installs them)";
    return tools;
  }
  Result<program::Jail> jail = program::findJail();
  if (!jail) {
    tools.problem = jail.diagnostics().front().message;
    return tools;
  }
  tools.versions = "Qt " + firstLineOf("qmake -query QT_VERSION") + ", " + firstLineOf("g++ -dumpfullversion") + ", " +
                   firstLineOf(jail->bwrap + " --version");
  return tools;
}

/// The files a Qt resource file (.qrc) lists, as paths on disk (relative to the .qrc's folder, as rcc reads
/// them); those outside the submission are left out.
std::vector<fs::path> qrcFiles(const fs::path& qrc, const fs::path& submission) {
  static const std::regex entry(R"(<file(?:\s+[^>]*)?>\s*([^<]+?)\s*</file>)");
  const std::string text = readFile(qrc, kMaxShaderFileBytes);
  std::vector<fs::path> out;
  const fs::path root = fs::weakly_canonical(submission);
  for (std::sregex_iterator it(text.begin(), text.end(), entry), end; it != end; ++it) {
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(qrc.parent_path() / (*it)[1].str(), ec);
    if (ec) continue;
    const std::string relative = file.lexically_relative(root).generic_string();
    if (relative.empty() || relative.rfind("..", 0) == 0) continue;
    out.push_back(file);
  }
  return out;
}

/// Every shader-like file of the submission, for knowing which one the program loaded: the files with a
/// shader's extension, and every file a .qrc lists (a resource is loaded by its name, whatever its extension).
std::vector<std::pair<fs::path, std::string>> shaderFiles(const fs::path& submission) {
  std::vector<fs::path> candidates;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(submission, fs::directory_options::none, ec), end; it != end; it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file() || it->is_symlink()) continue;
    const std::string ext = it->path().extension().string();
    if (ext == ".qrc") {
      for (const fs::path& listed : qrcFiles(it->path(), submission)) candidates.push_back(listed);
    } else if (ext == ".vert" || ext == ".frag" || ext == ".glsl" || ext == ".vs" || ext == ".fs" || ext == ".vsh" || ext == ".fsh") {
      candidates.push_back(fs::weakly_canonical(it->path(), ec));
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<std::pair<fs::path, std::string>> out;
  const fs::path root = fs::weakly_canonical(submission, ec);
  for (const fs::path& file : candidates) {
    if (out.size() >= kMaxShaderFiles) break;
    const fs::file_status status = fs::symlink_status(file, ec);
    if (ec || !fs::is_regular_file(status) || fs::file_size(file, ec) > kMaxShaderFileBytes) continue;
    // As the submission names it (the loaded file's path is reported relative to the submission).
    out.emplace_back(submission / file.lexically_relative(root), readFile(file, kMaxShaderFileBytes));
  }
  return out;
}

std::vector<glm::dvec3> skeletonModelVertices(const fs::path& skeleton) {
  std::vector<glm::dvec3> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(skeleton, ec), end; it != end; it.increment(ec)) {
    if (ec || it->path().extension() != ".obj" || !it->is_regular_file()) continue;
    std::istringstream in(readFile(it->path(), 64u << 20));
    std::string line;
    while (std::getline(in, line) && out.size() < 2000000) {
      if (line.rfind("v ", 0) != 0) continue;
      std::istringstream v(line.substr(2));
      glm::dvec3 p;
      if (v >> p.x >> p.y >> p.z) out.push_back(p);
    }
  }
  return out;
}

/// A temporary work folder, removed with its object.
struct WorkFolder {
  fs::path path;
  WorkFolder() {
    std::error_code ec;
    const fs::path base = fs::temp_directory_path(ec);
    std::string pattern = ((ec ? fs::path("/tmp") : base) / "grader-program-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path = pattern;
  }
  ~WorkFolder() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
  WorkFolder(const WorkFolder&) = delete;
  WorkFolder& operator=(const WorkFolder&) = delete;
};

/// "the program does not build: 3 errors, the first at MyGLWidget.cpp:42".
std::string buildErrorSummary(const Diagnostics& diagnostics) {
  std::size_t errors = 0;
  std::string first;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Severity::Error) continue;
    if (errors++ == 0 && !d.where.file.empty())
      first = d.where.file + (d.where.line > 0 ? ":" + std::to_string(d.where.line) : std::string());
  }
  std::string out = "the program does not build: " + std::to_string(errors) + (errors == 1 ? " error" : " errors");
  if (!first.empty()) out += std::string(errors == 1 ? ", at " : ", the first at ") + first;
  return out;
}

/// Joins the program criteria to the shader's result and settles the verdict and summary.
void mergeProgram(SubmissionResult& result, std::vector<score::CriterionResult> criteria, const rubric::ProgramSpec& spec,
                  std::optional<Verdict> notGraded, const std::string& reason) {
  for (score::CriterionResult& c : criteria) {
    result.score.points += c.points;
    result.score.criteria.push_back(std::move(c));
  }
  result.score.maxPoints += spec.total;
  std::size_t failed = 0;
  for (const score::CriterionResult& c : result.score.criteria) failed += c.passed ? 0 : 1;
  if (notGraded) {
    if (isGraded(result.verdict)) {
      result.verdict = *notGraded;
      result.summary = reason;
    } else {
      result.summary += "; " + reason;
    }
    return;
  }
  if (result.verdict == Verdict::Passed || result.verdict == Verdict::Failed) {
    result.verdict = failed == 0 ? Verdict::Passed : Verdict::Failed;
    result.summary = failed == 0 ? "every criterion passed"
                                 : std::to_string(failed) + " of " + std::to_string(result.score.criteria.size()) + " criteria failed";
  }
  if (!reason.empty()) result.summary += "; " + reason;
}

/// The shader graded as the program loaded it: its file when it is one of the submission's, else the globs'.
SubmissionResult gradeShader(const GradingSetup& setup, const fs::path& submission, const fs::path& loadedFile,
                             sandbox::WorkerProcess& worker, int attempt) {
  SubmissionResult result = gradeSubmission(setup, loadedFile.empty() ? submission : loadedFile, worker, attempt);
  if (!loadedFile.empty()) {
    result.submission = submission.string();
    result.shaderPath = loadedFile.lexically_relative(submission).generic_string();
  }
  return result;
}

bool diagnosedLightNotInEyeSpace(const SubmissionResult& result) {
  if (!result.diagnosis || result.diagnosis->colour.matches.empty()) return false;
  for (model::FaultId f : result.diagnosis->colour.matches.front().faults.list())
    if (f == model::FaultId::LightNotInEyeSpace) return true;
  return false;
}

}  // namespace

const ProgramTools& programTools() {
  static const ProgramTools tools = findTools();
  return tools;
}

std::string programJournalStamp(const GradingSetup& setup) {
  if (!setup.rubric.program) return "";
  const ProgramTools& tools = programTools();
  std::ifstream spy(tools.spyLibrary, std::ios::binary);
  const std::string spyBytes((std::istreambuf_iterator<char>(spy)), {});
  return "\n[program] skeleton " + intake::hashSubmissionFolder(setup.rubric.program->skeleton) + " harness " +
         intake::hashBytes(program::harnessSource()) + " spy " + intake::hashBytes(spyBytes) + " tools " +
         (tools.problem.empty() ? "ok (" + tools.versions + ")" : "missing");
}

SubmissionResult gradeLab(const GradingSetup& setup, const fs::path& submission) {
  sandbox::WorkerProcess worker(setup.workerExecutable, workerLimits(setup), setup.scene.vertexCount());
  SubmissionResult result = gradeLab(setup, submission, worker);
  if (result.attempts == 1 && result.outsideFault) {
    const double firstSeconds = result.seconds;
    result = gradeLab(setup, submission, worker, 2);
    result.seconds += firstSeconds;
  }
  worker.stop();
  return result;
}

SubmissionResult gradeLab(const GradingSetup& setup, const fs::path& submission, sandbox::WorkerProcess& worker, int attempt) {
  if (!setup.rubric.program) return gradeSubmission(setup, submission, worker, attempt);
  const rubric::ProgramSpec& spec = *setup.rubric.program;
  program::ProgramOutcome outcome;
  const auto finish = [&](SubmissionResult result, std::vector<score::CriterionResult> criteria, std::optional<Verdict> notGraded,
                          const std::string& reason) {
    if (!outcome.reason.empty() && outcome.status != "graded")
      result.diagnostics.push_back({notGraded ? Severity::Error : Severity::Error, {}, "program: " + outcome.reason, ""});
    mergeProgram(result, std::move(criteria), spec, notGraded, reason);
    result.program = std::move(outcome);
    return result;
  };
  // The grader or the machine failed the program (a work folder, the sandbox): the shader is graded, the
  // grade left empty, and the submission graded again (deservesRetry).
  const auto graderFailed = [&](const std::string& reason, bool built) {
    outcome.status = "not-run";
    outcome.reason = "the program criteria could not run: " + reason;
    SubmissionResult result = finish(gradeSubmission(setup, submission, worker, attempt),
                                     program::programNotRun(spec, outcome.reason, built), Verdict::InternalError, outcome.reason);
    if (!result.outsideFault)
      result.outsideFault = OutsideFault{FaultOrigin::Machine,
                                         "the program criteria of " + submission.string() + " could not run: " + reason +
                                             "; run again (with --resume for a class): it is graded again",
                                         "the grader could not run your program: this is not a problem of your work, "
                                         "and it will be graded again"};
    return result;
  };
  const std::string retried = attempt > 1 ? " (it was run twice, the second time alone)" : "";

  const ProgramTools& tools = programTools();
  if (!tools.problem.empty()) {
    outcome.status = "not-run";
    outcome.reason = "the program criteria could not run: " + tools.problem;
    SubmissionResult result = finish(gradeSubmission(setup, submission, worker, attempt),
                                     program::programNotRun(spec, outcome.reason, false), Verdict::InternalError,
                                     outcome.reason);
    if (!result.outsideFault)
      result.outsideFault = OutsideFault{FaultOrigin::Machine,
                                         outcome.reason + ": install them on the grading machine, then run again",
                                         "the grader could not build your program on its machine: this is not a "
                                         "problem of your work, and it will be graded again"};
    return result;
  }
  Result<program::StudentProject> project = program::findStudentProject(submission, spec.skeleton);
  if (!project) {
    outcome.status = "no-project";
    outcome.reason = project.diagnostics().front().message;
    SubmissionResult result = gradeSubmission(setup, submission, worker, attempt);
    result.diagnostics.insert(result.diagnostics.end(), project.diagnostics().begin(), project.diagnostics().end());
    outcome.reason.clear();
    return finish(std::move(result), program::programNotRun(spec, project.diagnostics().front().message, false), std::nullopt,
                  "the program was not built");
  }
  const WorkFolder work;
  if (work.path.empty()) return graderFailed("the grader could not make a work folder for the program", false);
  Result<program::BuildTree> tree =
      program::layOutBuildTree(*project, spec.skeleton, program::harnessSource(), tools.spyLibrary, work.path);
  Result<program::Jail> jail = program::findJail();
  if (!tree || !jail) return graderFailed((!tree ? tree.diagnostics() : jail.diagnostics()).front().message, false);
  Result<program::BuildOutcome> built = program::buildProject(*jail, *tree, {spec.buildTimeoutSeconds, spec.memoryMiB, 2});
  if (!built) return graderFailed(built.diagnostics().front().message, false);
  outcome.buildSeconds = built->seconds;
  if (built->status == program::BuildStatus::GraderFailed) {
    SubmissionResult result = finish(gradeSubmission(setup, submission, worker, attempt),
                                     program::programNotRun(spec, "not run: the grader's harness did not build with the project", false),
                                     Verdict::InternalError,
                                     "the grader's own sources did not build with the project (a problem of the grader, not of "
                                     "the student's work): " + formatDiagnostic(built->diagnostics.front()));
    result.diagnostics.insert(result.diagnostics.end(), built->diagnostics.begin(), built->diagnostics.end());
    if (!result.outsideFault)
      result.outsideFault = OutsideFault{FaultOrigin::Grader,
                                         "the grader's harness did not build with the program of " + submission.string() +
                                             ": " + formatDiagnostic(built->diagnostics.front()) +
                                             " (report it to the grader's maintainers with this project)",
                                         "the grader's own code did not build with your program: this is not a problem "
                                         "of your work"};
    return result;
  }
  if (built->status != program::BuildStatus::Built) {
    SubmissionResult result = gradeSubmission(setup, submission, worker, attempt);
    result.diagnostics.insert(result.diagnostics.end(), project->notes.begin(), project->notes.end());
    result.diagnostics.insert(result.diagnostics.end(), built->diagnostics.begin(), built->diagnostics.end());
    if (built->status == program::BuildStatus::TimedOut) {
      outcome.status = "build-timed-out";
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", spec.buildTimeoutSeconds);
      outcome.reason = std::string("your program took longer than ") + seconds + " s to build" + retried;
      return finish(std::move(result), program::programNotRun(spec, outcome.reason, false), Verdict::TimedOut, outcome.reason);
    }
    outcome.status = "build-error";
    const std::string summary = buildErrorSummary(built->diagnostics);
    return finish(std::move(result), program::programNotRun(spec, summary, false), std::nullopt, summary);
  }

  program::RunOptions runOptions;
  runOptions.timeoutSeconds = spec.runTimeoutSeconds;
  runOptions.memoryMiB = spec.memoryMiB;
  for (const auto& [grab, argument] : program::harnessScript(spec))
    runOptions.script.push_back({grab ? program::ScriptStep::Kind::Grab : program::ScriptStep::Kind::Key, argument});
  Result<program::RunOutcome> ran = program::runProgram(*jail, *tree, built->executable, runOptions);
  if (!ran) return graderFailed(ran.diagnostics().front().message, true);
  outcome.runSeconds = ran->process.seconds;
  const program::ProgramObservation observation = program::readObservation(ran->eventsFile, ran->spyLog);
  for (const auto& [name, caption] :
       std::vector<std::pair<std::string, std::string>>{{"initial", "as the program starts"},
                                                        {"after-minus-x", "after " + spec.lightMinusXKey + " (the light towards -X)"},
                                                        {"after-plus-x", "after " + spec.lightPlusXKey + " twice (the light towards +X)"},
                                                        {"after-camera", "after the camera moved"}}) {
    const fs::path png = ran->framesFolder / (name + ".png");
    std::error_code ec;
    if (fs::is_regular_file(png, ec) && fs::file_size(png, ec) < (8u << 20)) outcome.frames.push_back({name, caption, readFile(png, 8u << 20)});
  }

  // The vertex shader the program loaded, when it is a file of the submission.
  program::JudgeContext context{setup.rubric, {}, skeletonModelVertices(spec.skeleton), std::nullopt, program::LightConvention::Unknown};
  const std::vector<std::pair<fs::path, std::string>> files = shaderFiles(submission);
  for (const auto& [path, text] : files) context.studentShaderSources.push_back(text);
  fs::path loadedFile;
  const std::vector<int> programs = program::studentPrograms(observation, context);
  for (const program::LoadedProgram& p : observation.programs) {
    if (std::find(programs.begin(), programs.end(), p.id) == programs.end()) continue;
    for (const auto& [path, text] : files) {
      program::JudgeContext one{setup.rubric, {text}, {}, std::nullopt, program::LightConvention::Unknown};
      program::ProgramObservation single;
      single.programs.push_back(p);
      if (!program::studentPrograms(single, one).empty() && loadedFile.empty()) loadedFile = path;
    }
  }
  outcome.loadedShader = loadedFile.empty() ? "" : loadedFile.lexically_relative(submission).generic_string();

  if (!observation.events.done) {
    SubmissionResult result = gradeShader(setup, submission, loadedFile, worker, attempt);
    const std::string after = observation.events.lastStep.empty() ? "" : " (after " + observation.events.lastStep + ")";
    std::string output = ran->process.output.size() > 2000 ? ran->process.output.substr(ran->process.output.size() - 2000) : ran->process.output;
    if (!output.empty()) result.diagnostics.push_back({Severity::Note, {}, "the program's output: " + output, ""});
    if (observation.events.noGlWidget) {
      outcome.status = "no-gl-widget";
      outcome.reason = observation.events.windows.empty()
                           ? "the program showed no window within 15 s"
                           : "the program showed no window with a QOpenGLWidget in it (it showed " + observation.events.windows.front() +
                                 "): the grader drives the GL widget";
      return finish(std::move(result), program::programNotRun(spec, outcome.reason, true), std::nullopt, outcome.reason);
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", spec.runTimeoutSeconds);
    if (ran->process.exit == program::JailExit::TimedOut || observation.events.noFirstFrame) {
      outcome.status = "timed-out";
      outcome.reason = !observation.events.firstFrame
                           ? std::string("your program showed no frame within ") + (observation.events.noFirstFrame ? "15" : seconds) + " s"
                           : std::string("your program stopped responding") + after + " and was stopped after " + seconds + " s";
      outcome.reason += retried;
      return finish(std::move(result), program::programNotRun(spec, outcome.reason, true), Verdict::TimedOut, outcome.reason);
    }
    outcome.status = "crashed";
    const std::string how = program::describeJailExit(ran->process, spec.runTimeoutSeconds);
    if (ran->process.exit == program::JailExit::Exited)
      outcome.reason = (observation.events.started ? "your program ended before the grader's keys were done" + after
                                                   : std::string("your program ended before it made its QApplication")) +
                       " (" + how + ")";
    else
      outcome.reason = "your program crashed" + after + ": " + how;
    return finish(std::move(result), program::programNotRun(spec, outcome.reason, true), Verdict::Crashed, outcome.reason);
  }

  // The shader, graded as the program gives it its light.
  SubmissionResult result = gradeShader(setup, submission, loadedFile, worker, attempt);
  result.diagnostics.insert(result.diagnostics.begin(), project->notes.begin(), project->notes.end());
  if (result.reference && result.reference->constants.position) context.shaderLightConstant = result.reference->constants.position;
  if (isGraded(result.verdict) && result.diagnosis)
    context.shaderSaysEye = diagnosedLightNotInEyeSpace(result) ? program::LightConvention::Eye : program::LightConvention::World;
  const program::LightConvention convention = program::lightConvention(observation, context);
  if (convention == program::LightConvention::Eye && setup.rubric.lightSpace == LightSpace::World) {
    // The program gives the shader its light in eye space: the shader is graded for an eye-space light.
    rubric::Rubric eye = setup.rubric;
    eye.lightSpace = LightSpace::Eye;
    const GradingSetup eyeSetup = makeGradingSetup(std::move(eye), setup.workerExecutable);
    result = gradeShader(eyeSetup, submission, loadedFile, worker, attempt);
    result.diagnostics.insert(result.diagnostics.begin(), project->notes.begin(), project->notes.end());
    result.diagnostics.push_back({Severity::Note, {result.shaderPath, 0, 0},
                                  "your program gives the shader the light in eye space (SCO): the shader was graded for a light "
                                  "in eye space",
                                  ""});
  }
  if (convention == program::LightConvention::Eye && setup.rubric.lightSpace == LightSpace::World) {
    // A light given in eye space has no scene light for the shader to keep: whether the light stays in the
    // scene is the program's to show (light-follows-scene), not the shader's.
    for (score::CriterionResult& c : result.score.criteria) {
      if (c.check != rubric::CriterionCheck::CameraInvariance || c.passed) continue;
      result.score.points += c.maxPoints - c.points;
      c.points = c.maxPoints;
      c.passed = true;
      c.scenariosChecked = 0;
      c.worst.reset();
      c.explanation = "your program gives the shader the light in eye space: whether the light stays in the scene is "
                      "judged on the program (its light-follows-scene criterion), not on the shader";
    }
    if (result.verdict == Verdict::Failed && result.score.passedAll()) result.verdict = Verdict::Passed;
  }
  Diagnostics notes;
  std::vector<score::CriterionResult> criteria = program::judgeProgram(observation, context, convention, notes);
  result.diagnostics.insert(result.diagnostics.end(), notes.begin(), notes.end());
  if (!outcome.loadedShader.empty() && outcome.loadedShader != result.shaderPath) {
    result.diagnostics.push_back({Severity::Note, {outcome.loadedShader, 0, 0}, "this is the vertex shader your program loads", ""});
  }
  return finish(std::move(result), std::move(criteria), std::nullopt, "");
}

}  // namespace grader::pipeline
