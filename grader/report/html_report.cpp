#include "grader/report/html_report.h"

#include "grader/report/feedback_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

namespace grader::report {
namespace {

std::string points(double p) { return fmt::format("{:g}", p); }

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 2em auto; max-width: 70em; color: #222; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.6em; }
.verdict { padding: 0.6em 1em; border-radius: 6px; font-size: 1.1em; }
.passed { background: #e3f4e1; border: 1px solid #7bbf73; } .failed { background: #fde8e4; border: 1px solid #e0907f; }
.notgraded { background: #fff3d6; border: 1px solid #e2b95a; }
table { border-collapse: collapse; margin: 0.5em 0; } td, th { padding: 0.3em 0.7em; border-bottom: 1px solid #ddd; text-align: left; vertical-align: top; }
.ok { color: #23772a; font-weight: bold; } .bad { color: #b3261e; font-weight: bold; }
.fault { border-left: 4px solid #b3261e; padding: 0.2em 1em; margin: 0.8em 0; background: #fafafa; }
.pictures { display: flex; gap: 1em; flex-wrap: wrap; } figure { margin: 0; } figcaption { font-size: 0.9em; color: #555; }
img { image-rendering: pixelated; border: 1px solid #ccc; } .frames img { image-rendering: auto; }
pre.source { background: #f6f6f6; padding: 0.5em 0; overflow-x: auto; font-size: 0.9em; line-height: 1.35; }
pre.source span.line { display: block; padding: 0 0.8em; white-space: pre; }
pre.source span.line:target, pre.source span.marked { background: #ffe08a; }
pre.source span.number { color: #999; user-select: none; display: inline-block; width: 4em; }
.muted { color: #666; font-size: 0.9em; } .nowrap { white-space: nowrap; }
)";

std::string dataUri(const std::string& png) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:image/png;base64,";
  std::size_t i = 0;
  for (; i + 2 < png.size(); i += 3) {
    const auto n = (static_cast<unsigned>(static_cast<unsigned char>(png[i])) << 16) |
                   (static_cast<unsigned>(static_cast<unsigned char>(png[i + 1])) << 8) |
                   static_cast<unsigned>(static_cast<unsigned char>(png[i + 2]));
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[(n >> shift) & 63];
  }
  if (i < png.size()) {
    unsigned n = static_cast<unsigned>(static_cast<unsigned char>(png[i])) << 16;
    if (i + 1 < png.size()) n |= static_cast<unsigned>(static_cast<unsigned char>(png[i + 1])) << 8;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < png.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

/// The width and height in a PNG's header; nullopt when `png` is not a PNG (the frames come from the
/// student's sandbox: only what is one is embedded).
std::optional<std::pair<std::uint32_t, std::uint32_t>> pngSize(const std::string& png) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 24 || png.compare(0, 8, reinterpret_cast<const char*>(kSignature), 8) != 0 || png.compare(12, 4, "IHDR") != 0)
    return std::nullopt;
  const auto word = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  const std::uint32_t width = word(16), height = word(20);
  if (width == 0 || height == 0 || width > 8192 || height > 8192) return std::nullopt;
  return std::make_pair(width, height);
}

/// The program path's section: how far the program got, and the frames the harness grabbed from it.
std::string programSection(const program::ProgramOutcome& program) {
  std::string out = "<h2>Your program</h2>\n";
  if (program.status != "graded" && !program.reason.empty()) out += "<p>" + escapeHtml(program.reason) + "</p>\n";
  if (!program.loadedShader.empty())
    out += "<p class=\"muted\">The vertex shader your program loads: " + escapeHtml(program.loadedShader) + "</p>\n";
  std::string frames;
  for (const program::ProgramFrame& frame : program.frames) {
    auto size = pngSize(frame.png);
    if (!size) continue;
    // Shown at half size (the grabs are 512 x 512): four fit in a row.
    if (size->first > 300) *size = {size->first / 2, size->second / 2};
    frames += fmt::format("<figure><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"your program {}\"><figcaption>{}</figcaption>"
                          "</figure>\n",
                          dataUri(frame.png), size->first, size->second, escapeHtml(frame.caption), escapeHtml(frame.caption));
  }
  if (!frames.empty())
    out += "<p class=\"muted\">What your program drew, grabbed by the grader as it pressed the keys: the light should move "
           "between the frames after the light keys, and stay where it was in the scene when the camera moves.</p>\n"
           "<div class=\"pictures frames\">\n" + frames + "</div>\n";
  return out;
}

std::string verdictClass(const pipeline::SubmissionResult& result) {
  if (result.verdict == pipeline::Verdict::Passed) return "passed";
  return pipeline::isGraded(result.verdict) ? "failed" : "notgraded";
}

std::string lineLink(const std::string& file, int line) {
  return fmt::format("<a href=\"#line-{}\">{}:{}</a>", line, escapeHtml(file), line);
}

std::string faultSection(const diagnose::OutputDiagnosis& output, const char* what, const ReportContext& context,
                         const pipeline::SubmissionResult& result) {
  if (output.correct()) return "";
  if (!output.explained()) {
    std::string out = fmt::format("<p class=\"fault\">Your shader's {} differ from the reference in a way no known "
                                  "mistake explains, alone or with another: compare your equations with the lab's, "
                                  "term by term.</p>\n",
                                  what);
    if (output.localisation)
      out += "<p>" + escapeHtml(diagnose::describe(*output.localisation, context.language)) + "</p>\n";
    return out;
  }
  std::string out;
  if (output.ambiguous()) {
    out += fmt::format("<p>Several sets of mistakes explain your {} equally well:</p><ul>\n", what);
    for (const diagnose::FaultMatch& m : output.matches) out += "<li>" + escapeHtml(faultTitles(m.faults, context)) + "</li>\n";
    out += "</ul>\n";
  }
  for (const model::FaultId fault : output.matches.front().faults.list()) {
    const diagnose::FaultText& text = context.catalogue.entry(fault).text(context.language);
    out += "<div class=\"fault\"><p><b>" + escapeHtml(text.title) + "</b> <span class=\"muted\">[" +
           std::string(model::faultKey(fault)) + "]</span>";
    if (const auto line = result.faultLines.find(fault); line != result.faultLines.end())
      out += " at " + lineLink(line->second.file, line->second.line);
    out += "</p>\n<p>" + escapeHtml(text.explanation) + "</p>\n<p><b>" +
           escapeHtml(diagnose::reportWords(context.language).fix) + ":</b> " + escapeHtml(text.fix) + "</p></div>\n";
  }
  return out;
}

std::string sourceListing(const std::string& source, const std::set<int>& marked) {
  std::string out = "<pre class=\"source\">";
  std::istringstream lines(source);
  std::string text;
  for (int number = 1; std::getline(lines, text); ++number) {
    out += fmt::format("<span class=\"line{}\" id=\"line-{}\"><span class=\"number\">{}</span>{}</span>",
                       marked.count(number) ? " marked" : "", number, number, escapeHtml(text));
  }
  return out + "</pre>\n";
}

/// A horizontal bar chart as inline SVG: one bar per (label, value).
std::string barChart(const std::vector<std::pair<std::string, std::size_t>>& bars, const std::string& title) {
  std::size_t largest = 1, longestLabel = 0;
  for (const auto& bar : bars) {
    largest = std::max(largest, bar.second);
    longestLabel = std::max(longestLabel, bar.first.size());
  }
  // About 7.5 pixels per character at 13 px: labels are never cut.
  const int kLabelWidth = std::max(120, static_cast<int>(static_cast<double>(longestLabel) * 7.5) + 16);
  constexpr int kBarWidth = 360, kRow = 22;
  const int height = static_cast<int>(bars.size()) * kRow + 10;
  std::string out = fmt::format("<svg role=\"img\" aria-label=\"{}\" width=\"{}\" height=\"{}\" "
                                "xmlns=\"http://www.w3.org/2000/svg\" font-family=\"DejaVu Sans, sans-serif\" "
                                "font-size=\"13\">\n",
                                escapeHtml(title), kLabelWidth + kBarWidth + 60, height);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int y = static_cast<int>(i) * kRow + 4;
    const int width = static_cast<int>(std::lround(static_cast<double>(kBarWidth) * static_cast<double>(bars[i].second) /
                                                   static_cast<double>(largest)));
    out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>", kLabelWidth - 8, y + 14,
                       escapeHtml(bars[i].first));
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"16\" fill=\"#5b7fbf\"/>", kLabelWidth, y, width);
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", kLabelWidth + width + 6, y + 14, bars[i].second);
  }
  return out + "</svg>\n";
}

}  // namespace

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string htmlReport(const pipeline::SubmissionResult& result, const ReportContext& context, const std::string& source,
                       const std::vector<ScenarioPictures>& pictures) {
  const std::string name = result.shaderPath.empty() ? result.submission : result.submission + " (" + result.shaderPath + ")";
  std::string out = "<!DOCTYPE html>\n<html lang=\"" + std::string(diagnose::languageCode(context.language)) +
                    "\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escapeHtml(name) + "</title>\n<style>" + kStyle +
                    "</style>\n</head>\n<body>\n";
  out += "<h1>" + escapeHtml(name) + "</h1>\n<p class=\"muted\">" + escapeHtml(context.rubric.title) + " (" +
         escapeHtml(context.rubric.origin) + ")</p>\n";
  out += fmt::format("<p class=\"verdict {}\"><b>{}</b>: {} &mdash; <b>{} / {}</b></p>\n", verdictClass(result),
                     pipeline::verdictName(result.verdict), escapeHtml(result.summary), points(result.score.points),
                     points(result.score.maxPoints));

  out += "<h2>Criteria</h2>\n<table>\n<tr><th></th><th>criterion</th><th>points</th><th>why</th></tr>\n";
  for (const score::CriterionResult& c : result.score.criteria) {
    std::string why = escapeHtml(c.explanation);
    for (const auto& [fault, deducted] : c.deductions)
      why += "<br>-" + points(deducted) + ": " + escapeHtml(context.catalogue.entry(fault).text(context.language).title);
    out += fmt::format("<tr><td class=\"{}\">{}</td><td>{}</td><td class=\"nowrap\">{} / {}</td><td>{}</td></tr>\n",
                       c.passed ? "ok" : "bad", c.passed ? "&#10003;" : "&#10007;", escapeHtml(c.title),
                       points(c.points), points(c.maxPoints), why);
  }
  out += "</table>\n";

  if (result.diagnosis) {
    const std::string faults = faultSection(result.diagnosis->colour, "colours", context, result) +
                               faultSection(result.diagnosis->position, "positions", context, result);
    if (!faults.empty()) out += "<h2>Diagnosis</h2>\n" + faults;
  }
  std::string checks;
  for (const diagnose::MetamorphicCheck& c : result.checks)
    if (c.applicable && !c.holds) checks += "<li>" + escapeHtml(c.explanation) + " <span class=\"muted\">(" + escapeHtml(c.scenario) + ")</span></li>\n";
  if (!checks.empty()) out += "<h2>Checks</h2>\n<ul>\n" + checks + "</ul>\n";

  if (!pictures.empty()) {
    const std::string drawn =
        result.fragmentPath.empty()
            ? "drawn the same way from the per-vertex outputs"
            : "per pixel, as your program draws the pair (where your gl_Position puts the scene), the reference "
              "computed at the very points of the surfaces your fragment shader was run at";
    out += fmt::format("<h2>Pictures</h2>\n<p class=\"muted\">Your shader's colours beside the reference's, {}. "
                       "Difference: black where they agree, brightest where they differ by {:g} or more; magenta in "
                       "your picture marks colours that are NaN or infinite.</p>\n",
                       escapeHtml(drawn), kHeatMapFullScale);
  } else if (!result.picturesProblem.empty()) {
    out += "<h2>Pictures</h2>\n<p class=\"muted\">No pictures: " + escapeHtml(result.picturesProblem) +
           ". Your grade does not depend on them.</p>\n";
  }
  for (const ScenarioPictures& p : pictures) {
    out += "<h3>" + escapeHtml(p.description) + " <span class=\"muted\">(" + escapeHtml(p.scenarioId) + "; " +
           escapeHtml(p.why) + ")</span></h3>\n<div class=\"pictures\">\n";
    const std::pair<const std::string*, const char*> shown[] = {
        {&p.studentPng, "your shader"}, {&p.referencePng, "the reference"}, {&p.differencePng, "difference"}};
    for (const auto& [png, caption] : shown) {
      out += fmt::format("<figure><img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{}: {}\"><figcaption>{}</figcaption>"
                         "</figure>\n",
                         dataUri(*png), p.width, p.height, caption, escapeHtml(p.scenarioId), caption);
    }
    out += fmt::format("</div>\n<p class=\"muted\">pixels that differ: {} of {}; mean difference {:.4f}, largest {:.3f}, "
                       "PSNR {}</p>\n",
                       p.comparison.pixelsOff, p.comparison.pixels, p.comparison.meanError, p.comparison.maxError,
                       std::isfinite(p.comparison.psnr) ? fmt::format("{:.1f} dB", p.comparison.psnr) : "infinite (identical)");
  }

  if (result.program) out += programSection(*result.program);

  std::set<int> marked;
  for (const auto& [fault, at] : result.faultLines)
    if (at.file == result.shaderPath) marked.insert(at.line);
  std::string diagnostics;
  for (const Diagnostic& d : result.diagnostics) {
    if (d.where.line > 0 && d.severity == Severity::Error && feedback::quotesShader(d, result)) marked.insert(d.where.line);
    diagnostics += "<li><b>" + std::string(severityName(d.severity)) + "</b> " +
                   (d.where.line > 0 ? lineLink(d.where.file, d.where.line) + ": " : "") + escapeHtml(d.message) +
                   (d.hint.empty() ? "" : "<br><span class=\"muted\">" + escapeHtml(d.hint) + "</span>") + "</li>\n";
  }
  if (!diagnostics.empty()) out += "<h2>Messages</h2>\n<ul>\n" + diagnostics + "</ul>\n";
  if (!source.empty()) out += "<h2>Your shader</h2>\n" + sourceListing(source, marked);
  out += "</body>\n</html>\n";
  return out;
}

std::string classSummaryHtml(const std::vector<StudentRecord>& records, const RubricStamp& rubric,
                             const diagnose::Catalogue& catalogue, diagnose::Language language,
                             const std::string& studentsFolder) {
  const ClassSummary summary = summariseClass(records);
  std::string out = "<!DOCTYPE html>\n<html lang=\"" + std::string(diagnose::languageCode(language)) +
                    "\">\n<head>\n<meta charset=\"utf-8\">\n<title>Class summary: " + escapeHtml(rubric.title) +
                    "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  out += "<h1>Class summary</h1>\n<p class=\"muted\">" + escapeHtml(rubric.title) + " (" + escapeHtml(rubric.id) + ")</p>\n";
  out += fmt::format("<p class=\"verdict {}\">{} submissions: <b>{}</b> passed, <b>{}</b> failed, <b>{}</b> could not "
                     "be graded; mean {:.2f} / {}</p>\n",
                     summary.notGraded > 0 ? "notgraded" : "passed", summary.students, summary.passed, summary.failed,
                     summary.notGraded, summary.meanPoints, points(summary.maxPoints));

  std::map<long, std::size_t> scores;
  for (const StudentRecord& r : records)
    if (r.points) ++scores[static_cast<long>(std::floor(*r.points))];
  std::vector<std::pair<std::string, std::size_t>> scoreBars;
  for (long p = 0; p <= static_cast<long>(std::floor(summary.maxPoints)); ++p)
    scoreBars.emplace_back(std::to_string(p) + " points", scores.count(p) ? scores[p] : 0);
  out += "<h2>Score distribution</h2>\n" + barChart(scoreBars, "score distribution") +
         "<p class=\"muted\">Points rounded down: 7.25 counts as 7. Students the grader failed on have no points.</p>\n";

  std::vector<std::pair<std::string, std::size_t>> verdictBars(summary.verdicts.begin(), summary.verdicts.end());
  out += "<h2>Verdicts</h2>\n" + barChart(verdictBars, "verdicts");

  if (!summary.faults.empty()) {
    std::vector<std::pair<std::string, std::size_t>> faultBars;
    for (const FaultCount& f : summary.faults) {
      const std::optional<model::FaultId> fault = model::parseFaultKey(f.fault);
      faultBars.emplace_back(fault ? catalogue.entry(*fault).text(language).title : f.fault, f.students);
    }
    out += "<h2>Most frequent mistakes</h2>\n" + barChart(faultBars, "diagnosed mistakes");
  }

  out += "<h2>Students</h2>\n<table>\n<tr><th>student</th><th>verdict</th><th>points</th><th>diagnosis</th></tr>\n";
  for (const StudentRecord& r : records) {
    const std::string link = studentsFolder + "/" + percentEncode(safeFileName(r.student.id)) + "/report.html";
    out += fmt::format("<tr><td><a href=\"{}\">{}</a></td><td>{}</td><td class=\"nowrap\">{} / {}</td><td>{}</td></tr>\n",
                       escapeHtml(link), escapeHtml(r.student.name), escapeHtml(r.verdict),
                       r.points ? points(*r.points) : std::string("&ndash;"), points(r.maxPoints),
                       escapeHtml(r.diagnosis.empty() ? r.summary : r.diagnosis));
  }
  out += "</table>\n</body>\n</html>\n";
  return out;
}

std::string classSummaryCsv(const std::vector<StudentRecord>& records) {
  const ClassSummary summary = summariseClass(records);
  std::string out = "measure,category,students\r\n";
  for (const auto& [verdict, students] : summary.verdicts) out += fmt::format("verdict,{},{}\r\n", verdict, students);
  std::map<long, std::size_t> scores;
  for (const StudentRecord& r : records)
    if (r.points) ++scores[static_cast<long>(std::floor(*r.points))];
  for (long p = 0; p <= static_cast<long>(std::floor(summary.maxPoints)); ++p)
    out += fmt::format("score,{},{}\r\n", p, scores.count(p) ? scores[p] : 0);
  for (const FaultCount& f : summary.faults) out += fmt::format("mistake,{},{}\r\n", f.fault, f.students);
  return out;
}

std::string htmlPage(const PictureMaker& maker, const pipeline::GradingSetup& setup,
                     const pipeline::SubmissionResult& result, const ReportContext& context, const std::string& source) {
  Result<std::vector<ScenarioPictures>> pictures = maker.make(setup, result);
  if (pictures) return htmlReport(result, context, source, *pictures);
  const std::string problem = pictures.diagnostics().front().message;
  pipeline::SubmissionResult without = result;
  if (without.picturesProblem.empty() && !pipeline::pictureChoices(setup, result).empty()) {
    without.picturesProblem = "the grader could not draw them (" + problem + ")";
  }
  return htmlReport(without, context, source, {});
}

}  // namespace grader::report
