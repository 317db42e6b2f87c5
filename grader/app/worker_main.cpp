// grader-worker: validates, binds and runs one submission's shader, as the grader asks on stdin, and
// answers on stdout (grader/batch/protocol.h). Student code runs here, never in the grader.

#include <unistd.h>

#include <iostream>
#include <iterator>
#include <string>

#include "grader/batch/protocol.h"
#include "grader/batch/worker_job.h"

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

}  // namespace

int main() {
  using namespace grader::batch;
  const std::string requestText{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  grader::Result<WorkerRequest> request = decodeRequest(requestText);
  if (!request) {
    WorkerResult bad;
    bad.status = WorkerStatus::InternalError;
    bad.diagnostics = request.diagnostics();
    return writeAll(encodeFrame(FrameKind::Result, encodeResult(bad))) ? 0 : 1;
  }

  const grader::glsl::GlslangProcess glslang;
  const grader::scene::HarnessScene scene = grader::scene::makeHarnessScene();
  WorkerContext context{glslang, scene, nullptr};
  const WorkerResult result = performJob(context, *request, [](const std::string& stage) {
    writeAll(encodeFrame(FrameKind::Stage, stage));
  });
  if (result.status == WorkerStatus::Ok && !writeAll(encodeFrame(FrameKind::Outputs, encodeOutputs(result.outputs))))
    return 1;
  return writeAll(encodeFrame(FrameKind::Result, encodeResult(result))) ? 0 : 1;
}
