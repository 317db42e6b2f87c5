#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "grader/report/feedback_text.h"
#include "grader/report/formats.h"

namespace grader::report {
namespace {

/// GitHub shows an annotation without a known line on the file's first line.
constexpr int kLineOfFileAnnotation = 1;

std::string annotation(const char* command, const std::string& file, int line, const std::string& title,
                       const std::string& message) {
  return fmt::format("::{} file={},line={},title={}::{}\n", command, githubEscapeProperty(file),
                     line > 0 ? line : kLineOfFileAnnotation, githubEscapeProperty(title),
                     githubEscapeData(message));
}

const char* annotationCommand(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "notice";
  }
  return "error";
}

/// The faults of the best matches of the colours and of gl_Position, each once.
std::vector<model::FaultId> diagnosedFaults(const pipeline::SubmissionResult& result) {
  std::vector<model::FaultId> faults;
  if (!result.diagnosis) return faults;
  for (const diagnose::OutputDiagnosis* output : {&result.diagnosis->colour, &result.diagnosis->position}) {
    if (!output->explained()) continue;
    for (const model::FaultId fault : output->matches.front().faults.list())
      if (std::find(faults.begin(), faults.end(), fault) == faults.end()) faults.push_back(fault);
  }
  return faults;
}

std::string verdictLine(const pipeline::SubmissionResult& result) {
  return fmt::format("{}: {} / {} points", pipeline::verdictName(result.verdict),
                     feedback::points(result.score.points), feedback::points(result.score.maxPoints));
}

/// A fence for a code block holding `text`: more backticks than the longest run in it.
std::string fenceFor(const std::string& text) {
  std::size_t longest = 0, run = 0;
  for (const char c : text) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return std::string(std::max<std::size_t>(3, longest + 1), '`');
}

std::string codeBlock(const std::string& language, const std::string& code) {
  std::string clean;
  for (const char c : feedback::validUtf8(code))
    if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') clean += c;
  const std::string fence = fenceFor(clean);
  return fence + language + "\n" + clean + "\n" + fence + "\n";
}

/// "`text`" for inline code: a backtick run longer than any inside, padded when the text touches one. In a
/// table cell (`inTable`) a '|' is escaped: GitHub splits cells on it even inside code.
std::string inlineCode(const std::string& text, bool inTable = false) {
  std::string clean;
  for (const char c : feedback::validUtf8(text)) {
    if (inTable && c == '|') clean += '\\';
    clean += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
  }
  std::size_t longest = 0, run = 0;
  for (const char c : clean) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  const std::string ticks(longest + 1, '`');
  const bool pad = !clean.empty() && (clean.front() == '`' || clean.back() == '`');
  return ticks + (pad ? " " : "") + clean + (pad ? " " : "") + ticks;
}

std::string diagnosisMarkdown(const diagnose::OutputDiagnosis& output, const char* what,
                              const pipeline::SubmissionResult& result, const ReportContext& context,
                              const std::string& source, const std::string& path) {
  if (output.correct()) return "";
  if (!output.explained()) {
    std::string out = fmt::format(
        "- **Unexplained:** no fault of the error model, alone or with another, explains your shader's {}.\n", what);
    if (output.localisation) out += "  " + markdownEscape(diagnose::describe(*output.localisation, context.language)) + "\n";
    return out;
  }
  std::string out;
  if (output.ambiguous()) {
    out += fmt::format("The scenarios cannot tell these apart; your shader's {} fit each of:\n\n", what);
    for (const diagnose::FaultMatch& m : output.matches)
      out += "- " + markdownEscape(faultTitles(m.faults, context)) + "\n";
    out += "\n";
  }
  for (const model::FaultId fault : output.matches.front().faults.list()) {
    const diagnose::FaultText& text = context.catalogue.entry(fault).text(context.language);
    out += fmt::format("#### {} ({})\n\n", markdownEscape(text.title),
                       inlineCode(std::string(model::faultKey(fault))));
    out += markdownEscape(text.explanation) + "\n\n";
    out += "**" + markdownEscape(diagnose::reportWords(context.language).fix) + ":** " +
           markdownEscape(text.fix) + "\n\n";
    if (const auto line = result.faultLines.find(fault); line != result.faultLines.end()) {
      const bool inShader = line->second.file == result.shaderPath;
      out += "At " + inlineCode(fmt::format("{}:{}", inShader ? path : line->second.file, line->second.line)) + ":\n\n";
      const std::string quoted = inShader ? feedback::sourceLine(source, line->second.line) : "";
      if (!quoted.empty()) out += codeBlock("glsl", fmt::format("{:>4} | {}", line->second.line, quoted)) + "\n";
    }
  }
  return out;
}

/// True when the submission is the shader file itself (locate takes a file as it is: shaderFile ==
/// submission).
bool submissionIsFile(const pipeline::SubmissionResult& result) {
  return result.shaderFile == std::filesystem::path(result.submission);
}

/// `file` (relative to the submission folder) as a path relative to the repository.
std::string repositoryPath(const pipeline::SubmissionResult& result, const std::string& file,
                           const GithubOptions& options) {
  namespace fs = std::filesystem;
  fs::path path = file.empty() || submissionIsFile(result) ? fs::path(result.submission)
                                                           : fs::path(result.submission) / file;
  if (!options.pathPrefix.empty()) path = fs::path(options.pathPrefix) / path;
  const std::string text = path.lexically_normal().generic_string();
  return text.empty() ? "." : text;
}

}  // namespace

std::string githubEscapeData(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '%':
        out += "%25";
        break;
      case '\r':
        out += "%0D";
        break;
      case '\n':
        out += "%0A";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string githubEscapeProperty(const std::string& text) {
  std::string out;
  for (const char c : githubEscapeData(text)) {
    switch (c) {
      case ':':
        out += "%3A";
        break;
      case ',':
        out += "%2C";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string markdownEscape(const std::string& text) {
  // Characters that mean something anywhere in a line (GitHub's $ starts maths). Those that only do at the
  // start of a line (- + = and the "." or ")" of "1." "1)") are escaped there.
  static const std::string kSpecial = "\\`*_[]<>|~&!$#";
  std::string out;
  bool lineStart = true;    // nothing but spaces written yet
  bool digitsOnly = false;  // and since then only digits
  for (const char c : feedback::validUtf8(text)) {
    if (c == '\n' || c == '\r' || c == '\t') {
      out += ' ';
      continue;
    }
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) continue;
    const bool leading =
        (lineStart && (c == '-' || c == '+' || c == '=')) || (digitsOnly && (c == '.' || c == ')'));
    if (leading || kSpecial.find(c) != std::string::npos) out += '\\';
    out += c;
    const bool digit = c >= '0' && c <= '9';
    digitsOnly = (lineStart || digitsOnly) && digit;
    lineStart = lineStart && c == ' ';
  }
  return out;
}

std::string githubAnnotationPath(const pipeline::SubmissionResult& result, const GithubOptions& options) {
  return repositoryPath(result, result.shaderPath, options);
}

std::string githubAnnotations(const pipeline::SubmissionResult& result, const ReportContext& context,
                              const GithubOptions& options) {
  const std::string path = githubAnnotationPath(result, options);
  std::string out;
  for (const Diagnostic& d : result.diagnostics) {
    // Diagnostics about the shader are reported against it; a diagnostic about another file (a project file
    // that names the shader) keeps its own file, relative to the submission like the shader's path.
    const bool aboutShader =
        d.where.file.empty() || d.where.file == result.shaderPath || d.where.file == result.submission;
    const std::string file = aboutShader ? path : repositoryPath(result, d.where.file, options);
    std::string message = d.message;
    if (!d.hint.empty()) message += "\nhint: " + d.hint;
    out += annotation(annotationCommand(d.severity), file, d.where.line,
                      std::string("shader-grader: ") + severityName(d.severity), message);
  }
  for (const model::FaultId fault : diagnosedFaults(result)) {
    const diagnose::FaultText& text = context.catalogue.entry(fault).text(context.language);
    const auto line = result.faultLines.find(fault);
    const bool known = line != result.faultLines.end();
    const std::string file =
        !known || line->second.file == result.shaderPath ? path : repositoryPath(result, line->second.file, options);
    out +=
        annotation("error", file, known ? line->second.line : 0, text.title,
                   text.explanation + "\n" + diagnose::reportWords(context.language).fix + ": " + text.fix);
  }
  std::string message = result.summary;
  for (const score::CriterionResult& c : result.score.criteria)
    if (!c.passed)
      message += fmt::format("\nFAIL {} ({} / {}): {}", c.id, feedback::points(c.points),
                             feedback::points(c.maxPoints), c.title);
  out += annotation("notice", path, 0, "shader-grader: " + verdictLine(result), message);
  return out;
}

std::string githubStepSummary(const pipeline::SubmissionResult& result, const ReportContext& context,
                              const std::string& source, const GithubOptions& options) {
  const std::string path = githubAnnotationPath(result, options);
  const bool passed = result.verdict == pipeline::Verdict::Passed;
  std::string out = "## shader-grader: " + inlineCode(path) + "\n\n";
  out += fmt::format("**Verdict:** {} {}: {}\n\n", passed ? "\u2705" : "\u274C",
                     pipeline::verdictName(result.verdict), markdownEscape(result.summary));
  out += fmt::format("**Score:** {} / {}\n\n", feedback::points(result.score.points),
                     feedback::points(result.score.maxPoints));
  out +=
      "**Rubric:** " + markdownEscape(context.rubric.title) + " (" + inlineCode(context.rubric.id) + ")\n\n";

  if (!result.score.criteria.empty()) {
    out += "| | Criterion | Points | Explanation |\n|---|---|---|---|\n";
    for (const score::CriterionResult& c : result.score.criteria) {
      // A shader that did not run fails every criterion for the one reason the verdict line gives.
      std::string explanation = c.explanation == result.summary ? "" : markdownEscape(c.explanation);
      for (const auto& [fault, deducted] : c.deductions)
        explanation += (explanation.empty() ? "\\-" : "<br>\\-") + feedback::points(deducted) + ": " +
                       markdownEscape(context.catalogue.entry(fault).text(context.language).title);
      out += fmt::format("| {} | {} {} | {} / {} | {} |\n", c.passed ? "\u2705" : "\u274C",
                         inlineCode(c.id, true), markdownEscape(c.title), feedback::points(c.points),
                         feedback::points(c.maxPoints), explanation);
    }
    out += "\n";
  }

  std::string terms;
  for (const diagnose::TermCheck& t : result.terms) {
    if (t.verdict == diagnose::TermVerdict::NotChecked) continue;
    terms +=
        (terms.empty() ? "" : ", ") + markdownEscape(t.term) + " " + diagnose::termVerdictName(t.verdict);
  }
  if (!terms.empty()) out += "**Terms:** " + terms + "\n\n";

  if (result.diagnosis) {
    const std::string diagnosis =
        diagnosisMarkdown(result.diagnosis->colour, "colours", result, context, source, path) +
        diagnosisMarkdown(result.diagnosis->position, "gl_Position", result, context, source, path);
    if (!diagnosis.empty()) out += "### Diagnosis\n\n" + diagnosis;
  }

  std::string checks;
  for (const diagnose::MetamorphicCheck& c : result.checks)
    if (c.applicable && !c.holds)
      checks += "- " + markdownEscape(c.explanation) + " (in " + inlineCode(c.scenario) + ")\n";
  if (!checks.empty()) out += "### Checks that fail\n\n" + checks + "\n";

  if (!result.diagnostics.empty()) {
    out += "### Messages\n\n";
    for (const Diagnostic& d : result.diagnostics) {
      const std::string where = d.where.line > 0 ? fmt::format("{}:{}", path, d.where.line) : path;
      out += fmt::format("- **{}** at {}: {}", severityName(d.severity), inlineCode(where),
                         markdownEscape(d.message));
      // A backslash at the end of a line: a hard line break in the list item.
      out += d.hint.empty() ? "\n" : "\\\n  *hint:* " + markdownEscape(d.hint) + "\n";
      const std::string quoted = feedback::quotesShader(d, result) ? feedback::sourceLine(source, d.where.line) : "";
      if (!quoted.empty()) {
        out += "\n";
        // Indented under the list item.
        const std::string block = codeBlock("glsl", fmt::format("{:>4} | {}", d.where.line, quoted));
        std::size_t start = 0;
        while (start < block.size()) {
          const std::size_t end = block.find('\n', start);
          out += "  " + block.substr(start, end - start) + "\n";
          start = end + 1;
        }
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace grader::report
