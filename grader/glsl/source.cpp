#include "grader/glsl/source.h"

#include "grader/core/utf8.h"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace grader::glsl {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/// CRLF and lone CR become LF; every other byte is kept.
std::string normaliseLineEndings(std::string_view bytes) {
  std::string text;
  text.reserve(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] != '\r') {
      text += bytes[i];
      continue;
    }
    text += '\n';
    if (i + 1 < bytes.size() && bytes[i + 1] == '\n') ++i;
  }
  return text;
}

/// 1-based line of `offset` in LF-only text.
int lineAt(std::string_view text, std::size_t offset) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

/// Latin-1 (ISO-8859-1) to UTF-8: every byte is a code point.
std::string latin1ToUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    const auto byte = static_cast<std::uint8_t>(c);
    if (byte < 0x80) {
      out += c;
    } else {
      out += static_cast<char>(0xC0 | (byte >> 6));
      out += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return out;
}

}  // namespace

Result<PreparedSource> prepareSource(std::string_view bytes, const std::string& path) {
  if (bytes.size() > kMaxShaderBytes) {
    // The caller may have read only the limit and one byte more: the size is "over the limit", not a count.
    return fail(path + " is too large to be a shader (over the " + std::to_string(kMaxShaderBytes / 1024) +
                    " KB the grader accepts): hand in the shader source only",
                {path, 0, 0});
  }
  if (bytes.starts_with(kUtf8ByteOrderMark)) bytes.remove_prefix(kUtf8ByteOrderMark.size());
  if (bytes.empty()) return fail(path + " is empty: there is no shader to grade", {path, 0, 0});
  if (std::all_of(bytes.begin(), bytes.end(), isBlank)) {
    return fail(path + " holds only blank lines and spaces: there is no shader to grade", {path, 0, 0});
  }

  std::string text = normaliseLineEndings(bytes);
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    const int line = lineAt(text, nul);
    return fail(path + " is not a text file (it holds a NUL byte at line " + std::to_string(line) +
                    "): hand in the shader source, not a compiled or binary file",
                {path, line, 0});
  }
  PreparedSource prepared;
  if (const std::optional<std::size_t> bad = firstInvalidUtf8(text)) {
    const int line = lineAt(text, *bad);
    Diagnostic warning;
    warning.severity = Severity::Warning;
    warning.where = {path, line, 0};
    warning.message = path + " is not UTF-8 text (line " + std::to_string(line) +
                      " holds bytes that are not UTF-8): it was read as Latin-1";
    warning.hint = "save the file as UTF-8; accented letters belong in comments only";
    prepared.warnings.push_back(std::move(warning));
    text = latin1ToUtf8(text);
  }
  prepared.text = std::move(text);
  return prepared;
}

}  // namespace grader::glsl
