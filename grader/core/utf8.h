#pragma once
/// UTF-8 well-formedness, one definition for whoever must agree on it (the worker reading a shader, the class
/// run deciding which shaders are the same).

#include <cstddef>
#include <optional>
#include <string_view>

namespace grader {

/// Offset of the first byte that does not start or continue a well-formed UTF-8 sequence (RFC 3629: no
/// overlong forms, no surrogates, nothing above U+10FFFF), or nullopt when the text is valid UTF-8.
std::optional<std::size_t> firstInvalidUtf8(std::string_view text);

}  // namespace grader
