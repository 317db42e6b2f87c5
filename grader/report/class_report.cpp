#include "grader/report/class_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <nlohmann/json.hpp>

#include "grader/core/file_name.h"
#include "grader/moodle/csv.h"
#include "grader/moodle/worksheet.h"
#include "grader/report/student_paths.h"

namespace grader::report {
namespace {

using nlohmann::json;

std::string points(double p) { return fmt::format("{:g}", p); }

/// The first fault set of each output that is wrong and explained: what the student is told to fix.
std::vector<model::FaultId> diagnosedFaults(const pipeline::SubmissionResult& result) {
  std::vector<model::FaultId> faults;
  if (!result.diagnosis) return faults;
  for (const diagnose::OutputDiagnosis* output : {&result.diagnosis->colour, &result.diagnosis->position}) {
    if (!output->explained() || output->correct()) continue;
    for (const model::FaultId fault : output->matches.front().faults.list())
      if (std::find(faults.begin(), faults.end(), fault) == faults.end()) faults.push_back(fault);
  }
  return faults;
}

std::string feedbackText(const pipeline::SubmissionResult& result, const ReportContext& context) {
  std::string out = fmt::format("{}/{}: {}\n", points(result.score.points), points(result.score.maxPoints),
                                result.summary);
  for (const score::CriterionResult& c : result.score.criteria) {
    out += fmt::format("{} {} ({}/{})", c.passed ? "[ok]" : "[failed]", c.title, points(c.points), points(c.maxPoints));
    if (!c.passed && !c.explanation.empty()) out += ": " + c.explanation;
    out += "\n";
  }
  for (const model::FaultId fault : diagnosedFaults(result)) {
    const diagnose::FaultText& text = context.catalogue.entry(fault).text(context.language);
    out += text.title;
    if (const auto line = result.faultLines.find(fault); line != result.faultLines.end())
      out += fmt::format(" ({}:{})", line->second.file, line->second.line);
    out += fmt::format(". {}: {}\n", diagnose::reportWords(context.language).fix, text.fix);
  }
  if (result.diagnosis && !result.diagnosis->colour.explained()) {
    out += "The colours differ from the reference in a way no known mistake explains: compare your equations with "
           "the lab's, term by term.\n";
    if (result.diagnosis->colour.localisation)
      out += diagnose::describe(*result.diagnosis->colour.localisation, context.language) + "\n";
  }
  for (const Diagnostic& d : result.diagnostics) {
    if (d.severity != Severity::Error) continue;
    out += formatDiagnostic(d) + "\n";
  }
  return out;
}

/// Moodle shows feedback comments as HTML: the text is escaped and its lines joined with <br>. A backslash
/// becomes &#92;: Moodle's CSV reader (PHP's fgetcsv) takes a backslash before a quote as an escape.
std::string moodleFeedback(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\\':
        out += "&#92;";
        break;
      case '\n': out += "<br>"; break;
      case '\r': break;
      default: out += c;
    }
  }
  while (out.size() >= 4 && out.compare(out.size() - 4, 4, "<br>") == 0) out.resize(out.size() - 4);
  return out;
}

/// A plain-text cell of the gradebook (a name, a non-Moodle identifier): safe for a spreadsheet, and
/// without a backslash (see moodleFeedback) so that Moodle's reader splits the row as written.
std::string plainCell(const std::string& text) {
  std::string out = text;
  std::replace(out.begin(), out.end(), '\\', '/');
  return moodle::csvCell(moodle::spreadsheetSafe(out));
}

/// The feedback of a submission that was not graded (no shader, refused, timed out, crashed): why, what to
/// do when the grader knows, and the warnings (a shader ignored because it is a link, say).
std::string notGradedText(const pipeline::SubmissionResult& result) {
  std::string out = "Not graded: " + result.summary + "\n";
  for (const Diagnostic& d : result.diagnostics) {
    if (d.severity == Severity::Note) continue;
    if (d.message == result.summary) {
      if (!d.hint.empty()) out += "What to do: " + d.hint + "\n";
      continue;
    }
    out += formatDiagnostic(d) + "\n";
  }
  return out;
}

json recordJson(const StudentRecord& r) {
  json j{{"id", r.student.id},
         {"name", r.student.name},
         {"identifier", r.student.identifier},
         {"key", r.key},
         {"verdict", r.verdict},
         {"graded", r.graded},
         {"points", r.points ? json(*r.points) : json(nullptr)},
         {"maxPoints", r.maxPoints},
         {"summary", r.summary},
         {"faults", r.faults},
         {"failedCriteria", r.failedCriteria},
         {"diagnosis", r.diagnosis},
         {"feedback", r.feedback}};
  return j;
}

}  // namespace

std::string safeFileName(const std::string& id) { return grader::safeFileName(id); }

std::string percentEncode(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) != 0 || c == '-' || c == '.' || c == '_' || c == '~') {
      out += c;
    } else {
      out += fmt::format("%{:02X}", u);
    }
  }
  return out;
}

StudentRecord studentRecord(const pipeline::SubmissionResult& graded, const StudentIdentity& student,
                            std::string key, const ReportContext& context) {
  const pipeline::SubmissionResult result = relativeToSubmission(graded);
  StudentRecord record;
  record.student = student;
  record.key = std::move(key);
  record.verdict = pipeline::verdictName(result.verdict);
  record.graded = pipeline::isGraded(result.verdict);
  if (result.verdict != pipeline::Verdict::InternalError) record.points = result.score.points;
  record.maxPoints = result.score.maxPoints;
  record.summary = result.summary;
  for (const model::FaultId fault : diagnosedFaults(result)) record.faults.emplace_back(model::faultKey(fault));
  for (const score::CriterionResult& c : result.score.criteria)
    if (!c.passed) record.failedCriteria.push_back(c.id);
  if (result.diagnosis) {
    for (const diagnose::OutputDiagnosis* o : {&result.diagnosis->colour, &result.diagnosis->position}) {
      if (o->correct()) continue;
      std::string named = o->explained() ? faultTitles(o->matches.front().faults, context) : "unexplained";
      if (o->ambiguous()) named += " (or " + std::to_string(o->matches.size() - 1) + " other)";
      record.diagnosis += (record.diagnosis.empty() ? "" : "; ") + named;
    }
  }
  record.feedback = result.verdict == pipeline::Verdict::InternalError
                        ? "Not graded: the grader failed on this submission (" + result.summary +
                              "). The instructor will grade it again.\n"
                    : record.graded ? feedbackText(result, context)
                                    : notGradedText(result);
  record.resultJson = json::parse(jsonReport(result, context)).dump(-1, ' ', false, json::error_handler_t::replace);
  return record;
}

std::string encodeRecord(const StudentRecord& record) {
  json j = recordJson(record);
  j["result"] = json::parse(record.resultJson);
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Result<StudentRecord> decodeRecord(std::string_view line) {
  try {
    const json j = json::parse(line);
    StudentRecord r;
    r.student = {j.at("id").get<std::string>(), j.at("name").get<std::string>(),
                 j.at("identifier").get<std::string>()};
    r.key = j.at("key").get<std::string>();
    r.verdict = j.at("verdict").get<std::string>();
    r.graded = j.at("graded").get<bool>();
    if (!j.at("points").is_null()) r.points = j.at("points").get<double>();
    r.maxPoints = j.at("maxPoints").get<double>();
    r.summary = j.at("summary").get<std::string>();
    r.faults = j.at("faults").get<std::vector<std::string>>();
    r.failedCriteria = j.at("failedCriteria").get<std::vector<std::string>>();
    r.diagnosis = j.at("diagnosis").get<std::string>();
    r.feedback = j.at("feedback").get<std::string>();
    r.resultJson = j.at("result").dump(-1, ' ', false, json::error_handler_t::replace);
    if (r.student.id.empty() || r.key.empty()) return fail("a record without a student id or key");
    return r;
  } catch (const std::exception& e) {
    return fail(std::string("not a student record: ") + e.what());
  }
}

std::optional<double> gradebookPoints(const StudentRecord& record, bool ungradedAsZero) {
  if (record.graded) return record.points;
  if (ungradedAsZero && record.points) return 0.0;
  return std::nullopt;
}

std::string gradebookFeedback(const StudentRecord& record) {
  return moodleFeedback(record.feedback);
}

std::optional<std::string> participantNumber(const StudentRecord& record) {
  return moodle::participantNumber(record.student.identifier);
}

std::string gradebookCsv(const std::vector<StudentRecord>& records, const GradebookOptions& options) {
  const moodle::LanguageStrings& words = moodle::strings(options.language);
  std::string out = "\xEF\xBB\xBF";  // as Moodle's own download: Excel then reads the accents as UTF-8
  const std::string_view headers[] = {words.identifier,   words.fullName,          words.grade,
                                      words.maximumGrade, words.lastModifiedGrade, words.feedbackComments};
  for (const std::string_view header : headers)
    out += (header.data() == headers[0].data() ? "" : ",") + moodle::csvCell(header);
  out += "\n";
  for (const StudentRecord& r : records) {
    const std::optional<std::string> number = participantNumber(r);
    const std::optional<double> grade = gradebookPoints(r, options.ungradedAsZero);
    out += (number ? moodle::csvCell(moodle::identifierFor(options.language, *number))
                   : plainCell(r.student.identifier)) +
           "," + plainCell(r.student.name) + "," +
           moodle::csvCell(grade ? moodle::formatDecimal(*grade, 2, words.decimalSeparator) : std::string()) +
           "," + moodle::csvCell(moodle::formatDecimal(r.maxPoints, 2, words.decimalSeparator)) + "," +
           std::string(kGradebookLastModified) + "," +
           moodle::csvCell(moodle::spreadsheetSafe(gradebookFeedback(r))) + "\n";
  }
  return out;
}

namespace {

/// `text` (one value as json::dump(2) writes it) with `spaces` more indentation on every line after the first.
std::string indentedBy(const std::string& text, std::size_t spaces) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    out += c;
    if (c == '\n') out.append(spaces, ' ');
  }
  return out;
}

}  // namespace

Result<Done> classResultsJson(const std::vector<StudentRecord>& records, const RubricStamp& rubric,
                              const ResultJsonOf& resultOf, const std::function<Result<Done>(std::string_view)>& put) {
  // The document json::dump(2) would write for {"rubric", "schema", "students"} (its keys in order), made one
  // student at a time: the whole class as one JSON tree would take about 150 KiB a student.
  const auto dump = [](const json& j) { return j.dump(2, ' ', false, json::error_handler_t::replace); };
  const json stamp{{"id", rubric.id}, {"title", rubric.title}, {"total", rubric.totalPoints}, {"hash", rubric.hash}};
  if (Result<Done> done =
          put("{\n  \"rubric\": " + indentedBy(dump(stamp), 2) + ",\n  \"schema\": \"grader-class/1\",\n  \"students\": [");
      !done)
    return done;
  for (std::size_t i = 0; i < records.size(); ++i) {
    Result<std::string> result = resultOf(records[i]);
    if (!result) return result.failure();
    json j = recordJson(records[i]);
    j["result"] = json::parse(*result);
    if (Result<Done> done = put((i == 0 ? "\n    " : ",\n    ") + indentedBy(dump(j), 4)); !done) return done;
  }
  return put(records.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

std::string classResultsJson(const std::vector<StudentRecord>& records, const RubricStamp& rubric) {
  std::string out;
  // Neither callable fails.
  (void)classResultsJson(
      records, rubric, [](const StudentRecord& r) -> Result<std::string> { return r.resultJson; },
      [&out](std::string_view piece) -> Result<Done> {
        out += piece;
        return Done{};
      });
  return out;
}

ClassSummary summariseClass(const std::vector<StudentRecord>& records) {
  ClassSummary summary;
  summary.students = records.size();
  std::map<std::string, std::size_t> faults;
  double total = 0.0;
  std::size_t graded = 0;
  for (const StudentRecord& r : records) {
    ++summary.verdicts[r.verdict];
    if (r.verdict == pipeline::verdictName(pipeline::Verdict::Passed)) {
      ++summary.passed;
    } else if (r.graded) {
      ++summary.failed;
    } else {
      ++summary.notGraded;
    }
    if (r.graded && r.points) {
      total += *r.points;
      ++graded;
    }
    summary.maxPoints = std::max(summary.maxPoints, r.maxPoints);
    for (const std::string& fault : r.faults) ++faults[fault];
  }
  summary.meanPoints = graded == 0 ? 0.0 : total / static_cast<double>(graded);
  for (const auto& [fault, students] : faults) summary.faults.push_back({fault, students});
  std::stable_sort(summary.faults.begin(), summary.faults.end(),
                   [](const FaultCount& a, const FaultCount& b) { return a.students > b.students; });
  return summary;
}

std::string classTable(const std::vector<StudentRecord>& records) {
  std::string out = fmt::format("{:<40} {:<16} {:>7}  {:<40} {}\n", "submission", "verdict", "points",
                                "failed criteria", "diagnosis");
  for (const StudentRecord& r : records) {
    std::string failed;
    for (const std::string& c : r.failedCriteria) failed += (failed.empty() ? "" : ", ") + c;
    out += fmt::format("{:<40} {:<16} {:>7}  {:<40} {}\n", r.student.id, r.verdict,
                       (r.points ? points(*r.points) : std::string("-")) + "/" + points(r.maxPoints),
                       failed.empty() ? "-" : failed, r.diagnosis.empty() ? "-" : r.diagnosis);
  }
  return out;
}

std::string classSummaryText(const ClassSummary& summary, const ReportContext& context, std::size_t topFaults) {
  std::string out = fmt::format("{} submissions: {} passed, {} failed, {} could not be graded; mean {:.2f} / {}\n",
                                summary.students, summary.passed, summary.failed, summary.notGraded,
                                summary.meanPoints, points(summary.maxPoints));
  std::string verdicts;
  for (const auto& [verdict, students] : summary.verdicts)
    verdicts += (verdicts.empty() ? "" : ", ") + fmt::format("{} {}", students, verdict);
  out += "verdicts: " + verdicts + "\n";
  if (!summary.faults.empty()) out += "most frequent mistakes:\n";
  for (std::size_t i = 0; i < summary.faults.size() && i < topFaults; ++i) {
    const FaultCount& f = summary.faults[i];
    const std::optional<model::FaultId> fault = model::parseFaultKey(f.fault);
    const std::string title = fault ? context.catalogue.entry(*fault).text(context.language).title : f.fault;
    out += fmt::format("  {:>4}  {} [{}]\n", f.students, title, f.fault);
  }
  // The error model's operator families: how many diagnosed mistakes fall in each.
  std::map<model::FaultFamily, std::size_t> byFamily;
  for (const FaultCount& f : summary.faults)
    if (const std::optional<model::FaultId> fault = model::parseFaultKey(f.fault))
      byFamily[model::faultInfo(*fault).family] += f.students;
  std::string families;
  for (const model::FaultFamily family : model::allFamilies())
    if (const auto it = byFamily.find(family); it != byFamily.end())
      families += (families.empty() ? "" : ", ") + fmt::format("{} {}", model::familyKey(family), it->second);
  if (!families.empty()) out += "mistakes by family: " + families + "\n";
  return out;
}

}  // namespace grader::report
