#pragma once
/// The worker protocol: what the grader asks a worker process to do for one submission, and what the
/// worker sends back over its stdout.
///
/// A worker serves jobs one after another until its stdin ends.
/// Request: [length: 4 bytes, little endian][JSON document (encodeRequest)] on the worker's stdin.
/// Response: a sequence of frames, each [kind: 1 byte][length: 4 bytes, little endian][payload]:
///   'S' stage    UTF-8 name of the step the worker starts next ("validate", "gl-compile", "run"): when
///                the worker dies, the last stage tells the student what crashed or hung.
///   'R' result   JSON of WorkerResult without outputs (encodeResult)
///   'O' outputs  per scenario, per vertex: 3 colour + 4 clip-position float32 values, native byte order
///   'P' pictures a picture job's: per scenario, per pixel 3 colour float32 values, then per pixel 4 surface
///                float32 values (core/pixel_picture.h), native byte order
/// A response ends with its 'R' frame (an 'O' or 'P' frame comes before it when status is Ok); the worker then
/// waits for the next request.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/core/result.h"
#include "grader/core/scenario.h"
#include "grader/core/shader_interface.h"
#include "grader/core/source_facts.h"
#include "grader/core/pixel_picture.h"
#include "grader/core/varying_meaning.h"
#include "grader/core/vertex_outputs.h"
#include "grader/probe/settings.h"
#include "grader/rubric/rubric.h"

namespace grader::sandbox {

struct WorkerRequest {
  std::string shaderFile;   ///< path the worker reads
  std::string displayPath;  ///< path as the student knows it, for diagnostics
  /// The fragment path: the student's fragment shader, run with their vertex shader (shaderFile) at the sample
  /// scene's points (scene/fragment_samples.h). Both empty for the vertex path.
  std::string fragmentFile;
  std::string fragmentDisplayPath;
  std::vector<rubric::RoleSpec> roles;
  std::vector<rubric::UniformSetting> uniforms;  ///< the rubric's values for extra uniforms
  std::vector<Scenario> scenarios;
  std::vector<rubric::DerivedUniform> derived;   ///< the rubric's derived uniforms ([interface.derived])
  /// What the binding's experiments need: the reference (rubric's model and light) and the scene they start
  /// from (the default set's base scenario under the rubric's light).
  probe::ProbeSettings probe;
  Scenario probeBase;
  /// Set for a picture job (the fragment path's pictures for report.html, asked after grading): the pair is drawn
  /// with this binding, the graded result's, for each of `scenarios`, pictureSize pixels square, where the
  /// student's gl_Position puts the scene. Nothing is graded or bound; the answer holds pictures only.
  std::optional<bind::Binding> pictureBinding;
  int pictureSize = 256;
};

/// Largest picture a picture job draws.
inline constexpr int kMaxPictureSize = 1024;

enum class WorkerStatus {
  Ok,              ///< validated, bound and ran every scenario
  InvalidSource,   ///< not a shader: empty, binary, not UTF-8, too large
  CompileError,    ///< glslang rejected it
  InterfaceError,  ///< it compiles but lacks a role the harness needs
  GlRejected,      ///< the GL compiler rejected what glslang accepted
  DrawFailed,      ///< GL error while drawing
  InternalError,   ///< the worker could not do its job (no GL context, unreadable file, bad request)
  /// A worker under the fast GL settings met a shader that uses an operation they are not proven exact for
  /// (glsl/fast_gl.h): the job must run under Mesa's defaults. WorkerProcess does so; the pipeline never sees it.
  NeedsMesaDefaults,
};
const char* workerStatusName(WorkerStatus status);

struct WorkerTimings {
  double validateSeconds = 0.0;  ///< glslang parse + link + reflection
  double runSeconds = 0.0;       ///< GL compile + link + every scenario's captures
};

/// What the worker runs on, for the run manifest (never in per-student results).
struct WorkerEnvironment {
  std::string glslangVersion;  ///< "12.0.0"
  std::uint64_t peakResidentKiB = 0;  ///< the worker process's peak resident memory so far (VmHWM)
  std::string glSettings;  ///< the Mesa settings it runs under: "fast" or "mesa-default" (sandbox::GlSettings)
};

struct WorkerResult {
  WorkerStatus status = WorkerStatus::InternalError;
  Diagnostics diagnostics;
  ShaderInterface interface;
  SourceFacts facts;  ///< uses, calls and assignments of the code, for source pointers
  SourceFacts fragmentFacts;  ///< the fragment shader's, on the fragment path
  std::vector<VaryingFact> varyings;  ///< on the fragment path: what the vertex shader's outputs hold
  std::optional<bind::Binding> binding;
  probe::ProbeReport probe;  ///< what the binding's experiments did
  std::string glDescription;
  WorkerTimings timings;
  WorkerEnvironment environment;
  std::vector<VertexOutputs> outputs;  ///< per scenario when Ok (travels in the 'O' frame)
  std::vector<PixelPicture> pictures;  ///< a picture job's, per scenario when Ok (travels in the 'P' frame)
};

enum class FrameKind : char { Stage = 'S', Result = 'R', Outputs = 'O', Pictures = 'P' };

std::string encodeRequest(const WorkerRequest& request);
Result<WorkerRequest> decodeRequest(std::string_view json);
/// The request as it travels: its length, then encodeRequest.
std::string encodeRequestFrame(const WorkerRequest& request);
/// Largest request a worker accepts.
constexpr std::uint32_t kMaxRequestBytes = 64u << 20;

std::string encodeResult(const WorkerResult& result);  ///< without outputs
std::string encodeOutputs(const std::vector<VertexOutputs>& outputs);
std::string encodePictures(const std::vector<PixelPicture>& pictures);
std::string encodeFrame(FrameKind kind, std::string_view payload);

/// How far a worker's response has come in `stream` (the bytes read so far for one job).
struct ResponseScan {
  enum class State { Incomplete, Complete, Malformed } state = State::Incomplete;
  std::size_t size = 0;  ///< Complete: the bytes up to and including the 'R' frame
  std::string lastStage;  ///< the last complete 'S' frame so far
};
ResponseScan scanResponse(std::string_view stream);

/// Decodes a whole response stream (ending with its 'R' frame) to `request`. `vertexCount` and the request's
/// scenarios check the size of the 'O' frame, or of a picture job's 'P' frame. `lastStage` receives the last
/// 'S' frame even when decoding fails.
Result<WorkerResult> decodeResponse(std::string_view stream, const WorkerRequest& request, std::size_t vertexCount,
                                    std::string& lastStage);

}  // namespace grader::sandbox
