#include "grader/locate/locate.h"

#include <algorithm>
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

bool matchParts(const std::vector<std::string_view>& pattern, std::size_t p, const std::vector<std::string_view>& path,
                std::size_t t) {
  if (p == pattern.size()) return t == path.size();
  if (pattern[p] == "**") {
    for (std::size_t skip = t; skip <= path.size(); ++skip)
      if (matchParts(pattern, p + 1, path, skip)) return true;
    return false;
  }
  return t < path.size() && segmentMatch(pattern[p], path[t]) && matchParts(pattern, p + 1, path, t + 1);
}

bool ignored(const fs::path& relative) {
  for (const fs::path& part : relative) {
    const std::string name = part.string();
    if (name == "__MACOSX" || name.rfind("._", 0) == 0) return true;
  }
  return false;
}

}  // namespace

bool globMatch(std::string_view pattern, std::string_view path) {
  return matchParts(split(pattern), 0, split(path), 0);
}

Result<LocatedShader> locateVertexShader(const fs::path& submission, const std::vector<std::string>& globs) {
  std::error_code ec;
  const fs::file_status status = fs::status(submission, ec);
  if (ec || !fs::exists(status)) {
    return fail("no such file or folder: " + submission.string(), {submission.string(), 0, 0},
                "give the path of your .vert file or of your submission folder");
  }
  if (fs::is_regular_file(status)) return LocatedShader{submission, submission.filename().string(), {}};
  if (!fs::is_directory(status)) {
    return fail(submission.string() + " is neither a file nor a folder", {submission.string(), 0, 0});
  }

  std::vector<std::string> files;
  fs::recursive_directory_iterator it(submission, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec) || !it->is_regular_file(ec)) continue;
    const fs::path relative = fs::relative(it->path(), submission, ec);
    if (ec || ignored(relative)) continue;
    files.push_back(relative.generic_string());
  }
  if (ec) {
    return fail("cannot read the folder " + submission.string() + ": " + ec.message(), {submission.string(), 0, 0});
  }
  const auto depth = [](const std::string& p) { return std::count(p.begin(), p.end(), '/'); };
  std::sort(files.begin(), files.end(), [&](const std::string& a, const std::string& b) {
    return depth(a) != depth(b) ? depth(a) < depth(b) : a < b;
  });

  for (const std::string& glob : globs) {
    std::vector<std::string> matches;
    std::copy_if(files.begin(), files.end(), std::back_inserter(matches),
                 [&](const std::string& f) { return globMatch(glob, f); });
    if (matches.empty()) continue;
    LocatedShader located{submission / matches.front(), matches.front(), {}};
    if (matches.size() > 1) {
      std::string others;
      for (std::size_t i = 1; i < matches.size(); ++i) others += (i > 1 ? ", " : "") + matches[i];
      located.notes.push_back({Severity::Note, {matches.front(), 0, 0},
                               "several files match '" + glob + "': graded " + matches.front() +
                                   " (the shallowest); not graded: " + others,
                               ""});
    }
    return located;
  }
  std::string tried;
  for (const std::string& glob : globs) tried += (tried.empty() ? "" : ", ") + glob;
  return fail("no vertex shader found in " + submission.string() + " (looked for " + tried + ")",
              {submission.string(), 0, 0}, "hand in your vertex shader, e.g. shaders/basicLlumShader.vert");
}

}  // namespace grader::locate
