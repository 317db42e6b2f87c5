#include "grader/report/feedback_text.h"

#include <fmt/format.h>

#include <sstream>

namespace grader::report::feedback {

std::string points(double value) {
  return fmt::format("{:g}", value);
}

bool quotesShader(const Diagnostic& d, const pipeline::SubmissionResult& result) {
  return d.where.file.empty() || d.where.file == result.shaderPath;
}

std::string sourceLine(const std::string& source, int line) {
  if (line <= 0) return "";
  std::istringstream in(source);
  std::string text;
  for (int i = 1; std::getline(in, text); ++i)
    if (i == line) return text;
  return "";
}

std::string validUtf8(const std::string& text) {
  static const std::string kReplacement = "\xEF\xBF\xBD";
  std::string out;
  out.reserve(text.size());
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = byte(i);
    if (lead < 0x80) {
      out += static_cast<char>(lead);
      ++i;
      continue;
    }
    // Length and smallest code point of the sequence `lead` starts; 0: not a lead byte.
    const std::size_t length = lead >= 0xC2 && lead <= 0xDF   ? 2
                               : lead >= 0xE0 && lead <= 0xEF ? 3
                               : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                              : 0;
    bool ok = length != 0 && i + length <= text.size();
    char32_t code = length == 2 ? lead & 0x1Fu : length == 3 ? lead & 0x0Fu : lead & 0x07u;
    for (std::size_t k = 1; ok && k < length; ++k) {
      ok = (byte(i + k) & 0xC0u) == 0x80u;
      code = (code << 6) | (byte(i + k) & 0x3Fu);
    }
    const char32_t smallest = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    ok = ok && code >= smallest && code <= 0x10FFFF && !(code >= 0xD800 && code <= 0xDFFF);
    if (ok) {
      out.append(text, i, length);
      i += length;
    } else {
      out += kReplacement;
      ++i;  // resynchronise on the next byte
    }
  }
  return out;
}

std::string diagnosisText(const diagnose::OutputDiagnosis& output, const char* what,
                          const pipeline::SubmissionResult& result, const ReportContext& context,
                          const std::string& source) {
  if (output.correct()) return "";
  if (!output.explained()) {
    std::string out = fmt::format(
        "  unexplained: no fault of the error model, alone or with another, explains your shader's {}\n", what);
    if (output.localisation) out += "    " + diagnose::describe(*output.localisation, context.language) + "\n";
    return out;
  }
  std::string out;
  if (output.ambiguous()) {
    out += fmt::format("  the scenarios cannot tell these apart; your shader's {} fit each of:\n", what);
    for (const diagnose::FaultMatch& m : output.matches)
      out += "    - " + faultTitles(m.faults, context) + "\n";
  }
  for (const model::FaultId fault : output.matches.front().faults.list()) {
    const diagnose::FaultText& text = context.catalogue.entry(fault).text(context.language);
    out += fmt::format("  {} [{}]\n", text.title, model::faultKey(fault));
    out += "      " + text.explanation + "\n";
    out += std::string("      ") + diagnose::reportWords(context.language).fix + ": " + text.fix + "\n";
    if (const auto line = result.faultLines.find(fault); line != result.faultLines.end()) {
      out += fmt::format("      at {}:{}\n", line->second.file, line->second.line);
      const std::string quoted = line->second.file == result.shaderPath ? sourceLine(source, line->second.line) : "";
      if (!quoted.empty()) out += fmt::format("      {:>4} | {}\n", line->second.line, quoted);
    }
  }
  return out;
}

std::string findingsText(const pipeline::SubmissionResult& result, const ReportContext& context,
                         const std::string& source) {
  std::string out;
  const auto section = [&out](const std::string& text) {
    if (text.empty()) return;
    if (!out.empty()) out += "\n";
    out += text;
  };

  std::string terms;
  for (const diagnose::TermCheck& t : result.terms) {
    if (t.verdict == diagnose::TermVerdict::NotChecked) continue;
    terms += (terms.empty() ? "" : ", ") + t.term + " " + diagnose::termVerdictName(t.verdict);
  }
  if (!terms.empty()) section("terms: " + terms + "\n");

  if (result.diagnosis) {
    const std::string diagnosis =
        diagnosisText(result.diagnosis->colour, "colours", result, context, source) +
        diagnosisText(result.diagnosis->position, "gl_Position", result, context, source);
    if (!diagnosis.empty()) section("diagnosis:\n" + diagnosis);
  }

  std::string checks;
  for (const diagnose::MetamorphicCheck& c : result.checks)
    if (c.applicable && !c.holds) checks += fmt::format("  x {} (in {})\n", c.explanation, c.scenario);
  if (!checks.empty()) section("checks:\n" + checks);

  std::string diagnostics;
  for (const Diagnostic& d : result.diagnostics) {
    diagnostics += formatDiagnostic(d) + "\n";
    const std::string quoted = quotesShader(d, result) ? sourceLine(source, d.where.line) : "";
    if (!quoted.empty()) diagnostics += fmt::format("  {:>4} | {}\n", d.where.line, quoted);
  }
  section(diagnostics);
  return out;
}

std::string criterionText(const score::CriterionResult& criterion, const ReportContext& context) {
  std::string out = criterion.explanation + "\n";
  for (const auto& [fault, deducted] : criterion.deductions)
    out += fmt::format("-{}: {}\n", points(deducted),
                       context.catalogue.entry(fault).text(context.language).title);
  return out;
}

std::string criterionFeedback(const score::CriterionResult& criterion,
                              const pipeline::SubmissionResult& result, const ReportContext& context,
                              const std::string& source) {
  std::string out = criterionText(criterion, context);
  if (criterion.passed) return out;
  const std::string findings = findingsText(result, context, source);
  return findings.empty() ? out : out + "\n" + findings;
}

}  // namespace grader::report::feedback
