#pragma once
/// The locate stage: find the vertex shader to grade in a submission (a folder, or a shader file given
/// directly), by the rubric's globs in order of preference and, among several matches, by what the
/// project's own sources load.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/core/outside_fault.h"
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

/// Where the vertex shader of a submission is, or why none was chosen: the student's doing (no file matches:
/// `notFound`), or not (a part of the submission could not be read: `unreadable`, the instructor's
/// permissions or the machine, never skipped into another file, since the part not read may hold the shader to
/// grade or the project source that names it).
struct Location {
  std::optional<LocatedShader> shader;
  Diagnostics notFound;                    ///< when neither shader nor unreadable: why, naming the globs
  std::optional<OutsideFault> unreadable;  ///< the paths that could not be read, first of all
};

/// Finds the vertex shader in `submission`. A regular file is taken as it is. In a folder:
/// 1. the first glob that matches any file decides the candidates;
/// 2. among several, a candidate the project's sources name wins: string literals passed to
///    compileSourceFile("...") or addShaderFromSourceFile(..., "..."), any other "...vert" literal, and
///    <file> entries of .qrc files, in the submission's *.cpp, *.h and *.qrc files (outside build folders;
///    files over 1 MiB skipped, at most 200 files read; comments ignored). A name is resolved against the
///    referencing file's folder, the submission's root, and by trailing path components, so
///    ":/shaders/x.vert" and "./shaders/x.vert" both name "Lab 3/shaders/x.vert". A loading call beats a
///    mere literal, which beats a .qrc entry; an exact resolution beats a trailing match;
/// 3. otherwise (and among equally named ones) a candidate outside build clutter (folders build*, debug,
///    release, .git, .qtc_clangd, CMakeFiles; files moc_*), then the shallowest, then the alphabetically
///    first.
/// With several candidates a note names the one taken, why, and the others. Symbolic links, macOS "._*"
/// files and __MACOSX folders are never candidates. Without a match, `notFound` names the folder and the globs
/// tried. A folder (or the submission itself) that cannot be listed, or a file that a glob matches or that
/// rule 2 would read (.cpp, .h, .qrc) that cannot be read, makes the answer `unreadable`.
Location findVertexShader(const std::filesystem::path& submission, const std::vector<std::string>& globs);

/// Finds the fragment shader of the fragment path, once `vertex` is found: the vertex shader's sibling of the
/// same name (.frag, .fs, .fsh) when a glob matches it (any, for a submission given as a file), else as
/// findVertexShader does with `globs` (the project's sources decide among several).
Location findFragmentShader(const std::filesystem::path& submission, const std::vector<std::string>& globs,
                            const LocatedShader& vertex);

/// findVertexShader as a Result: the shader, or the reason there is none (an unreadable part included).
Result<LocatedShader> locateVertexShader(const std::filesystem::path& submission,
                                         const std::vector<std::string>& globs);

/// A shader file a project's source names.
struct ShaderReference {
  enum class Kind {
    QrcEntry,  ///< a <file> entry of a Qt resource file
    Literal,   ///< a string literal ending in ".vert"
    LoadCall,  ///< a literal passed to compileSourceFile or addShaderFromSourceFile
  };
  Kind kind = Kind::Literal;
  std::string name;  ///< as written (escapes resolved): ":/shaders/basicLlumShader.vert"
  int line = 0;      ///< 1-based
};

/// The shader names in C++ source text (comments skipped), in order.
std::vector<ShaderReference> shaderReferencesInCpp(std::string_view source);
/// The <file> entries of a Qt resource file (.qrc), in order. Entries do not nest: a "<file" inside an
/// entry is part of its name.
std::vector<ShaderReference> shaderReferencesInQrc(std::string_view qrc);

}  // namespace grader::locate
