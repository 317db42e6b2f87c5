#pragma once
/// The worker protocol: what the grader asks a worker process to do for one submission, and what the
/// worker sends back over its stdout.
///
/// Request: one JSON document on the worker's stdin (encodeRequest), then EOF.
/// Response: a sequence of frames, each [kind: 1 byte]['length': 4 bytes, little endian][payload]:
///   'S' stage    UTF-8 name of the step the worker starts next ("validate", "gl-compile", "run"): when
///                the worker dies, the last stage tells the student what crashed or hung.
///   'R' result   JSON of WorkerResult without outputs (encodeResult)
///   'O' outputs  per scenario, per vertex: 3 colour + 4 clip-position float32 values, native byte order
/// A response is complete when it holds exactly one 'R' frame (and one 'O' frame when status is Ok).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/core/result.h"
#include "grader/core/scenario.h"
#include "grader/core/shader_interface.h"
#include "grader/core/source_facts.h"
#include "grader/core/vertex_outputs.h"
#include "grader/rubric/rubric.h"

namespace grader::batch {

struct WorkerRequest {
  std::string shaderFile;   ///< path the worker reads
  std::string displayPath;  ///< path as the student knows it, for diagnostics
  std::vector<rubric::RoleSpec> roles;
  std::vector<rubric::UniformSetting> uniforms;  ///< the rubric's values for extra uniforms
  std::vector<Scenario> scenarios;
};

enum class WorkerStatus {
  Ok,              ///< validated, bound and ran every scenario
  InvalidSource,   ///< not a shader: empty, binary, not UTF-8, too large
  CompileError,    ///< glslang rejected it
  InterfaceError,  ///< it compiles but lacks a role the harness needs
  GlRejected,      ///< the GL compiler rejected what glslang accepted
  DrawFailed,      ///< GL error while drawing
  InternalError,   ///< the worker could not do its job (no GL context, unreadable file, bad request)
};
const char* workerStatusName(WorkerStatus status);

struct WorkerTimings {
  double validateSeconds = 0.0;  ///< glslang parse + link + reflection
  double runSeconds = 0.0;       ///< GL compile + link + every scenario's captures
};

struct WorkerResult {
  WorkerStatus status = WorkerStatus::InternalError;
  Diagnostics diagnostics;
  ShaderInterface interface;
  SourceFacts facts;  ///< uses, calls and assignments of the code, for source pointers
  std::optional<bind::Binding> binding;
  std::string glDescription;
  WorkerTimings timings;
  std::vector<VertexOutputs> outputs;  ///< per scenario when Ok (travels in the 'O' frame)
};

enum class FrameKind : char { Stage = 'S', Result = 'R', Outputs = 'O' };

std::string encodeRequest(const WorkerRequest& request);
Result<WorkerRequest> decodeRequest(std::string_view json);

std::string encodeResult(const WorkerResult& result);  ///< without outputs
std::string encodeOutputs(const std::vector<VertexOutputs>& outputs);
std::string encodeFrame(FrameKind kind, std::string_view payload);

/// Decodes a whole response stream. `vertexCount` and `scenarioCount` check the 'O' frame's size.
/// `lastStage` receives the last 'S' frame even when decoding fails.
Result<WorkerResult> decodeResponse(std::string_view stream, std::size_t scenarioCount, std::size_t vertexCount,
                                    std::string& lastStage);

}  // namespace grader::batch
