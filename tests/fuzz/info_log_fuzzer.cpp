// Fuzz target: the compiler-log parsers (glsl/info_log.h). The bytes are a log, read both as glslang's
// info log and as Mesa's; both parsers must return diagnostics for anything, never crash or hang.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "grader/glsl/info_log.h"

namespace {

/// What every parsed diagnostic promises, whatever the log.
void checkDiagnostics(const grader::Diagnostics& diagnostics, const std::string& file) {
  for (const grader::Diagnostic& d : diagnostics) {
    if (d.where.file != file || d.where.line < 0 || d.where.column < 0 || !d.hint.empty()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view log(reinterpret_cast<const char*>(data), size);
  // The file name the grader gives glslang, one with a drive colon and blanks, and none.
  for (const std::string file : {"shaders/basicLlumShader.vert", "C:\\lab 2\\x.vert", ""}) {
    checkDiagnostics(grader::glsl::parseGlslangLog(log, file), file);
    checkDiagnostics(grader::glsl::parseMesaLog(log, file), file);
  }
  return 0;
}
