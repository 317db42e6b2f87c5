#pragma once
/// Turning the bytes of a student's file into GLSL text, or a clear reason why they are not GLSL.

#include <string>
#include <string_view>

#include "grader/core/result.h"

namespace grader::glsl {

/// Largest shader file the grader accepts (bytes). Real lab shaders are 1-5 KB.
inline constexpr std::size_t kMaxShaderBytes = 1024 * 1024;

struct PreparedSource {
  std::string text;     ///< UTF-8, LF line endings, no byte-order mark
  Diagnostics warnings; ///< e.g. "read as Latin-1"
};

/// Normalises a shader file's bytes: strips a UTF-8 byte-order mark, turns CRLF (and lone CR) into LF.
/// Bytes that are not valid UTF-8 are read as Latin-1 (Windows editors still save Catalan comments that
/// way; GLSL itself is ASCII), with a warning naming the first such line.
/// Fails with one diagnostic naming `path` (and the line, where it helps) when the bytes are empty or
/// only whitespace, larger than kMaxShaderBytes, or hold a NUL byte (a binary file).
Result<PreparedSource> prepareSource(std::string_view bytes, const std::string& path);

}  // namespace grader::glsl
