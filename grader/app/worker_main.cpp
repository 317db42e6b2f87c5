// grader-worker: validates, binds and runs submissions' shaders, one job after another as the grader asks on
// stdin, and answers on stdout (grader/sandbox/protocol.h). Student code runs here, never in the grader.
// glslang's tables, the GL context and the harness scene are made once and serve every job.

#include <pthread.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>

#include "grader/core/process_memory.h"
#include "grader/gl/backend.h"
#include "grader/glsl/validate.h"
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

/// `work` on a thread of its own with a 4 MiB stack, joined by join() or the destructor; run here when no
/// thread can be made. (A std::thread's 8 MiB stack stays mapped in glibc's cache once joined, counted against
/// the worker's address-space limit.)
class SmallThread {
 public:
  explicit SmallThread(std::function<void()> work) : work_(std::move(work)) {
    pthread_attr_t attributes;
    started_ = ::pthread_attr_init(&attributes) == 0 && ::pthread_attr_setstacksize(&attributes, 4u << 20) == 0 &&
               ::pthread_create(&thread_, &attributes, &SmallThread::run, this) == 0;
    ::pthread_attr_destroy(&attributes);
    if (!started_) work_();
  }
  SmallThread(const SmallThread&) = delete;
  SmallThread& operator=(const SmallThread&) = delete;
  ~SmallThread() { join(); }
  void join() {
    if (started_) ::pthread_join(thread_, nullptr);
    started_ = false;
  }

 private:
  static void* run(void* self) {
    static_cast<SmallThread*>(self)->work_();
    return nullptr;
  }
  std::function<void()> work_;
  pthread_t thread_{};
  bool started_ = false;
};

}  // namespace

int main() {
  using namespace grader::sandbox;
  grader::keepFreedMemoryForReuse();
  grader::allocateFromOneArena();
  const grader::glsl::GlslangProcess glslang;
  const grader::scene::HarnessScene scene = grader::scene::makeHarnessScene();
  // The settings this process runs under, as its parent started it (sandbox::GlSettings): under "fast" a
  // shader they are not proven for is sent back to be run under Mesa's defaults.
  const char* given = std::getenv("GRADER_GL_SETTINGS");
  const std::string glSettings = given != nullptr ? given : "mesa-default";
  WorkerContext context{glslang, scene, std::nullopt, nullptr, std::nullopt, glSettings == "fast"};
  // While the first request is on its way: glslang's built-in tables of the lab's version on a thread of their
  // own (its first parse in a process builds them: ~50 ms), the GL context and the GL compiler's first program
  // here, at the same time.
  SmallThread warmGlslang([&glslang] {
    (void)grader::glsl::validateShader(glslang, {"warm-up.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n"},
                                       grader::glsl::ShaderStage::Vertex);
  });
  if (grader::Result<std::unique_ptr<grader::gl::GlBackend>> backend = grader::gl::createOsMesaBackend(); backend) {
    context.backend = std::move(backend).value();
    const grader::gl::ProgramBuild warm = context.backend->buildProgram(
        {"#version 330 core\nin vec3 vertex;\nvoid main() { gl_Position = vec4(vertex, 1.0); }\n",
         "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(1.0); }\n", {"gl_Position"}});
    if (warm.program) context.backend->releaseProgram(*warm.program);
  }
  warmGlslang.join();
  const std::string glslangVersion = grader::glsl::glslangVersion();
  for (;;) {
    std::string header, body;
    const ReadStatus headerStatus = readExactly(header, 4);
    if (headerStatus == ReadStatus::EndOfInput) {
#if !defined(__SANITIZE_ADDRESS__)
      // Everything is written (unbuffered) and nothing needs freeing: leave without the GL context's and LLVM's
      // teardown, which the grader would wait for (~10 ms). Under ASan the leak check runs at a normal exit.
      ::_exit(0);
#endif
      return 0;
    }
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
