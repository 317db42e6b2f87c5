#include "grader/pipeline/grade_submission.h"

#include "grader/pipeline/shared_jobs.h"
#include "grader/pipeline/pictures.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <tuple>

#include <fmt/format.h>
#include <unistd.h>

#include "grader/compare/compare.h"
#include "grader/diagnose/source_pointers.h"
#include "grader/locate/locate.h"
#include "grader/model/lighting_model.h"
#include "grader/scene/fragment_samples.h"
#include "grader/scene/scenarios.h"

namespace grader::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

/// What a student reads when the worker never finished: which step it was in.
std::string stageText(const std::string& stage) {
  if (stage == "validate") return "while glslang checked it";
  if (stage == "gl-compile") return "while the GL compiled it";
  if (stage == "gl-draw") return "while the GL ran it";
  if (stage == "gl-context") return "while the GL started";
  if (stage.empty()) return "before the worker started";
  return "during '" + stage + "'";
}

/// Who crashed, named by the step the worker was in.
std::string crasherText(const std::string& stage) {
  if (stage == "validate") return "glslang (the shader checker)";
  if (stage == "gl-compile") return "the GL compiler";
  if (stage.rfind("gl-", 0) == 0) return "the GL";
  return "the grader's worker";
}

std::string firstError(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Severity::Error) return d.message;
  return "the worker gave no reason";
}

/// "the shader does not compile: 3 errors, the first at line 61"; on the fragment path the file is named
/// ("the shaders do not compile: 1 error, at line 41 of shaders/basicLlumShader.frag").
std::string compileErrorSummary(const Diagnostics& diagnostics, const std::string& fragmentPath) {
  std::size_t errors = 0;
  int firstLine = 0;
  std::string firstFile;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Severity::Error) continue;
    if (errors++ == 0) firstLine = d.where.line, firstFile = d.where.file;
  }
  std::string summary = std::string(fragmentPath.empty() ? "the shader does not compile: " : "the shaders do not compile: ") +
                        std::to_string(errors) + (errors == 1 ? " error" : " errors");
  if (firstLine > 0) summary += std::string(errors == 1 ? ", at line " : ", the first at line ") + std::to_string(firstLine);
  if (!fragmentPath.empty() && !firstFile.empty()) summary += (firstLine > 0 ? " of " : ", in ") + firstFile;
  return summary;
}

void finishNotRun(SubmissionResult& result, const rubric::Rubric& rubric, Verdict verdict, std::string summary,
                  score::Reached reached = score::Reached::Nothing) {
  result.verdict = verdict;
  result.summary = std::move(summary);
  result.score = score::scoreNotRun(rubric, result.summary, reached);
}

/// Makes `result` not graded for a reason outside the student's work (the error model, grade_submission.h):
/// what the student reads becomes its summary and an error of the report; the instructor's reason is kept in
/// `result.outsideFault`, for the class outputs and the terminal, never for the student.
void markNotGraded(SubmissionResult& result, const rubric::Rubric& rubric, OutsideFault fault) {
  if (result.attempts > 1 && fault.origin != FaultOrigin::Instructor)
    fault.forInstructor += " (it was run twice, the second time alone on an idle worker)";
  result.diagnostics.push_back({Severity::Error, {result.shaderPath, 0, 0}, fault.forStudent, ""});
  finishNotRun(result, rubric, Verdict::InternalError, fault.forStudent);
  result.outsideFault = std::move(fault);
}

/// A worker that died of a signal from outside (run.exit Killed): the machine's doing.
OutsideFault killedFromOutside(const sandbox::WorkerRun& run) {
  const std::string signal = strsignal(run.signal);
  return {FaultOrigin::Machine,
          "the worker grading this submission was ended from outside by " + signal + " (signal " +
              std::to_string(run.signal) + ") " + stageText(run.lastStage) +
              "; the grader sends no such signal. The kernel's out-of-memory killer sends SIGKILL when the machine "
              "runs out of memory (see `dmesg`): grade with fewer --workers or a lower --memory-mib, then run "
              "again with --resume",
          "the grading machine stopped the grader while it ran your shader: this is not a problem of your shader, "
          "and it will be graded again"};
}

/// The worker's own answer that it could not do the job (WorkerStatus::InternalError, DrawFailed): an unreadable
/// shader file is the instructor's permissions, anything else the grader's or the GL's.
OutsideFault workerFailed(const SubmissionResult& result, const std::string& error) {
  for (const auto& [file, shown] : {std::pair{result.shaderFile, result.shaderPath}, {result.fragmentFile, result.fragmentPath}}) {
    if (file.empty() || ::access(file.c_str(), R_OK) == 0 || errno != EACCES) continue;
    return {FaultOrigin::Instructor,
            "cannot read " + file.string() + " (" + std::strerror(EACCES) +
                "): give the grader read access to the submissions (chmod -R a+rX), then run again with --resume",
            "the grader could not read your shader " + shown + ": this is a problem of the grading "
            "machine, not of your work, and it will be graded again"};
  }
  return {FaultOrigin::Grader, "the grader's worker failed on this submission: " + error + "; run again with --resume",
          "the grader failed on your submission (" + error + "): this is a problem of the grader, not of your "
          "shader, and it will be graded again"};
}

}  // namespace

namespace {

/// Where the source shows `fault`. On the fragment path the lighting is the fragment shader's, and the
/// transforms of the vertex, the normal and gl_Position the vertex shader's: each is looked for there first.
/// On the fragment path, whether a fault of the normal or of the lit vertex is in the fragment stage, from what
/// the vertex shader hands on (WorkerResult::varyings): it is when the fragment shader reads the normal (the
/// vertex) in eye space, as it should be. A vertex shader that hands it on in another space says nothing by
/// itself: the fragment shader may bring it to eye space.
bool inFragmentStageByVaryings(model::FaultId fault, const std::vector<VaryingFact>& varyings) {
  const model::MutationPoint point = model::faultInfo(fault).point;
  using M = model::MutationPoint;
  const bool normal = point == M::NormalMatrix || point == M::NormalProduct || point == M::NormalSign;
  const bool vertex = point == M::VertexSpace || point == M::VertexW;
  return std::any_of(varyings.begin(), varyings.end(), [&](const VaryingFact& v) {
    return v.readByFragment && ((normal && v.meaning == VaryingMeaning::EyeNormal) ||
                                (vertex && v.meaning == VaryingMeaning::EyePosition));
  });
}

std::optional<SourceLocation> faultLocation(model::FaultId fault, const sandbox::WorkerResult& worker,
                                            const SubmissionResult& result) {
  // In the fragment shader the normal and the vertex are the varyings that hold them (when the transform feedback
  // found which), not the vertex shader's attributes.
  bind::Binding fragmentBinding = *worker.binding;
  for (const VaryingFact& v : worker.varyings) {
    if (!v.readByFragment) continue;
    const bool normal = v.meaning == VaryingMeaning::EyeNormal || v.meaning == VaryingMeaning::EyeNormalNoInverseTranspose ||
                        v.meaning == VaryingMeaning::WorldNormal || v.meaning == VaryingMeaning::ObjectNormal;
    const bool position = v.meaning == VaryingMeaning::EyePosition || v.meaning == VaryingMeaning::WorldPosition ||
                          v.meaning == VaryingMeaning::ObjectPosition;
    for (bind::RoleBinding& role : fragmentBinding.roles)
      if ((normal && role.role == rubric::Role::Normal) || (position && role.role == rubric::Role::Position)) role.name = v.name;
  }
  const auto in = [&](const SourceFacts& facts, const std::string& file) -> std::optional<SourceLocation> {
    const bind::Binding& names = &facts == &worker.fragmentFacts ? fragmentBinding : *worker.binding;
    if (std::optional<int> line = diagnose::faultLine(fault, facts, names)) return SourceLocation{file, *line, 0};
    return std::nullopt;
  };
  if (result.fragmentPath.empty()) return in(worker.facts, result.shaderPath);
  // The transform feedback of the vertex stage showed the normal (the vertex) handed on right: the fault is where
  // the fragment shader uses it.
  if (inFragmentStageByVaryings(fault, worker.varyings)) return in(worker.fragmentFacts, result.fragmentPath);
  const bool vertexStage = diagnose::faultStage(fault) == diagnose::Stage::Vertex;
  std::optional<SourceLocation> first = vertexStage ? in(worker.facts, result.shaderPath)
                                                    : in(worker.fragmentFacts, result.fragmentPath);
  // A fault between the stages is in the one stage that shows it; the others are looked for in the other file
  // too (the lighting may be in the vertex shader, a transform in the fragment shader).
  if (first || model::faultInfo(fault).family == model::FaultFamily::Stage) return first;
  return vertexStage ? in(worker.fragmentFacts, result.fragmentPath) : in(worker.facts, result.shaderPath);
}

/// On the fragment path, when the colours are wrong: what the vertex shader hands the fragment shader (the
/// vertex and the normal, in which space), so the student knows which stage to look at.
Diagnostics varyingNotes(const std::vector<VaryingFact>& varyings, const std::string& vertexFile) {
  Diagnostics notes;
  std::string right;
  for (const VaryingFact& v : varyings) {
    if (!v.readByFragment || v.meaning == VaryingMeaning::Other) continue;
    if (v.meaning == VaryingMeaning::EyePosition || v.meaning == VaryingMeaning::EyeNormal) {
      right += (right.empty() ? "" : "; ") + v.name + ", " + varyingMeaningWords(v.meaning);
    } else {
      const std::string consequence =
          v.meaning == VaryingMeaning::EyeNormalNoInverseTranspose
              ? ": under a non-uniform scale that is not the normal's direction in eye space (SCO)"
              : ", not in eye space (SCO): unless the fragment shader brings it there, the lighting mixes spaces";
      notes.push_back({Severity::Note, {vertexFile, v.line, 0},
                       "your vertex shader hands the fragment shader " + v.name + " holding " +
                           varyingMeaningWords(v.meaning) + " at every vertex" + consequence,
                       ""});
    }
  }
  if (!right.empty())
    notes.insert(notes.begin(), {Severity::Note, {vertexFile, 0, 0},
                                 "your vertex shader hands the fragment shader, right at every vertex of the scenes "
                                 "tried: " + right,
                                 ""});
  return notes;
}

/// Judges the worker's outputs against `reference`, filling the judgement's fields of `result`.
void judgeWith(const GradingSetup& setup, const sandbox::WorkerResult& worker, const model::ReferenceSettings& reference,
               SubmissionResult& result) {
  result.scenarios.clear();
  result.faultLines.clear();
  std::vector<compare::ScenarioComparison> comparisons;
  std::vector<VertexOutputs> expected;
  expected.reserve(setup.scenarios.size());
  for (std::size_t s = 0; s < setup.scenarios.size(); ++s) {
    expected.push_back(model::evaluateScenario(setup.scene, setup.scenarios[s], reference));
    comparisons.push_back(compare::compareOutputs(worker.outputs[s], expected.back(), setup.rubric.tolerances));
    const compare::ScenarioComparison& c = comparisons.back();
    result.scenarios.push_back({setup.scenarios[s].id, c.colour.maxError, c.colour.rmsError, c.colour.shareWithin,
                                c.position.maxError, c.colour.matches, c.position.matches});
  }
  diagnose::MatchOptions matching;
  matching.reference = &expected;
  result.diagnosis =
      diagnose::matchFaults(setup.scene, setup.scenarios, worker.outputs, reference, setup.rubric.tolerances, matching);
  if (const std::optional<Material>& m = result.diagnosis->constantMaterial) {
    const auto v = [](const glm::dvec3& c) { return fmt::format("({:.2f}, {:.2f}, {:.2f})", c.x, c.y, c.z); };
    result.diagnostics.push_back({Severity::Note, {}, fmt::format("your shader lights every object with the same material, "
                                                                   "as fitted to its colours: ambient {}, diffuse {}, "
                                                                   "specular {}, shininess {:.0f}",
                                                                   v(m->ambient), v(m->diffuse), v(m->specular), m->shininess),
                                  ""});
  }
  for (const diagnose::OutputDiagnosis* output : {&result.diagnosis->colour, &result.diagnosis->position})
    for (const diagnose::FaultMatch& match : output->matches)
      for (const model::FaultId fault : match.faults.list())
        if (std::optional<SourceLocation> at = faultLocation(fault, worker, result)) result.faultLines[fault] = *at;
  for (diagnose::OutputDiagnosis* output : {&result.diagnosis->colour, &result.diagnosis->position})
    diagnose::preferEvidence(*output, [&](model::FaultId f) { return result.faultLines.count(f) > 0; });
  result.checks =
      diagnose::metamorphicChecks(setup.scene, setup.scenarios, worker.outputs, reference, setup.rubric.tolerances);
  result.terms = diagnose::splitTerms(setup.scene, setup.scenarios, worker.outputs, reference, setup.rubric.tolerances);
  if (!result.diagnosis->colour.explained()) {
    std::vector<std::string> mismatching;
    for (const ScenarioSummary& s : result.scenarios)
      if (!s.colourMatches) mismatching.push_back(s.id);
    result.diagnosis->colour.localisation = diagnose::localise(setup.scene, setup.scenarios, worker.outputs, reference,
                                                               result.terms, std::move(mismatching));
  }
  const bool lightFromUniforms = worker.binding->lightFromUniforms();
  result.reference = reference;
  result.score = score::scoreRun(setup.rubric, setup.scene,
                                 {setup.scenarios, worker.outputs, comparisons, &*result.diagnosis, &result.terms,
                                  lightFromUniforms});
}

}  // namespace

void judgeOutputs(const GradingSetup& setup, const sandbox::WorkerResult& worker, SubmissionResult& result) {
  model::ReferenceSettings reference = rubric::referenceSettings(setup.rubric, worker.binding->lightConstants());
  judgeWith(setup, worker, reference, result);
  // The other ways of being right (model::correctVariants): a shader is graded against the one that explains it
  // best: the one it matches; else the one under which the fewest named faults explain its colours (a shader that
  // normalises N per vertex and has one mistake is that mistake under that variant only); else the most points.
  const auto fit = [](const SubmissionResult& r) {
    const diagnose::OutputDiagnosis& colour = r.diagnosis->colour;
    const std::size_t faults = colour.explained() ? colour.matches.front().faults.size() : 3;
    return std::tuple(r.score.passedAll() ? 0 : 1, faults, -r.score.points);
  };
  const std::vector<model::ReferenceSettings> variants = model::correctVariants(reference);
  for (std::size_t v = 1; v < variants.size() && !result.score.passedAll(); ++v) {
    SubmissionResult alternative = result;
    judgeWith(setup, worker, variants[v], alternative);
    if (fit(alternative) < fit(result)) {
      result = std::move(alternative);
      reference = variants[v];
    }
  }
  // A model the rubric accepts besides its own: a shader that fares better against it is graded with it.
  for (const model::LightingModel accepted : setup.rubric.acceptedModels) {
    if (result.score.passedAll()) break;
    SubmissionResult alternative = result;
    reference.model = accepted;
    judgeWith(setup, worker, reference, alternative);
    if (alternative.score.points > result.score.points) {
      result = std::move(alternative);
      result.diagnostics.push_back({Severity::Note, {result.shaderPath, 0, 0},
                                    std::string("your shader uses the ") + model::lightingModelName(accepted) +
                                        " model, which this rubric accepts: it was graded against it",
                                    ""});
    }
  }
  const bool passed = result.score.passedAll();
  const bool coloursWrong = std::any_of(result.scenarios.begin(), result.scenarios.end(),
                                        [](const ScenarioSummary& s) { return !s.colourMatches; });
  if (coloursWrong) {
    const Diagnostics notes = varyingNotes(worker.varyings, result.shaderPath);
    result.diagnostics.insert(result.diagnostics.end(), notes.begin(), notes.end());
  }
  result.verdict = passed ? Verdict::Passed : Verdict::Failed;
  std::size_t failedCriteria = 0;
  for (const score::CriterionResult& c : result.score.criteria) failedCriteria += c.passed ? 0 : 1;
  result.summary = passed ? "every criterion passed"
                          : std::to_string(failedCriteria) + " of " + std::to_string(result.score.criteria.size()) +
                                " criteria failed";
}

const char* verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Passed: return "passed";
    case Verdict::Failed: return "failed";
    case Verdict::CompileError: return "compile-error";
    case Verdict::InterfaceError: return "interface-error";
    case Verdict::InvalidShader: return "invalid-shader";
    case Verdict::TimedOut: return "timed-out";
    case Verdict::Crashed: return "crashed";
    case Verdict::NoShader: return "no-shader";
    case Verdict::Refused: return "refused";
    case Verdict::InternalError: return "internal-error";
  }
  return "internal-error";
}

bool isGraded(Verdict verdict) {
  switch (verdict) {
    case Verdict::Passed:
    case Verdict::Failed:
    case Verdict::CompileError:
    case Verdict::InterfaceError:
    case Verdict::InvalidShader: return true;
    default: return false;
  }
}

GradingSetup makeGradingSetup(rubric::Rubric rubric, std::string workerExecutable) {
  GradingSetup setup{std::move(rubric), scene::makeHarnessScene(), {}, std::move(workerExecutable), {}, {}, {}, false};
  const rubric::Rubric& r = setup.rubric;
  setup.harnessScene = setup.scene;
  setup.scenarios = rubric::rubricScenarios(r, setup.scene);
  setup.probeBase = scene::defaultScenarios(setup.scene, r.light, r.lightSpace).front();
  setup.scene = rubric::gradingScene(r, setup.scene);
  setup.probe.models = {r.lightingModel};
  setup.probe.models.insert(setup.probe.models.end(), r.acceptedModels.begin(), r.acceptedModels.end());
  setup.probe.lightSpace = r.lightSpace;
  setup.probe.fixedPosition = r.fixedLight.position;
  setup.probe.fixedColour = r.fixedLight.colour;
  setup.probe.fixedAmbient = r.fixedLight.ambient;
  setup.probe.rubricLight = r.light;
  setup.probe.lightMayBeSentInEyeSpace = r.lightMayBeSentInEyeSpace;
  setup.probe.perFragment = r.perFragment();
  setup.probe.tolerances = r.tolerances;
  return setup;
}

SubmissionResult submissionRefused(const GradingSetup& setup, const std::string& submission, const std::string& reason,
                                   const Diagnostics& notes) {
  SubmissionResult result;
  result.submission = submission;
  result.diagnostics = notes;
  result.diagnostics.push_back({Severity::Error, {submission, 0, 0}, reason, ""});
  finishNotRun(result, setup.rubric, Verdict::Refused, reason);
  return result;
}

SubmissionResult notGraded(const GradingSetup& setup, const std::string& submission, OutsideFault fault,
                           const Diagnostics& notes, int attempt) {
  SubmissionResult result;
  result.submission = submission;
  result.attempts = attempt;
  result.diagnostics = notes;
  markNotGraded(result, setup.rubric, std::move(fault));
  return result;
}

std::string shaderTextForQuoting(const SubmissionResult& result) {
  if (result.shaderFile.empty()) return "";
  std::ifstream in(result.shaderFile, std::ios::binary);
  std::string text(1024 * 1024, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.find('\0') != std::string::npos) return "";
  std::erase(text, '\r');
  return text;
}

sandbox::WorkerLimits workerLimits(const GradingSetup& setup) {
  sandbox::WorkerLimits limits;
  limits.cpuSeconds = setup.rubric.limits.timeoutSeconds;
  limits.memoryMiB = setup.rubric.limits.memoryMiB;
  limits.gl = setup.glSettings;
  return limits;
}

bool deservesRetry(const SubmissionResult& result) {
  return result.attempts == 1 && (result.verdict == Verdict::TimedOut || result.outsideFault);
}

SubmissionResult gradeSubmission(const GradingSetup& setup, const std::filesystem::path& submission) {
  sandbox::WorkerProcess worker(setup.workerExecutable, workerLimits(setup), setup.scene.vertexCount());
  SubmissionResult result = gradeSubmission(setup, submission, worker);
  if (result.attempts == 1 && result.outsideFault) {
    const double firstSeconds = result.seconds;
    result = gradeSubmission(setup, submission, worker, 2);
    result.seconds += firstSeconds;
  }
  worker.stop();
  return result;
}

SubmissionResult gradeSubmission(const GradingSetup& setup, const std::filesystem::path& submission,
                                 sandbox::WorkerProcess& worker, int attempt) {
  const Clock::time_point start = Clock::now();
  const rubric::Rubric& rubric = setup.rubric;
  SubmissionResult result;
  result.submission = submission.string();
  result.attempts = attempt;

  locate::Location location = locate::findVertexShader(submission, rubric.vertexShaderGlobs);
  if (location.unreadable) {
    markNotGraded(result, rubric, std::move(*location.unreadable));
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }
  if (!location.shader) {
    result.diagnostics = location.notFound;
    finishNotRun(result, rubric, Verdict::NoShader, location.notFound.front().message);
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }
  const locate::LocatedShader* located = &*location.shader;
  result.shaderPath = located->displayPath;
  result.shaderFile = located->file;
  result.diagnostics = located->notes;
  if (rubric.perFragment()) {
    locate::Location fragment = locate::findFragmentShader(submission, rubric.fragmentShaderGlobs, *located);
    if (fragment.unreadable) {
      markNotGraded(result, rubric, std::move(*fragment.unreadable));
      result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return result;
    }
    if (!fragment.shader) {
      result.diagnostics.insert(result.diagnostics.end(), fragment.notFound.begin(), fragment.notFound.end());
      finishNotRun(result, rubric, Verdict::NoShader, fragment.notFound.front().message);
      result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return result;
    }
    result.fragmentPath = fragment.shader->displayPath;
    result.fragmentFile = fragment.shader->file;
    result.diagnostics.insert(result.diagnostics.end(), fragment.shader->notes.begin(), fragment.shader->notes.end());
  }

  const sandbox::WorkerRequest request{located->file.string(), located->displayPath, result.fragmentFile.string(),
                                       result.fragmentPath, rubric.roles, rubric.uniforms,
                                       setup.scenarios, rubric.derived, setup.probe, setup.probeBase, std::nullopt,
                                       kPictureSize};
  // A class run grades identical shaders once (pipeline/shared_jobs.h).
  std::optional<std::string> identity;
  // Read and normalised again only when some submission of the run shares its shaders with another.
  if (setup.sharedJobs != nullptr && setup.sharedJobs->anyShared()) {
    std::vector<std::pair<std::string, std::filesystem::path>> shaders{{located->displayPath, located->file}};
    if (rubric.perFragment()) shaders.emplace_back(result.fragmentPath, result.fragmentFile);
    identity = shaderIdentity(shaders);
  }
  bool shared = false;
  sandbox::WorkerRun run =
      setup.sharedJobs != nullptr ? setup.sharedJobs->run(identity, request, [&] { return worker.run(request); }, shared)
                                  : worker.run(request);
  result.seconds = run.seconds;

  const std::string retried = attempt > 1 ? " (it was run twice, the second time alone on an idle worker)" : "";
  switch (run.exit) {
    case sandbox::WorkerExit::TimedOut:
      finishNotRun(result, rubric, Verdict::TimedOut,
                   "your shader used more than " + secondsText(rubric.limits.timeoutSeconds) + " s of processor time " +
                       stageText(run.lastStage) + retried + ": look for loops that run very long, huge local arrays "
                       "or macros that expand without end");
      break;
    case sandbox::WorkerExit::Starved: {
      const std::string starved = "after " + secondsText(std::round(run.seconds)) + " s the shader had had only " +
                                  secondsText(std::round(run.cpuSeconds * 10.0) / 10.0) + " s of the " +
                                  secondsText(rubric.limits.timeoutSeconds) + " s of processor time it may use";
      markNotGraded(result, rubric,
                    {FaultOrigin::Machine,
                     "the grading machine was too busy: " + starved +
                         "; grade with fewer --workers or on a less loaded machine, then run again with --resume",
                     "the grading machine was too busy: " + starved + retried +
                         ": this is not a problem of your shader, and it will be graded again"});
      break;
    }
    case sandbox::WorkerExit::Killed: markNotGraded(result, rubric, killedFromOutside(run)); break;
    case sandbox::WorkerExit::Crashed:
      if (run.lastStage.empty()) {
        // It crashed before it began the job (its start-up, the request): nothing of the student's had run.
        markNotGraded(result, rubric,
                      {FaultOrigin::Grader,
                       "the grader's worker crashed before it began this submission" +
                           (run.signal != 0 ? std::string(" (") + strsignal(run.signal) + ")" : std::string()) +
                           (run.detail.empty() ? std::string() : ": " + run.detail) + "; run again with --resume",
                       "the grader failed before it looked at your shader: this is a problem of the grader, not of "
                       "your shader, and it will be graded again"});
        break;
      }
      finishNotRun(result, rubric, Verdict::Crashed,
                   crasherText(run.lastStage) + " crashed on your shader " + stageText(run.lastStage) +
                       (run.signal != 0 ? std::string(" (") + strsignal(run.signal) + ")" : std::string()) +
                       ": very long expressions or deep nesting can do this; simplify the shader");
      break;
    case sandbox::WorkerExit::FailedToStart:
    case sandbox::WorkerExit::BadResponse:
      markNotGraded(result, rubric,
                    {FaultOrigin::Grader,
                     "the grader could not run its worker " + setup.workerExecutable + " (" + run.detail +
                         "): check that grader-worker is installed beside grader (or set $GRADER_WORKER), then run "
                         "again with --resume",
                     "the grader could not run its worker (" + run.detail +
                         "): this is a problem of the grader, not of your shader, and it will be graded again"});
      break;
    case sandbox::WorkerExit::Finished: break;
  }
  if (run.exit != sandbox::WorkerExit::Finished) return result;

  sandbox::WorkerResult& job = *run.result;
  result.glDescription = job.glDescription;
  result.workerTimings = job.timings;
  result.workerEnvironment = job.environment;
  result.diagnostics.insert(result.diagnostics.end(), job.diagnostics.begin(), job.diagnostics.end());
  if (job.binding) {
    result.diagnostics.insert(result.diagnostics.end(), job.binding->notes.begin(), job.binding->notes.end());
    result.binding = job.binding;
  }
  result.probe = job.probe;
  switch (job.status) {
    case sandbox::WorkerStatus::Ok:
      judgeOutputs(setup, job, result);
      result.outputs = std::move(job.outputs);  // kept for pictures
      if (setup.pictures && rubric.perFragment()) drawFragmentPictures(setup, request, result, worker, identity, run.gl);
      break;
    case sandbox::WorkerStatus::InvalidSource:
      finishNotRun(result, rubric, Verdict::InvalidShader, firstError(job.diagnostics));
      break;
    case sandbox::WorkerStatus::CompileError:
    case sandbox::WorkerStatus::GlRejected:
      finishNotRun(result, rubric, Verdict::CompileError, compileErrorSummary(job.diagnostics, result.fragmentPath));
      break;
    case sandbox::WorkerStatus::InterfaceError:
      finishNotRun(result, rubric, Verdict::InterfaceError,
                   "the shader compiles, but the harness cannot run it: " + firstError(job.diagnostics),
                   score::Reached::Compiled);
      break;
    case sandbox::WorkerStatus::DrawFailed:
    case sandbox::WorkerStatus::InternalError:
    case sandbox::WorkerStatus::NeedsMesaDefaults: {  // WorkerProcess runs those again: never here
      const std::string error = job.status == sandbox::WorkerStatus::NeedsMesaDefaults
                                    ? "the worker asked for Mesa's default settings and none ran the shader"
                                    : firstError(job.diagnostics);
      std::erase_if(result.diagnostics, [](const Diagnostic& d) { return d.severity == Severity::Error; });
      markNotGraded(result, rubric, workerFailed(result, error));
      break;
    }
  }
  return result;
}

}  // namespace grader::pipeline
