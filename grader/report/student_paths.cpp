#include "grader/report/student_paths.h"

#include <algorithm>
#include <string>
#include <vector>

namespace grader::report {
namespace {

constexpr const char* kYourSubmission = "your submission";

/// True when the character after a path may end it ("F: ...", "F (...)", "F.", "'F'").
bool endsPath(const std::string& text, std::size_t at) {
  if (at >= text.size()) return true;
  const char c = text[at];
  if (c == '.') return at + 1 >= text.size() || text[at + 1] == ' ' || text[at + 1] == '\n';
  return c == ' ' || c == '\t' || c == '\n' || c == '\'' || c == '"' || c == ')' || c == ',' || c == ';' ||
         c == ':';
}
bool startsPath(const std::string& text, std::size_t at) {
  if (at == 0) return true;
  const char c = text[at - 1];
  return c == ' ' || c == '\t' || c == '\n' || c == '\'' || c == '"' || c == '(' || c == '=';
}

std::string withoutFolders(std::string text, const std::vector<std::string>& folders) {
  for (const std::string& folder : folders) {
    std::string out;
    std::size_t at = 0;
    for (std::size_t found; (found = text.find(folder, at)) != std::string::npos;) {
      const std::size_t after = found + folder.size();
      if (!startsPath(text, found)) {
        out.append(text, at, after - at);
        at = after;
        continue;
      }
      out.append(text, at, found - at);
      if (after < text.size() && text[after] == '/') {
        at = after + 1;  // FOLDER/x -> x
      } else if (endsPath(text, after)) {
        out += kYourSubmission;
        at = after;
      } else {
        out += folder;
        at = after;
      }
    }
    out.append(text, at, std::string::npos);
    text = std::move(out);
  }
  return text;
}

void addFolder(std::vector<std::string>& folders, std::string folder) {
  while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
  // Only paths with a folder in them: a bare id ("12345") or "." is no machine's path.
  if (folder.find('/') == std::string::npos) return;
  if (std::find(folders.begin(), folders.end(), folder) == folders.end())
    folders.push_back(std::move(folder));
}

}  // namespace

pipeline::SubmissionResult relativeToSubmission(pipeline::SubmissionResult result) {
  std::vector<std::string> folders;
  const std::string shaderFile = result.shaderFile.generic_string();
  if (!result.shaderPath.empty() && shaderFile.size() > result.shaderPath.size() &&
      shaderFile.compare(shaderFile.size() - result.shaderPath.size(), result.shaderPath.size(),
                         result.shaderPath) == 0 &&
      shaderFile[shaderFile.size() - result.shaderPath.size() - 1] == '/')
    addFolder(folders, shaderFile.substr(0, shaderFile.size() - result.shaderPath.size() - 1));
  if (result.submission != shaderFile) addFolder(folders, result.submission);
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Severity::Error && d.where.line == 0 && d.where.file != result.shaderPath)
      addFolder(folders, d.where.file);
  if (folders.empty()) return result;
  // Longest first, so that a folder inside another is taken out whole.
  std::sort(folders.begin(), folders.end(),
            [](const std::string& a, const std::string& b) { return a.size() > b.size(); });

  result.summary = withoutFolders(result.summary, folders);
  for (score::CriterionResult& c : result.score.criteria)
    c.explanation = withoutFolders(c.explanation, folders);
  for (Diagnostic& d : result.diagnostics) {
    d.message = withoutFolders(d.message, folders);
    d.hint = withoutFolders(d.hint, folders);
    if (std::find(folders.begin(), folders.end(), d.where.file) != folders.end()) {
      d.where.file.clear();
    } else {
      d.where.file = withoutFolders(d.where.file, folders);
    }
  }
  for (const std::string& folder : folders)
    if (result.submission == folder) result.submission = kYourSubmission;
  result.submission = withoutFolders(result.submission, folders);
  return result;
}

}  // namespace grader::report
