// grader-worker: validates, binds and runs submissions' shaders, one job after another as the grader asks on
// stdin, and answers on stdout (grader/sandbox/protocol.h). Student code runs here, never in the grader.
// glslang's tables, the GL context and the harness scene are made once and serve every job.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "grader/core/process_memory.h"
#include "grader/sandbox/protocol.h"
#include "grader/sandbox/worker_job.h"
#include "grader/scene/harness_scene.h"

namespace {

bool writeAll(const std::string& bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + written, bytes.size() - written);
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

enum class ReadStatus { Complete, EndOfInput, Broken };

ReadStatus readExactly(std::string& into, std::size_t size) {
  into.resize(size);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(STDIN_FILENO, into.data() + got, size - got);
    if (n == 0) return got == 0 ? ReadStatus::EndOfInput : ReadStatus::Broken;
    if (n < 0) return ReadStatus::Broken;
    got += static_cast<std::size_t>(n);
  }
  return ReadStatus::Complete;
}

}  // namespace

int main() {
  using namespace grader::sandbox;
  grader::keepFreedMemoryForReuse();
  const grader::glsl::GlslangProcess glslang;
  const grader::scene::HarnessScene scene = grader::scene::makeHarnessScene();
  // The settings this process runs under, as its parent started it (sandbox::GlSettings): under "fast" a
  // shader they are not proven for is sent back to be run under Mesa's defaults.
  const char* given = std::getenv("GRADER_GL_SETTINGS");
  const std::string glSettings = given != nullptr ? given : "mesa-default";
  WorkerContext context{glslang, scene, std::nullopt, nullptr, std::nullopt, glSettings == "fast"};
  const std::string glslangVersion = grader::glsl::glslangVersion();
  for (;;) {
    std::string header, body;
    const ReadStatus headerStatus = readExactly(header, 4);
    if (headerStatus == ReadStatus::EndOfInput) return 0;
    if (headerStatus == ReadStatus::Broken) return 1;
    std::uint32_t length = 0;
    for (std::size_t i = 0; i < 4; ++i) length |= static_cast<std::uint32_t>(static_cast<unsigned char>(header[i])) << (8 * i);
    if (length > kMaxRequestBytes || readExactly(body, length) != ReadStatus::Complete) return 1;

    grader::Result<WorkerRequest> request = decodeRequest(body);
    WorkerResult result;
    if (!request) {
      result.status = WorkerStatus::InternalError;
      result.diagnostics = request.diagnostics();
    } else {
      result = performJob(context, *request, [](const std::string& stage) {
        writeAll(encodeFrame(FrameKind::Stage, stage));
      });
    }
    result.environment = {glslangVersion, grader::peakResidentKiB(), glSettings};
    if (result.status == WorkerStatus::Ok && request && request->pictureBinding) {
      if (!writeAll(encodeFrame(FrameKind::Pictures, encodePictures(result.pictures)))) return 1;
    } else if (result.status == WorkerStatus::Ok && !writeAll(encodeFrame(FrameKind::Outputs, encodeOutputs(result.outputs)))) {
      return 1;
    }
    if (!writeAll(encodeFrame(FrameKind::Result, encodeResult(result)))) return 1;
  }
}
