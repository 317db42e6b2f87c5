// Fuzz target: the locate stage. The input is text:
//   lines before the first "--- " line are globs (at most kMaxGlobs);
//   each "--- <path>" line starts a file (at most kMaxFiles) holding the lines up to the next "--- " line.
// Every glob is matched against every path and glob (globMatch); every file's text is scanned as C++ and as
// a .qrc (shaderReferencesInCpp, shaderReferencesInQrc); then the files are written under a per-process
// temporary folder and locateVertexShader looks for the shader in it with the globs (the default rubric's
// when there are none), and is given the first file directly. The folder is emptied on every input.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "grader/locate/locate.h"
#include "tests/fuzz/fuzz_temp_folder.h"

namespace {

namespace fs = std::filesystem;
using namespace grader;

constexpr std::size_t kMaxGlobs = 8;
constexpr std::size_t kMaxFiles = 8;
constexpr std::size_t kMaxFolderDepth = 6;     ///< path parts kept when a file is written
constexpr std::size_t kMaxPartLength = 64;     ///< bytes of a path part kept when a file is written
constexpr std::string_view kFileMarker = "--- ";

struct FuzzFile {
  std::string path;  ///< as the input gives it (for globMatch)
  std::string text;
};

struct FuzzTree {
  std::vector<std::string> globs;
  std::vector<FuzzFile> files;
};

FuzzTree parseInput(std::string_view input) {
  FuzzTree tree;
  while (!input.empty()) {
    const std::size_t end = input.find('\n');
    const std::string_view line = input.substr(0, end);
    input.remove_prefix(end == std::string_view::npos ? input.size() : end + 1);
    if (line.starts_with(kFileMarker)) {
      if (tree.files.size() == kMaxFiles) break;
      tree.files.push_back({std::string(line.substr(kFileMarker.size())), {}});
    } else if (!tree.files.empty()) {
      tree.files.back().text.append(line).append("\n");
    } else if (tree.globs.size() < kMaxGlobs) {
      tree.globs.emplace_back(line);
    }
  }
  return tree;
}

/// The relative path a fuzzed name is written at: no empty, "." or ".." parts, no NUL, bounded.
fs::path safeRelativePath(std::string_view name) {
  fs::path out;
  std::size_t depth = 0;
  while (!name.empty() && depth < kMaxFolderDepth) {
    const std::size_t slash = name.find('/');
    std::string part(name.substr(0, std::min(slash, kMaxPartLength)));
    name.remove_prefix(slash == std::string_view::npos ? name.size() : slash + 1);
    for (char& c : part)
      if (c == '\0') c = '_';
    if (part.empty() || part == "." || part == "..") continue;
    out /= part;
    ++depth;
  }
  return out;
}

void checkReferences(const std::vector<locate::ShaderReference>& references) {
  for (const locate::ShaderReference& reference : references)
    if (reference.line < 1) std::abort();  // lines are 1-based
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ProcessTempFolder kFolder("locate");
  const FuzzTree tree = parseInput(std::string_view(reinterpret_cast<const char*>(data), size));

  for (const std::string& glob : tree.globs) {
    for (const FuzzFile& file : tree.files) (void)locate::globMatch(glob, file.path);
    for (const std::string& other : tree.globs) (void)locate::globMatch(glob, other);
  }
  for (const FuzzFile& file : tree.files) {
    checkReferences(locate::shaderReferencesInCpp(file.text));
    checkReferences(locate::shaderReferencesInQrc(file.text));
  }

  const fs::path& root = kFolder.fresh();
  fs::path firstFile;
  for (const FuzzFile& file : tree.files) {
    const fs::path relative = safeRelativePath(file.path);
    if (relative.empty()) continue;
    std::error_code ec;
    fs::create_directories((root / relative).parent_path(), ec);
    if (ec) continue;  // a file of an earlier entry stands where a folder should be
    std::ofstream out(root / relative, std::ios::binary);
    if (!out) continue;
    out << file.text;
    if (firstFile.empty()) firstFile = root / relative;
  }
  const std::vector<std::string> globs =
      tree.globs.empty() ? std::vector<std::string>{"**/shaders/basicLlumShader.vert", "**/*.vert"} : tree.globs;
  const Result<locate::LocatedShader> located = locate::locateVertexShader(root, globs);
  if (located.ok()) {
    std::error_code ec;
    if (!fs::is_regular_file(located->file, ec) || located->displayPath.empty()) std::abort();
  }
  if (!firstFile.empty()) (void)locate::locateVertexShader(firstFile, globs);
  kFolder.fresh();
  return 0;
}
