#include "grader/glsl/info_log.h"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace grader::glsl {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

/// Trimmed, with every run of blanks made one space: glslang pads its messages ("'*' :  wrong operand").
std::string tidy(std::string_view text) {
  std::string out;
  for (char c : trim(text)) {
    if (isSpace(c)) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<std::string_view> splitLines(std::string_view log) {
  std::vector<std::string_view> lines;
  while (!log.empty()) {
    const std::size_t end = log.find('\n');
    lines.push_back(log.substr(0, end));
    if (end == std::string_view::npos) break;
    log.remove_prefix(end + 1);
  }
  return lines;
}

/// Reads the decimal number at the front of `text` and removes it; nullopt (text untouched) if none.
/// Takes a run of digits from the front of `text`. Every digit is consumed (a `#line 2000000000` makes
/// ten-digit lines); the value saturates at INT_MAX rather than overflow.
std::optional<int> takeNumber(std::string_view& text) {
  std::size_t digits = 0;
  long long value = 0;
  while (digits < text.size() && isDigit(text[digits])) {
    value = std::min<long long>(value * 10 + (text[digits] - '0'), std::numeric_limits<int>::max());
    ++digits;
  }
  if (digits == 0) return std::nullopt;
  text.remove_prefix(digits);
  return static_cast<int>(value);
}

bool takePrefix(std::string_view& text, std::string_view prefix) {
  if (!text.starts_with(prefix)) return false;
  text.remove_prefix(prefix.size());
  return true;
}

/// Appends a further line of a message; `separator` goes between items of a list (not after a ':').
void appendContinuation(Diagnostic& previous, std::string_view continuation, std::string_view separator) {
  const std::string more = tidy(continuation);
  if (more.empty()) return;
  if (!previous.message.empty()) previous.message += previous.message.back() == ':' ? " " : separator;
  previous.message += more;
}

// ---- glslang ------------------------------------------------------------------------------------------

struct GlslangPrefix {
  std::string_view text;
  Severity severity;
};

constexpr std::array<GlslangPrefix, 5> kGlslangPrefixes{{{"ERROR: ", Severity::Error},
                                                         {"WARNING: ", Severity::Warning},
                                                         {"NOTE: ", Severity::Note},
                                                         {"INTERNAL ERROR: ", Severity::Error},
                                                         {"UNIMPLEMENTED: ", Severity::Error}}};

/// "3 compilation errors.  No code generated." and "compilation terminated" say nothing of their own.
bool isGlslangSummary(std::string_view body) {
  std::string_view rest = body;
  if (takeNumber(rest) && takePrefix(rest, " compilation error")) return true;
  return body.find("compilation terminated") != std::string_view::npos;
}

/// Removes "<name>:<line>: " from the front of `body` and returns the line. The name is the file we gave
/// glslang, a string number ("0"), or any other name without blanks; a body without one is left alone.
std::optional<int> takeGlslangLocation(std::string_view& body, std::string_view file) {
  std::string_view rest = body;
  if (!file.empty() && rest.starts_with(file) && rest.substr(file.size()).starts_with(":")) {
    rest.remove_prefix(file.size() + 1);
  } else {
    const std::size_t colon = rest.find(':');
    if (colon == 0 || colon == std::string_view::npos) return std::nullopt;
    const std::string_view name = rest.substr(0, colon);
    if (name.find(' ') != std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
  const std::optional<int> line = takeNumber(rest);
  if (!line || !takePrefix(rest, ":")) return std::nullopt;
  body = rest;
  return line;
}

/// glslang writes "'' : " in front of messages that have no token to show (syntax errors).
std::string glslangMessage(std::string_view body) {
  std::string message = tidy(body);
  if (message.starts_with("'' : ")) message.erase(0, 5);
  return message;
}

// ---- Mesa ---------------------------------------------------------------------------------------------

struct MesaSeverity {
  std::string_view phrase;  // what Mesa writes before ": "
  Severity severity;
};

constexpr std::array<MesaSeverity, 5> kMesaSeverities{{{"error", Severity::Error},
                                                       {"warning", Severity::Warning},
                                                       {"preprocessor error", Severity::Error},
                                                       {"preprocessor warning", Severity::Warning},
                                                       {"note", Severity::Note}}};

/// Removes "<string>:<line>(<column>): " from the front of `text`; returns {line, column}.
std::optional<std::pair<int, int>> takeMesaLocation(std::string_view& text) {
  std::string_view rest = text;
  if (!takeNumber(rest) || !takePrefix(rest, ":")) return std::nullopt;
  const std::optional<int> line = takeNumber(rest);
  if (!line || !takePrefix(rest, "(")) return std::nullopt;
  const std::optional<int> column = takeNumber(rest);
  if (!column || !takePrefix(rest, "): ")) return std::nullopt;
  text = rest;
  return std::pair{*line, *column};
}

std::optional<Severity> takeMesaSeverity(std::string_view& text) {
  for (const MesaSeverity& candidate : kMesaSeverities) {
    std::string_view rest = text;
    if (takePrefix(rest, candidate.phrase) && takePrefix(rest, ":")) {
      text = rest;
      return candidate.severity;
    }
  }
  return std::nullopt;
}

}  // namespace

Diagnostics parseGlslangLog(std::string_view log, const std::string& file) {
  Diagnostics diagnostics;
  for (std::string_view rawLine : splitLines(log)) {
    const std::string_view line = trim(rawLine);
    if (line.empty()) continue;
    std::optional<Severity> severity;
    std::string_view body = line;
    for (const GlslangPrefix& prefix : kGlslangPrefixes) {
      if (takePrefix(body, prefix.text)) {
        severity = prefix.severity;
        break;
      }
    }
    if (!severity) {
      // A line of a multi-line message (linker type mismatches) belongs to the diagnostic before it.
      if (!diagnostics.empty()) appendContinuation(diagnostics.back(), line, " ");
      continue;
    }
    if (isGlslangSummary(body)) continue;
    Diagnostic diagnostic;
    diagnostic.severity = *severity;
    diagnostic.where.file = file;
    diagnostic.where.line = takeGlslangLocation(body, file).value_or(0);
    diagnostic.message = glslangMessage(body);
    diagnostics.push_back(std::move(diagnostic));
  }
  return diagnostics;
}

Diagnostics parseMesaLog(std::string_view log, const std::string& file) {
  Diagnostics diagnostics;
  for (std::string_view rawLine : splitLines(log)) {
    std::string_view rest = trim(rawLine);
    if (rest.empty()) continue;
    const std::optional<std::pair<int, int>> location = takeMesaLocation(rest);
    const std::optional<Severity> severity = takeMesaSeverity(rest);
    if (!severity) {
      if (!diagnostics.empty()) appendContinuation(diagnostics.back(), rest, " ");
      continue;
    }
    const int line = location ? location->first : 0;
    // Mesa lists overload candidates as indented messages at the same place: "error:    vec3 f(vec3)".
    const bool isIndented = rest.starts_with("  ");
    if (isIndented && !diagnostics.empty() && diagnostics.back().where.line == line &&
        diagnostics.back().severity == *severity) {
      appendContinuation(diagnostics.back(), rest, ", ");
      continue;
    }
    Diagnostic diagnostic;
    diagnostic.severity = *severity;
    diagnostic.where = {file, line, location ? location->second : 0};
    diagnostic.message = tidy(rest);
    diagnostics.push_back(std::move(diagnostic));
  }
  return diagnostics;
}

}  // namespace grader::glsl
