#include <fmt/format.h>

#include <sstream>

#include "grader/report/feedback_text.h"
#include "grader/report/report.h"

namespace grader::report {
namespace {

struct Style {
  bool on;
  std::string paint(const std::string& text, const char* code) const {
    return on ? std::string("\033[") + code + "m" + text + "\033[0m" : text;
  }
  std::string good(const std::string& t) const { return paint(t, "32"); }
  std::string bad(const std::string& t) const { return paint(t, "31"); }
  std::string bold(const std::string& t) const { return paint(t, "1"); }
  std::string dim(const std::string& t) const { return paint(t, "2"); }
};

using feedback::points;
using feedback::sourceLine;

/// Longest excerpt of a source line shown under a message.
constexpr std::size_t kMaxQuotedColumns = 120;

/// Where the excerpt of a line of `length` characters starts, to show `column` (1-based; 0: unknown).
std::size_t excerptStart(std::size_t length, int column) {
  if (length <= kMaxQuotedColumns) return 0;
  const std::size_t at = column > 0 ? static_cast<std::size_t>(column - 1) : 0;
  return at > kMaxQuotedColumns / 2 ? std::min(at - kMaxQuotedColumns / 2, length - kMaxQuotedColumns) : 0;
}

/// The source line `line` quoted under a message, as compilers do, with a caret under `column` when known.
/// A line longer than kMaxQuotedColumns is cut to a window around the column, marked with "..." where cut.
std::string quote(const std::string& source, int line, int column = 0) {
  const std::string text = sourceLine(source, line);
  if (text.empty()) return "";
  const std::size_t start = excerptStart(text.size(), column);
  const std::string shown = (start > 0 ? "..." : "") + text.substr(start, kMaxQuotedColumns) +
                            (start + kMaxQuotedColumns < text.size() ? "..." : "");
  std::string out = fmt::format("  {:>4} | {}\n", line, shown);
  if (column > 0) {
    const std::size_t caret = static_cast<std::size_t>(column - 1) - start + (start > 0 ? 3 : 0);
    if (caret <= shown.size()) out += "       | " + std::string(caret, ' ') + "^\n";
  }
  return out;
}

std::string diagnosisSection(const diagnose::OutputDiagnosis& output, const char* what, const ReportContext& context,
                             const pipeline::SubmissionResult& result, const std::string& source,
                             const Style& style) {
  if (output.correct()) return "";
  std::string out;
  if (!output.explained()) {
    std::string unexplained = fmt::format(
        "  {}: no fault of the error model, alone or with another, explains your shader's {}\n",
        style.bold("unexplained"), what);
    if (output.localisation) unexplained += "      " + diagnose::describe(*output.localisation, context.language) + "\n";
    return unexplained;
  }
  if (output.ambiguous()) {
    out += fmt::format("  the scenarios cannot tell these apart; your shader's {} fit each of:\n", what);
    for (const diagnose::FaultMatch& m : output.matches) out += "    - " + faultTitles(m.faults, context) + "\n";
  }
  const diagnose::FaultMatch& best = output.matches.front();
  for (const model::FaultId fault : best.faults.list()) {
    const diagnose::FaultEntry& entry = context.catalogue.entry(fault);
    const diagnose::FaultText& text = entry.text(context.language);
    out += fmt::format("  {} [{}]\n", style.bad(text.title), model::faultKey(fault));
    out += "      " + text.explanation + "\n";
    out += std::string("      ") + diagnose::reportWords(context.language).fix + ": " + text.fix + "\n";
    if (const auto line = result.faultLines.find(fault); line != result.faultLines.end()) {
      out += fmt::format("      at {}:{}\n", line->second.file, line->second.line);
      const std::string quoted = line->second.file == result.shaderPath ? quote(source, line->second.line) : "";
      if (!quoted.empty()) out += "    " + quoted;
    }
  }
  return out;
}

}  // namespace

std::string bindingTable(const bind::Binding& binding, const probe::ProbeReport& probe) {
  std::string out = "binding (role: what plays it, how it was found):\n";
  for (const bind::RoleBinding& r : binding.roles) {
    if (r.kind == bind::BindingKind::Absent) continue;
    std::string what = r.kind == bind::BindingKind::Constant
                           ? (r.name.empty() ? std::string("a value") : "'" + r.name + "' =") + " " + bind::constantText(r.type, r.constant)
                           : std::string(bind::bindingKindName(r.kind)) + " '" + r.name + "' (" + glslTypeName(r.type) + ")";
    if (r.line > 0) what += ", line " + std::to_string(r.line);
    const char* how = r.evidence == bind::Evidence::Name         ? "its name"
                      : r.evidence == bind::Evidence::Experiment ? "what it does (experiment)"
                      : r.evidence == bind::Evidence::Hint       ? "its name alone (a guess: no experiment explained the outputs)"
                                                                 : "";
    out += fmt::format("  {:<22} {}: {}\n", rubric::roleKey(r.role), what, how);
  }
  for (const bind::DerivedBinding& d : binding.derived)
    out += fmt::format("  {:<22} uniform '{}' ({}), line {}: the rubric's formula {}\n", "derived", d.name,
                       glslTypeName(d.type), d.line, d.formula.text());
  if (probe.ran) {
    out += fmt::format("  ({} experiment{} in the harness; {})\n", probe.experiments, probe.experiments == 1 ? "" : "s",
                       probe.explained ? "under this binding every probe matched the reference"
                                       : "no assignment made every probe match: the shader differs from the reference");
  }
  return out;
}

std::string faultTitles(const model::FaultSet& faults, const ReportContext& context) {
  std::string out;
  for (const model::FaultId fault : faults.list())
    out += (out.empty() ? "" : " + ") + context.catalogue.entry(fault).text(context.language).title;
  return out;
}

std::string textReport(const pipeline::SubmissionResult& result, const ReportContext& context,
                       const std::string& source, const TextOptions& options) {
  const rubric::Rubric& rubric = context.rubric;
  const Style style{options.colour};
  std::string out;
  const bool passed = result.verdict == pipeline::Verdict::Passed;
  const std::string shaders = result.shaderPath + (result.fragmentPath.empty() ? "" : " + " + result.fragmentPath);
  out += style.bold(result.shaderPath.empty() ? result.submission : result.submission + " (" + shaders + ")");
  out += "\n";
  out += fmt::format("rubric: {} ({})\n", rubric.title, rubric.origin);
  out += fmt::format("verdict: {}: {}\n", passed ? style.good(pipeline::verdictName(result.verdict))
                                                 : style.bad(pipeline::verdictName(result.verdict)),
                     result.summary);
  out += fmt::format("score: {} / {}\n\n", style.bold(points(result.score.points)), points(result.score.maxPoints));

  for (const score::CriterionResult& c : result.score.criteria) {
    out += fmt::format("  {} {:<18} {:>5} / {:<3} {}\n", c.passed ? style.good("PASS") : style.bad("FAIL"), c.id,
                       points(c.points), points(c.maxPoints), c.title);
    // A shader that did not run fails every criterion for the one reason the verdict line gives.
    const bool sameAsVerdict = c.explanation == result.summary;
    if ((!c.passed || options.verbose) && !sameAsVerdict) out += "       " + style.dim(c.explanation) + "\n";
    for (const auto& [fault, deducted] : c.deductions)
      out += fmt::format("       -{}: {}\n", points(deducted), context.catalogue.entry(fault).text(context.language).title);
  }

  if (!result.terms.empty()) {
    std::string terms;
    for (const diagnose::TermCheck& t : result.terms) {
      if (t.verdict == diagnose::TermVerdict::NotChecked) continue;
      const std::string text = t.term + " " + diagnose::termVerdictName(t.verdict);
      terms += (terms.empty() ? "" : ", ") + (t.verdict == diagnose::TermVerdict::Right ? style.good(text) : style.bad(text));
    }
    if (!terms.empty()) out += "\nterms: " + terms + "\n";
  }

  if (result.diagnosis) {
    const std::string colour = diagnosisSection(result.diagnosis->colour, "colours", context, result, source, style);
    const std::string position =
        diagnosisSection(result.diagnosis->position, "gl_Position", context, result, source, style);
    if (!colour.empty() || !position.empty()) out += "\ndiagnosis:\n" + colour + position;
  }

  std::string checks;
  for (const diagnose::MetamorphicCheck& c : result.checks) {
    if (!c.applicable) continue;
    if (!c.holds) {
      checks += fmt::format("  {} {} (in {})\n", style.bad("x"), c.explanation, c.scenario);
    } else if (options.verbose) {
      checks += fmt::format("  {} {}\n", style.good("ok"), c.relation);
    }
  }
  if (!checks.empty()) out += "\nchecks:\n" + checks;

  bool headed = false;
  for (const Diagnostic& d : result.diagnostics) {
    if (!headed) {
      out += "\n";
      headed = true;
    }
    out += formatDiagnostic(d) + "\n";
    if (feedback::quotesShader(d, result)) out += quote(source, d.where.line, d.where.column);
  }

  if (options.verbose && result.binding) out += "\n" + bindingTable(*result.binding, result.probe);

  if (options.verbose && !result.scenarios.empty()) {
    out += "\n  scenario                       colour max   rms      within  position\n";
    for (const pipeline::ScenarioSummary& s : result.scenarios) {
      out += fmt::format("  {:<30} {:<10.4g} {:<8.2g} {:>6.1f}%  {}\n", s.id, s.colourMaxError, s.colourRmsError,
                         s.colourShareWithin * 100.0, s.positionMatches ? "ok" : "differs");
    }
  }
  return out;
}

}  // namespace grader::report
