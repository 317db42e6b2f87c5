#pragma once
/// Diagnostics: messages about a user's input (a shader, a rubric, a submission folder), with where they point.

#include <string>
#include <vector>

namespace grader {

enum class Severity { Error, Warning, Note };

const char* severityName(Severity severity);

/// A place in a file. Lines and columns are 1-based; 0 means "not known".
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// One message for a person: what is wrong (message) and, when we know it, what to do (hint).
struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation where;
  std::string message;
  std::string hint;
};

using Diagnostics = std::vector<Diagnostic>;

bool hasErrors(const Diagnostics& diagnostics);

/// "file:line:column: error: message" (line/column left out when unknown), the hint on a second line.
std::string formatDiagnostic(const Diagnostic& diagnostic);

}  // namespace grader
