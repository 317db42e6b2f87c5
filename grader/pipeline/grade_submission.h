#pragma once
/// Grading one submission, start to end: locate -> (worker: validate -> bind -> run) -> compare -> score.
/// The one function the CLI's check and the batch scheduler call.
///
/// The error model (DESIGN.md: a grade is written only from the student's own work). Every result is either
/// the student's doing, a grade or a verdict about their work (a compile error, a shader that used up its
/// processor time or crashed the GL, no shader in their files, an archive they damaged), or not graded for a
/// reason outside it (core/outside_fault.h: the instructor's input, the machine, the grader), with verdict
/// InternalError and `outsideFault` saying whose it is and why, once for the instructor and once for the
/// student. Every path that cannot grade for such a reason (intake, locate, the worker, the scheduler) makes its
/// result with notGraded(); nothing else makes an InternalError.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "grader/sandbox/worker_process.h"
#include "grader/core/diagnostic.h"
#include "grader/core/outside_fault.h"
#include "grader/core/pixel_picture.h"
#include "grader/core/scenario.h"
#include "grader/diagnose/fault_matching.h"
#include "grader/diagnose/metamorphic.h"
#include "grader/diagnose/terms.h"
#include "grader/probe/settings.h"
#include "grader/program/judge/outcome.h"
#include "grader/rubric/rubric.h"
#include "grader/scene/harness_scene.h"
#include "grader/score/score.h"

namespace grader::pipeline {

/// One submission, one verdict.
enum class Verdict {
  Passed,          ///< every criterion passed
  Failed,          ///< graded; some criteria failed
  CompileError,    ///< the shader does not compile (glslang or the GL compiler)
  InterfaceError,  ///< it compiles but lacks an input/uniform/output the harness needs
  InvalidShader,   ///< the file is not a shader: empty, binary, not UTF-8, too large
  TimedOut,        ///< the shader used more processor time than the rubric's limit (to compile or to run)
  Crashed,         ///< the shader crashed the compiler (glslang or the GL's)
  NoShader,        ///< no shader found at the given path
  Refused,         ///< the submission could not be taken in: a damaged archive, over the size limit
  InternalError,   ///< not graded for a reason outside the student's work: see SubmissionResult::outsideFault
};
const char* verdictName(Verdict verdict);
/// True for the verdicts where the student's work was graded (even with 0 points) rather than not reached.
bool isGraded(Verdict verdict);

/// Everything needed to grade many submissions with one rubric; built once.
class SharedJobs;

struct GradingSetup {
  rubric::Rubric rubric;
  /// The points the shader is graded at: the harness scene's vertices, or on the fragment path its sample
  /// points (scene::fragmentSampleScene). Every stage after the run sees these.
  scene::HarnessScene scene;
  std::vector<Scenario> scenarios;
  std::string workerExecutable;
  /// What the binding's experiments need (probe/): the rubric's reference, and the scene they start from (the
  /// default set's base scenario under the rubric's light).
  probe::ProbeSettings probe;
  Scenario probeBase;
  /// The harness scene itself (its vertices); `scene` on the vertex path.
  scene::HarnessScene harnessScene;
  /// Reports with pictures will be written (report.html): on the fragment path a graded pair is then drawn
  /// again, for its pictures, by a second worker job (pipeline/pictures.h).
  bool pictures = false;
  /// The Mesa settings the workers start under (sandbox::GlSettings): fast, falling back to Mesa's defaults
  /// for a shader they are not proven exact for.
  sandbox::GlSettings glSettings = sandbox::GlSettings::Fast;
  /// A class run's runs shared between identical submissions (pipeline/shared_jobs.h); null: none shared.
  SharedJobs* sharedJobs = nullptr;
};

GradingSetup makeGradingSetup(rubric::Rubric rubric, std::string workerExecutable);

/// Per-scenario figures for reports.
struct ScenarioSummary {
  std::string id;
  double colourMaxError = 0.0;
  double colourRmsError = 0.0;
  double colourShareWithin = 0.0;
  double positionMaxError = 0.0;
  bool colourMatches = false;
  bool positionMatches = false;
};

struct SubmissionResult {
  std::string submission;  ///< as given (folder or file)
  std::string shaderPath;  ///< the shader graded, relative to the submission; empty when none
  std::filesystem::path shaderFile;  ///< where that shader is on disk (not reported)
  /// The fragment path's fragment shader, as shaderPath and shaderFile; empty on the vertex path.
  std::string fragmentPath;
  std::filesystem::path fragmentFile;
  Verdict verdict = Verdict::InternalError;
  std::string summary;      ///< one sentence: what happened
  Diagnostics diagnostics;  ///< compile errors, interface problems, notes, in the student's terms
  score::Score score;
  std::vector<ScenarioSummary> scenarios;  ///< when the shader ran
  std::optional<diagnose::Diagnosis> diagnosis;  ///< when the shader ran: the named faults that explain it
  /// For every fault in the diagnosis, the line to look at (absent when the AST gives none): in the vertex
  /// shader (file shaderPath) or, on the fragment path, in the fragment shader (fragmentPath).
  std::map<model::FaultId, SourceLocation> faultLines;
  /// When the shader bound: which of its variables (or values) plays each role, and how that was found; and
  /// what the binding's experiments did.
  std::optional<bind::Binding> binding;
  probe::ProbeReport probe;
  std::vector<diagnose::MetamorphicCheck> checks;  ///< when the shader ran
  std::vector<diagnose::TermCheck> terms;          ///< when the shader ran: ambient, diffuse, specular
  /// When the shader ran: its outputs per scenario (setup.scenarios order) and the reference it was graded
  /// against (the rubric's, or an accepted model's), for pictures. Not reported as such.
  std::vector<VertexOutputs> outputs;
  std::optional<model::ReferenceSettings> reference;
  /// The fragment path's pictures as the GL drew them (GradingSetup::pictures), in pictureChoices() order; or
  /// why there are none. Not reported as such.
  std::vector<PixelPicture> pixelPictures;
  std::string picturesProblem;
  std::string glDescription;
  /// Set (with verdict InternalError) when the submission was not graded for a reason outside the student's
  /// work: the worker was starved by a busy machine or killed from outside, could not start or answered badly,
  /// a file could not be read or written. Grading it again may succeed. `summary` is then its forStudent.
  std::optional<OutsideFault> outsideFault;
  /// Times the worker ran this submission: 2 when a first timed-out or machine-fault run was retried.
  int attempts = 1;
  /// When the rubric has [program]: what the program path did (grade_program.h).
  std::optional<program::ProgramOutcome> program;
  // What varies from run to run: never part of a per-student result's content.
  double seconds = 0.0;           ///< wall clock for this submission
  sandbox::WorkerTimings workerTimings;
  sandbox::WorkerEnvironment workerEnvironment;
};

/// The worker's limits under `setup`'s rubric.
sandbox::WorkerLimits workerLimits(const GradingSetup& setup);

/// Grades one submission (a folder, or a shader file) with `worker`, which serves many submissions in turn.
/// `attempt` is 2 when this is the retry of a first run that timed out or was not the student's fault; its
/// messages then say so.
SubmissionResult gradeSubmission(const GradingSetup& setup, const std::filesystem::path& submission,
                                 sandbox::WorkerProcess& worker, int attempt = 1);
/// The same with a worker started for this submission alone (`grader check`). A run stopped for a reason of
/// the machine (outsideFault) is retried once with a new worker; a timed-out one is not (it ran alone
/// already, and its budget is processor time, which the machine's load does not use up).
SubmissionResult gradeSubmission(const GradingSetup& setup, const std::filesystem::path& submission);

/// Whether a result should be graded again, alone on an idle worker, before it is written: a first run that
/// timed out, or that was not graded for a reason outside the student's work.
bool deservesRetry(const SubmissionResult& result);

/// The result of a submission intake refused for a reason of the student's (a damaged archive, over the size
/// limit): verdict Refused, `reason` as its summary and error, after `notes`.
SubmissionResult submissionRefused(const GradingSetup& setup, const std::string& submission, const std::string& reason,
                                   const Diagnostics& notes);

/// The result of a submission not graded for a reason outside the student's work: verdict InternalError,
/// `fault` kept, its forStudent as the summary and error, after `notes`. `attempt` as for gradeSubmission.
SubmissionResult notGraded(const GradingSetup& setup, const std::string& submission, OutsideFault fault,
                           const Diagnostics& notes, int attempt = 1);

/// The graded shader's text without CRs, for quoting its lines in reports (at most the size glslang accepts);
/// empty when none was graded or it is binary. The parent reads it; it never parses it.
std::string shaderTextForQuoting(const SubmissionResult& result);

/// The parent's work once a worker ran the shader in every scenario (worker.status Ok): reference,
/// comparison, score, diagnosis, checks and terms, into `result` (all but `result.outputs`, which the caller
/// moves in from the worker's). Part of gradeSubmission; public for the benchmarks.
void judgeOutputs(const GradingSetup& setup, const sandbox::WorkerResult& worker, SubmissionResult& result);

}  // namespace grader::pipeline
