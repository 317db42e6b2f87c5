#pragma once
/// Turning the bytes of a student's file into GLSL text, or a clear reason why they are not GLSL.

#include <string>
#include <string_view>

#include "grader/core/result.h"

namespace grader::glsl {

/// Largest shader file the grader accepts (bytes). Real lab shaders are 1-5 KB.
inline constexpr std::size_t kMaxShaderBytes = 1024 * 1024;

/// Normalises a shader file's bytes: strips a UTF-8 byte-order mark, turns CRLF (and lone CR) into LF.
/// Fails with one diagnostic naming `path` (and the line, where it helps) when the bytes are empty or
/// only whitespace, larger than kMaxShaderBytes, hold a NUL byte (a binary file), or are not valid UTF-8.
Result<std::string> prepareSource(std::string_view bytes, const std::string& path);

}  // namespace grader::glsl
