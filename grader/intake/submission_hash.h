#pragma once
/// Content hashes (XXH3-128, 32 lowercase hex digits) of submissions and of other inputs, for caching and
/// for spotting identical hand-ins.

#include <filesystem>
#include <string>
#include <string_view>

namespace grader::intake {

/// A content hash of a submission's folder: XXH3-128 over every regular file's path relative to `folder`
/// (generic form, '/'-separated, sorted bytewise) and bytes; symbolic links are neither followed nor
/// hashed. Same files, same hash, wherever the folder is. A file that cannot be read counts as its path
/// with an "unreadable" marker; a folder that does not exist hashes as an empty one.
std::string hashSubmissionFolder(const std::filesystem::path& folder);

/// XXH3-128 of a byte string, 32 lowercase hex digits (xxhsum -H2's canonical form).
std::string hashBytes(std::string_view bytes);

}  // namespace grader::intake
