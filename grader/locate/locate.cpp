#include "grader/locate/locate.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

namespace grader::locate {
namespace {

namespace fs = std::filesystem;

/// Matches one path segment against one pattern segment ('*' and '?', no '/').
bool segmentMatch(std::string_view pattern, std::string_view text) {
  std::size_t p = 0, t = 0, starP = std::string_view::npos, starT = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      starP = p++;
      starT = t;
    } else if (starP != std::string_view::npos) {
      p = starP + 1;
      t = ++starT;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<std::string_view> split(std::string_view path) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    const std::size_t end = slash == std::string_view::npos ? path.size() : slash;
    if (end > start) parts.push_back(path.substr(start, end - start));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return parts;
}

/// Whether the pattern's parts match the path's. Dynamic programming over (pattern part, path part): each
/// '**' either matches no more parts or one more, so the cost is patterns x parts; trying every split of the
/// path between the '**' instead is exponential in their number ("**/**/**/.../x" against a deep path).
bool matchParts(const std::vector<std::string_view>& pattern, const std::vector<std::string_view>& path) {
  const std::size_t columns = path.size() + 1;
  // rest[p * columns + t]: pattern parts p.. match path parts t..
  std::vector<char> rest((pattern.size() + 1) * columns, 0);
  rest[pattern.size() * columns + path.size()] = 1;
  for (std::size_t p = pattern.size(); p-- > 0;) {
    for (std::size_t t = columns; t-- > 0;) {
      const bool more = t < path.size();
      rest[p * columns + t] = pattern[p] == "**"
                                  ? rest[(p + 1) * columns + t] || (more && rest[p * columns + t + 1])
                                  : more && rest[(p + 1) * columns + t + 1] && segmentMatch(pattern[p], path[t]);
    }
  }
  return rest[0] != 0;
}

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

/// Path parts split on '/' and '\\', without empty and "." parts (".." kept).
std::vector<std::string> components(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find_first_of("/\\", start);
    if (end == std::string_view::npos) end = path.size();
    const std::string_view part = path.substr(start, end - start);
    if (!part.empty() && part != ".") parts.emplace_back(part);
    start = end + 1;
  }
  return parts;
}

/// macOS metadata: never a candidate (it copies a real file's name, not its shader).
bool macMetadata(const fs::path& relative) {
  for (const fs::path& part : relative) {
    const std::string name = part.string();
    if (name == "__MACOSX" || name.rfind("._", 0) == 0) return true;
  }
  return false;
}

bool clutterFolder(std::string_view name) {
  const std::string lower = lowercase(name);
  return lower.starts_with("build") || lower == "debug" || lower == "release" || name == ".git" ||
         name == "__MACOSX" || name == ".qtc_clangd" || name == "CMakeFiles";
}

bool clutterFile(std::string_view name) {
  return name.starts_with("moc_") || name.starts_with("._");
}

/// A file a glob matched.
struct Candidate {
  std::string path;                ///< relative to the submission, generic
  std::vector<std::string> parts;  ///< its components
  bool clutter = false;            ///< inside build output or tool metadata
};

Candidate makeCandidate(const std::string& path) {
  Candidate candidate{path, components(path), false};
  for (std::size_t i = 0; i + 1 < candidate.parts.size(); ++i)
    candidate.clutter = candidate.clutter || clutterFolder(candidate.parts[i]);
  candidate.clutter = candidate.clutter || (!candidate.parts.empty() && clutterFile(candidate.parts.back()));
  return candidate;
}

/// Rule 3: outside clutter first, then the shallowest, then alphabetical.
bool likelier(const Candidate& a, const Candidate& b) {
  if (a.clutter != b.clutter) return !a.clutter;
  if (a.parts.size() != b.parts.size()) return a.parts.size() < b.parts.size();
  return a.path < b.path;
}

// ---------------------------------------------------------------------------------------------------------
// What the project's sources name.

constexpr std::uintmax_t kMaxSourceBytes = 1 << 20;  ///< larger sources are not read
constexpr std::size_t kMaxSourceFiles = 200;         ///< sources read per submission, shallowest first
constexpr std::size_t kMaxListedOthers = 10;         ///< "not graded: ..." names at most this many

bool isSourceFile(std::string_view path) {
  const std::string lower = lowercase(path);
  for (std::string_view extension : {".cpp", ".cc", ".cxx", ".h", ".hpp", ".qrc"})
    if (lower.ends_with(extension)) return true;
  return false;
}

struct ProjectReference {
  ShaderReference reference;
  std::string sourceFile;                 ///< relative to the submission, generic
  std::vector<std::string> sourceFolder;  ///< its folder's components
};

std::vector<ProjectReference> projectReferences(const fs::path& submission,
                                                const std::vector<std::string>& files) {
  std::vector<ProjectReference> references;
  std::size_t read = 0;
  for (const std::string& file : files) {
    if (read == kMaxSourceFiles) break;
    if (!isSourceFile(file) || makeCandidate(file).clutter) continue;
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(submission / file, ec);
    if (ec || size > kMaxSourceBytes) continue;
    ++read;
    std::ifstream in(submission / file, std::ios::binary);
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    std::vector<std::string> folder = components(file);
    folder.pop_back();
    const std::vector<ShaderReference> found =
        lowercase(file).ends_with(".qrc") ? shaderReferencesInQrc(text) : shaderReferencesInCpp(text);
    for (const ShaderReference& reference : found) references.push_back({reference, file, folder});
  }
  return references;
}

/// Lexically resolves ".." parts; empty when the path leaves its root.
std::vector<std::string> normalized(const std::vector<std::string>& parts) {
  std::vector<std::string> out;
  for (const std::string& part : parts) {
    if (part != "..") {
      out.push_back(part);
    } else if (out.empty()) {
      return {};
    } else {
      out.pop_back();
    }
  }
  return out;
}

/// How well a reference names a candidate; compared as (kind, resolution, common), higher is better.
struct ReferenceMatch {
  int kind = -1;           ///< ShaderReference::Kind; -1: no match
  int resolution = 0;      ///< 2: exact (from the referencing file's folder or the root); 1: trailing parts
  std::size_t common = 0;  ///< trailing parts in common
  const ProjectReference* by = nullptr;

  bool operator>(const ReferenceMatch& other) const {
    if (kind != other.kind) return kind > other.kind;
    if (resolution != other.resolution) return resolution > other.resolution;
    return common > other.common;
  }
};

ReferenceMatch matchReference(const ProjectReference& reference, const Candidate& candidate) {
  std::string_view name = reference.reference.name;
  if (name.starts_with("qrc:")) name.remove_prefix(4);
  if (name.starts_with(":")) name.remove_prefix(1);  // a Qt resource path: ":/shaders/x.vert"
  const bool absolute =
      name.starts_with("/") || name.starts_with("\\") || (name.size() > 1 && name[1] == ':');
  const std::vector<std::string> parts = components(name);
  if (parts.empty()) return {};
  ReferenceMatch match{static_cast<int>(reference.reference.kind), 0, 0, &reference};
  if (!absolute) {
    std::vector<std::string> fromSource = reference.sourceFolder;
    fromSource.insert(fromSource.end(), parts.begin(), parts.end());
    if (normalized(fromSource) == candidate.parts || normalized(parts) == candidate.parts) {
      match.resolution = 2;
      match.common = candidate.parts.size();
      return match;
    }
  }
  // Trailing parts, case-insensitively (students write on Windows and macOS): the name's parts end the
  // candidate's path, or (an absolute path from the student's machine) the candidate's path ends the name.
  std::vector<std::string> tail;
  std::copy_if(parts.begin(), parts.end(), std::back_inserter(tail),
               [](const std::string& p) { return p != ".."; });
  std::size_t common = 0;
  while (common < tail.size() && common < candidate.parts.size() &&
         lowercase(tail[tail.size() - 1 - common]) ==
             lowercase(candidate.parts[candidate.parts.size() - 1 - common]))
    ++common;
  if (common == 0 || (common != tail.size() && common != candidate.parts.size())) return {};
  match.resolution = 1;
  match.common = common;
  return match;
}

ReferenceMatch bestReference(const std::vector<ProjectReference>& references, const Candidate& candidate) {
  ReferenceMatch best;
  for (const ProjectReference& reference : references) {
    const ReferenceMatch match = matchReference(reference, candidate);
    if (match > best) best = match;
  }
  return best;
}

std::string why(const ReferenceMatch& match) {
  const char* verb = match.by->reference.kind == ShaderReference::Kind::LoadCall  ? " loads it"
                     : match.by->reference.kind == ShaderReference::Kind::Literal ? " names it"
                                                                                  : " lists it";
  return match.by->sourceFile + verb + " (line " + std::to_string(match.by->reference.line) + ")";
}

/// Rules 2 and 3 among several candidates; returns the note saying which was taken and why.
Diagnostic chooseAmong(std::vector<Candidate>& candidates, const std::string& glob,
                       const std::vector<ProjectReference>& references) {
  std::sort(candidates.begin(), candidates.end(), likelier);
  std::vector<ReferenceMatch> matches;
  for (const Candidate& candidate : candidates) matches.push_back(bestReference(references, candidate));
  std::size_t chosen = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i)
    if (matches[i] > matches[chosen]) chosen = i;  // ties keep the likelier (earlier) one

  std::string reason;
  const std::size_t runnerUp = chosen == 0 ? 1 : 0;
  if (matches[chosen].kind >= 0) {
    reason = why(matches[chosen]);
  } else if (!candidates[0].clutter && candidates[runnerUp].clutter) {
    reason = "the others lie in build or tool folders";
  } else if (candidates[0].parts.size() < candidates[runnerUp].parts.size()) {
    reason = "the shallowest of the files matching '" + glob + "'";
  } else {
    reason = "the first alphabetically of the shallowest files matching '" + glob + "'";
  }
  std::string others;
  std::size_t listed = 0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (i == chosen) continue;
    if (listed == kMaxListedOthers) {
      others += " and " + std::to_string(candidates.size() - 1 - listed) + " more";
      break;
    }
    others += (listed++ ? ", " : "") + candidates[i].path;
  }
  std::swap(candidates[0], candidates[chosen]);
  return {Severity::Note,
          {candidates[0].path, 0, 0},
          "graded " + candidates[0].path + ": " + reason + "; not graded: " + others,
          ""};
}

}  // namespace

bool globMatch(std::string_view pattern, std::string_view path) {
  return matchParts(split(pattern), split(path));
}

std::vector<ShaderReference> shaderReferencesInCpp(std::string_view s) {
  std::vector<ShaderReference> references;
  const auto identifierChar = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  };
  int line = 1;
  std::size_t statement = 0;  // where the current statement began: a load call's literals follow it there
  // Whether the statement names a load call before the current literal. Each literal searches only the text
  // after the one before it (backed up by a name's length less one), not the whole statement again: a long
  // statement of many literals would otherwise cost its length squared (a 1 MiB source: minutes).
  constexpr std::array<std::string_view, 2> kLoadCalls{"compileSourceFile", "addShaderFromSourceFile"};
  constexpr std::size_t kLongestLoadCall = std::max(kLoadCalls[0].size(), kLoadCalls[1].size());
  bool statementLoads = false;
  std::size_t searchedTo = 0;  // the statement's text before this was searched for kLoadCalls
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const char next = i + 1 < s.size() ? s[i + 1] : '\0';
    if (c == '\n') {
      ++line;
    } else if (c == '/' && next == '/') {
      i = s.find('\n', i);
      if (i == std::string_view::npos) break;
      --i;  // the newline is counted on the next turn
    } else if (c == '/' && next == '*') {
      const std::size_t end = s.find("*/", i + 2);
      const std::size_t stop = end == std::string_view::npos ? s.size() : end + 2;
      line += static_cast<int>(std::count(s.begin() + static_cast<std::ptrdiff_t>(i),
                                          s.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
      i = stop - 1;
    } else if (c == ';' || c == '{' || c == '}') {
      statement = i + 1;
      statementLoads = false;
    } else if (c == '\'') {
      if (i > 0 && identifierChar(s[i - 1])) continue;  // a digit separator: 1'000
      std::size_t j = i + 1;
      while (j < s.size() && s[j] != '\'' && s[j] != '\n') j += s[j] == '\\' ? 2 : 1;
      i = j < s.size() && s[j] == '\n' ? j - 1 : j;
    } else if (c == '"') {
      const std::size_t literalStart = i;
      const int literalLine = line;
      std::string text;
      if (i > 0 && s[i - 1] == 'R') {  // a raw string: R"delimiter( ... )delimiter"
        const std::size_t open = s.find('(', i + 1);
        if (open == std::string_view::npos) break;
        const std::string closing = ")" + std::string(s.substr(i + 1, open - i - 1)) + "\"";
        const std::size_t end = s.find(closing, open + 1);
        const std::size_t stop = end == std::string_view::npos ? s.size() : end;
        text = std::string(s.substr(open + 1, stop - open - 1));
        line += static_cast<int>(std::count(text.begin(), text.end(), '\n'));
        i = end == std::string_view::npos ? s.size() : end + closing.size() - 1;
      } else {
        std::size_t j = i + 1;
        for (; j < s.size() && s[j] != '"' && s[j] != '\n'; ++j) {
          if (s[j] == '\\' && j + 1 < s.size()) {
            ++j;
            text += s[j] == 'n' ? '\n' : s[j] == 't' ? '\t' : s[j];
          } else {
            text += s[j];
          }
        }
        i = j < s.size() && s[j] == '\n' ? j - 1 : j;
      }
      if (!statementLoads) {
        const std::size_t from = std::max(statement, searchedTo - std::min(searchedTo, kLongestLoadCall - 1));
        const std::string_view unsearched = s.substr(from, literalStart - from);
        for (std::string_view call : kLoadCalls)
          statementLoads = statementLoads || unsearched.find(call) != std::string_view::npos;
        searchedTo = literalStart;
      }
      if (statementLoads) {
        references.push_back({ShaderReference::Kind::LoadCall, text, literalLine});
      } else if (lowercase(text).ends_with(".vert")) {
        references.push_back({ShaderReference::Kind::Literal, text, literalLine});
      }
    }
  }
  return references;
}

std::vector<ShaderReference> shaderReferencesInQrc(std::string_view qrc) {
  std::vector<ShaderReference> references;
  // Linear in the text: an entry's "<file" inside another entry starts none, and lines are counted on from the
  // entry before (else "<file <file <file ...>" or many entries cost the text's length squared).
  constexpr std::string_view kClose = "</file>";
  int line = 1;
  std::size_t counted = 0;  // newlines before this are in `line`
  for (std::size_t at = qrc.find("<file"); at != std::string_view::npos;) {
    const char after = at + 5 < qrc.size() ? qrc[at + 5] : '\0';
    if (after != '>' && after != ' ' && after != '\t' && after != '\n' && after != '\r') {  // <files>
      at = qrc.find("<file", at + 1);
      continue;
    }
    const std::size_t open = qrc.find('>', at);
    const std::size_t close = qrc.find(kClose, at);
    if (open == std::string_view::npos || close == std::string_view::npos) break;  // no later entry ends
    if (close < open) {
      at = qrc.find("<file", at + 1);
      continue;
    }
    std::string_view name = qrc.substr(open + 1, close - open - 1);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.front()))) name.remove_prefix(1);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.remove_suffix(1);
    line += static_cast<int>(std::count(qrc.begin() + static_cast<std::ptrdiff_t>(counted),
                                        qrc.begin() + static_cast<std::ptrdiff_t>(open), '\n'));
    counted = open;
    if (!name.empty()) references.push_back({ShaderReference::Kind::QrcEntry, std::string(name), line});
    at = qrc.find("<file", close + kClose.size());
  }
  return references;
}

namespace {

/// One walk of a submission folder: its regular files, what a glob matches but cannot be graded (links, special
/// files), and what could not be read.
struct FolderWalk {
  std::vector<std::string> files;  ///< relative, generic
  Diagnostics skipped;
  struct Unreadable {
    std::string path;  ///< relative, generic; a folder ends with '/'
    int error = 0;
  };
  std::vector<Unreadable> unreadable;
};

bool matchesAny(const std::vector<std::string>& globs, const std::string& path) {
  return std::any_of(globs.begin(), globs.end(), [&](const std::string& g) { return globMatch(g, path); });
}

/// Walks `folder` (relative path `relative` inside the submission) without following links. Each folder's
/// names are read whole before going deeper, so a deep tree never holds many folders open.
void walkFolder(const fs::path& folder, const std::string& relative, const std::vector<std::string>& globs,
                FolderWalk& walk) {
  DIR* dir = ::opendir(folder.c_str());
  if (dir == nullptr) {
    walk.unreadable.push_back({relative.empty() ? "./" : relative + "/", errno});
    return;
  }
  std::vector<std::string> names;
  errno = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
    errno = 0;
  }
  const int listError = errno;
  ::closedir(dir);
  if (listError != 0) walk.unreadable.push_back({relative.empty() ? "./" : relative + "/", listError});
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const std::string path = relative.empty() ? name : relative + "/" + name;
    if (macMetadata(fs::path(path))) continue;
    const fs::path full = folder / name;
    struct stat info {};
    if (::lstat(full.c_str(), &info) != 0) {
      walk.unreadable.push_back({path, errno});
      continue;
    }
    if (S_ISDIR(info.st_mode)) {
      walkFolder(full, path, globs, walk);
    } else if (S_ISREG(info.st_mode)) {
      // A file the locator may read (a candidate, or a source naming one) must be readable; others do not matter.
      if ((matchesAny(globs, path) || isSourceFile(path)) && ::access(full.c_str(), R_OK) != 0 && errno != ENOENT) {
        walk.unreadable.push_back({path, errno});
        continue;
      }
      walk.files.push_back(path);
    } else if (matchesAny(globs, path)) {
      std::error_code linkError;
      const std::string reason =
          S_ISLNK(info.st_mode)
              ? "it is a symbolic link (to '" + fs::read_symlink(full, linkError).string() + "'): links are not followed"
              : "it is not a regular file (a device file, FIFO or socket)";
      walk.skipped.push_back({Severity::Warning, {path, 0, 0}, "ignored '" + path + "': " + reason,
                              "hand in the shader file itself"});
    }
  }
}

OutsideFault unreadableFault(const fs::path& submission, const std::vector<FolderWalk::Unreadable>& unreadable) {
  const FolderWalk::Unreadable& first = unreadable.front();
  const fs::path full = first.path == "./" ? submission : submission / first.path;
  std::string more;
  if (unreadable.size() > 1)
    more = " and " + std::to_string(unreadable.size() - 1) + (unreadable.size() == 2 ? " other path" : " other paths");
  return {FaultOrigin::Instructor,
          "cannot read " + full.string() + " (" + std::strerror(first.error) + ")" + more +
              ": the grader reads all of a submission to choose the shader it grades; give it read access (chmod -R "
              "a+rX '" + submission.string() + "'), then run again with --resume",
          "the grader could not read all of your files ('" + (first.path == "./" ? std::string(".") : first.path) +
              "'): this is a problem of the grading machine, not of your work, and it will be graded again"};
}

}  // namespace

Location findVertexShader(const fs::path& submission, const std::vector<std::string>& globs) {
  Location location;
  std::error_code ec;
  const fs::file_status status = fs::status(submission, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory) {
    location.unreadable = unreadableFault(submission, {{"./", ec.value()}});
    return location;
  }
  if (!fs::exists(status)) {
    location.notFound = fail("no such file or folder: " + submission.string(), {submission.string(), 0, 0},
                             "give the path of your .vert file or of your submission folder")
                            .diagnostics;
    return location;
  }
  if (fs::is_regular_file(status)) {
    location.shader = LocatedShader{submission, submission.filename().string(), {}};
    return location;
  }
  if (!fs::is_directory(status)) {
    location.notFound =
        fail(submission.string() + " is neither a file nor a folder", {submission.string(), 0, 0}).diagnostics;
    return location;
  }

  FolderWalk walk;
  walkFolder(submission, "", globs, walk);
  if (!walk.unreadable.empty()) {
    location.unreadable = unreadableFault(submission, walk.unreadable);
    return location;
  }
  std::vector<std::string>& files = walk.files;
  Diagnostics& skipped = walk.skipped;
  const auto depth = [](const std::string& p) { return std::count(p.begin(), p.end(), '/'); };
  std::sort(files.begin(), files.end(), [&](const std::string& a, const std::string& b) {
    return depth(a) != depth(b) ? depth(a) < depth(b) : a < b;
  });

  for (const std::string& glob : globs) {
    std::vector<Candidate> candidates;
    for (const std::string& file : files)
      if (globMatch(glob, file)) candidates.push_back(makeCandidate(file));
    if (candidates.empty()) continue;
    if (candidates.size() > 1) skipped.push_back(chooseAmong(candidates, glob, projectReferences(submission, files)));
    location.shader = LocatedShader{submission / candidates[0].path, candidates[0].path, skipped};
    return location;
  }
  std::string tried;
  for (const std::string& glob : globs) tried += (tried.empty() ? "" : ", ") + glob;
  Failure none = fail("no vertex shader found in " + submission.string() + " (looked for " + tried + ")",
                      {submission.string(), 0, 0}, "hand in your vertex shader, e.g. shaders/basicLlumShader.vert");
  if (!skipped.empty()) none.diagnostics.front().message += "; " + skipped.front().message;
  none.diagnostics.insert(none.diagnostics.end(), skipped.begin(), skipped.end());
  location.notFound = std::move(none.diagnostics);
  return location;
}

Location findFragmentShader(const fs::path& submission, const std::vector<std::string>& globs,
                            const LocatedShader& vertex) {
  Location location;
  // The vertex shader's own fragment shader: the same name with a fragment extension, in its folder.
  for (const char* extension : {".frag", ".fs", ".fsh"}) {
    fs::path sibling = vertex.file;
    sibling.replace_extension(extension);
    std::error_code ec;
    if (!fs::is_regular_file(fs::symlink_status(sibling, ec))) continue;
    std::string display = fs::path(vertex.displayPath).replace_extension(extension).generic_string();
    const bool wanted = fs::is_regular_file(submission, ec) ||
                        std::any_of(globs.begin(), globs.end(), [&](const std::string& g) { return globMatch(g, display); });
    if (!wanted) continue;
    location.shader = LocatedShader{sibling, display, {}};
    return location;
  }
  std::error_code ec;
  if (fs::is_regular_file(submission, ec)) {
    location.notFound = fail("no fragment shader beside " + submission.string() + " (looked for " +
                                 fs::path(submission).replace_extension(".frag").filename().string() + ")",
                             {submission.string(), 0, 0},
                             "this exercise computes the lighting in the fragment shader: give the submission folder, "
                             "or put the .frag beside the .vert with the same name")
                            .diagnostics;
    return location;
  }
  location = findVertexShader(submission, globs);
  if (location.shader || location.unreadable) return location;
  std::string tried;
  for (const std::string& glob : globs) tried += (tried.empty() ? "" : ", ") + glob;
  location.notFound = fail("no fragment shader found beside " + vertex.displayPath + " or elsewhere in the submission "
                           "(looked for " + tried + ")",
                           {vertex.displayPath, 0, 0},
                           "this exercise computes the lighting in the fragment shader: hand in your fragment shader "
                           "with your vertex shader, e.g. shaders/basicLlumShader.frag")
                          .diagnostics;
  return location;
}

Result<LocatedShader> locateVertexShader(const fs::path& submission, const std::vector<std::string>& globs) {
  Location location = findVertexShader(submission, globs);
  if (location.shader) return std::move(*location.shader);
  if (location.unreadable)
    return fail(location.unreadable->forInstructor, {submission.string(), 0, 0});
  return Failure{std::move(location.notFound)};
}

}  // namespace grader::locate
