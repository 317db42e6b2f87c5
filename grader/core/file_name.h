#pragma once
/// Names from the outside world (folder names of a download, archive entries, Moodle's full names) as the
/// grader's outputs use them: one normalisation to valid UTF-8, used by every path that writes a name (so a
/// resumed run writes the bytes an uninterrupted one writes), and student ids as folder names that can neither
/// collide nor be too long.

#include <cstddef>
#include <string>
#include <string_view>

namespace grader {

/// Whether `text` is well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool isValidUtf8(std::string_view text);

/// `text` with every ill-formed UTF-8 sequence (its maximal subpart, as Unicode recommends) replaced by U+FFFD;
/// well-formed text is returned unchanged.
std::string validUtf8(std::string_view text);

/// The longest name safeFileName gives, in bytes: far below NAME_MAX (255), with room for the files inside.
constexpr std::size_t kMaxFileNameBytes = 120;

/// `name` as one file or folder name. Names that are safe as they are stay unchanged: non-empty valid UTF-8
/// of at most kMaxFileNameBytes bytes, without '/', '\\', control characters or a leading '.', and not ending
/// like the names this function makes. Every other name becomes its safe characters ('_' for the others),
/// cut to fit, then '~' and 12 hex digits of a hash of the whole name: "eva\x" -> "eva_x~1f0c3a9b2e44".
/// Different names give different file names (injective but for a 48-bit hash collision), and a name's file
/// name depends on nothing else (the same in every run, shard and merge).
std::string safeFileName(std::string_view name);

}  // namespace grader
