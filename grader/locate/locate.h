#pragma once
/// The locate stage: find the vertex shader to grade in a submission (a folder, or a shader file given
/// directly), by the rubric's globs in order of preference. Reads no file contents.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "grader/core/result.h"

namespace grader::locate {

/// Glob match on '/'-separated relative paths: '*' and '?' stay within one path segment, '**' spans any
/// number of segments (including none), so "**/shaders/*.vert" matches "shaders/a.vert" and "p/shaders/a.vert".
bool globMatch(std::string_view pattern, std::string_view path);

struct LocatedShader {
  std::filesystem::path file;  ///< the file to read
  std::string displayPath;     ///< relative to the submission folder (or the file's name): for messages
  Diagnostics notes;           ///< e.g. which of several candidates was taken and why
};

/// Finds the vertex shader in `submission`. A regular file is taken as it is. In a folder, the first glob
/// that matches any file wins; among several matches of one glob the shallowest path wins (then the
/// alphabetically first), and a note names the others. Symbolic links, macOS "._*" files and __MACOSX
/// folders are ignored. Fails with a message naming the folder and the globs tried.
Result<LocatedShader> locateVertexShader(const std::filesystem::path& submission,
                                         const std::vector<std::string>& globs);

}  // namespace grader::locate
