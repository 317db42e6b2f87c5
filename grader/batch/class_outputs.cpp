#include "grader/batch/class_outputs.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <set>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grader/intake/submission_hash.h"
#include "grader/report/html_report.h"
#include "grader/report/student_paths.h"

namespace grader::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Result<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot read " + path.string(), {path.string(), 0, 0});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json stampJson(const report::RubricStamp& r) {
  return {{"id", r.id}, {"title", r.title}, {"total", r.totalPoints}, {"hash", r.hash}};
}

report::RubricStamp stampFrom(const json& j) {
  return {j.at("id").get<std::string>(), j.at("title").get<std::string>(), j.at("total").get<double>(),
          j.at("hash").get<std::string>()};
}

}  // namespace

Result<Done> writeFileAtomically(const fs::path& path, std::string_view bytes) {
  std::error_code ec;
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path(), ec);
  const fs::path temporary = path.string() + ".tmp-" + std::to_string(::getpid());
  // O_EXCL | O_NOFOLLOW: a link planted under the temporary name is never written through.
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  int fd = ::open(temporary.c_str(), kFlags, 0644);
  if (fd < 0 && errno == EEXIST) {
    ::unlink(temporary.c_str());
    fd = ::open(temporary.c_str(), kFlags, 0644);
  }
  if (fd < 0) return writeFailure(path, errno);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(temporary.c_str());
      return writeFailure(path, error);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd) != 0 || ::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    return writeFailure(path, error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    return writeFailure(path, error);
  }
  // The rename itself is made durable by syncing the folder.
  const std::string folder = path.parent_path().empty() ? "." : path.parent_path().string();
  if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return Done{};
}

std::string studentFolder(const std::string& studentId) { return "students/" + report::safeFileName(studentId); }

Result<Done> writeStudentReports(const OutputFolder& out, const std::string& folder, const pipeline::GradingSetup& setup,
                                 const pipeline::SubmissionResult& graded, const report::ReportContext& context,
                                 const report::PictureMaker* html) {
  // Students read these: files are named relative to their submission.
  const pipeline::SubmissionResult result = report::relativeToSubmission(graded);
  const std::string source = pipeline::shaderTextForQuoting(result);
  const std::string text = report::textReport(result, context, source, {false, true});
  if (Result<Done> written = out.writeFile(folder + "/report.txt", text); !written) return written;
  if (Result<Done> written = out.writeFile(folder + "/report.json", report::jsonReport(result, context)); !written)
    return written;
  if (html == nullptr) return out.removeFile(folder + "/report.html");
  // Pictures that could not be made are the grader's trouble, not a reason to stop the class: the page says
  // everything else, and why it has no pictures (as `check` does).
  return out.writeFile(folder + "/report.html", report::htmlPage(*html, setup, result, context, source));
}

namespace {

constexpr const char* kSavedWorksheet = "moodle-worksheet.csv";

/// The gradebook of `records` (sorted), and what the instructor should know of it.
struct Gradebook {
  std::string bytes;
  GradebookReport report;
};

Gradebook makeGradebook(const std::vector<report::StudentRecord>& records, const report::RubricStamp& rubric,
                        const GradebookChoice& choice) {
  Gradebook book;
  GradebookReport& r = book.report;
  r.ungradedAsZero = choice.options.ungradedAsZero;
  r.rubricTotal = rubric.totalPoints;
  for (const report::StudentRecord& record : records) {
    if (!report::participantNumber(record)) r.withoutParticipantNumber.push_back(record.student.id);
    if (!report::gradebookPoints(record, choice.options.ungradedAsZero)) ++r.emptyGrades;
  }
  if (!choice.worksheet) {
    r.language = moodle::languageCode(choice.options.language);
    r.rows = records.size();
    book.bytes = report::gradebookCsv(records, choice.options);
    return book;
  }
  const moodle::Worksheet& sheet = *choice.worksheet;
  r.language = moodle::languageCode(sheet.language);
  r.worksheet = sheet.name;
  r.worksheetHash = intake::hashBytes(sheet.bytes);
  r.maximumGrade = sheet.maximumGrade;
  r.notes = sheet.notes;
  std::vector<moodle::WorksheetEntry> entries;
  for (const report::StudentRecord& record : records)
    entries.push_back({record.student.id, report::participantNumber(record).value_or(""),
                       report::gradebookPoints(record, choice.options.ungradedAsZero), record.maxPoints,
                       report::gradebookFeedback(record)});
  moodle::FilledWorksheet filled = moodle::fillWorksheet(sheet, entries);
  r.rows = filled.filledRows;
  r.rowsWithoutSubmission = std::move(filled.rowsWithoutSubmission);
  r.submissionsWithoutRow = std::move(filled.submissionsWithoutRow);
  r.ambiguousParticipants = std::move(filled.ambiguousParticipants);
  // Empty grades are counted among the rows written, not among submissions the worksheet has no row for.
  r.emptyGrades = 0;
  for (const report::StudentRecord& record : records) {
    const std::optional<std::string> number = report::participantNumber(record);
    const bool inSheet =
        number && std::any_of(sheet.rows.begin(), sheet.rows.end(),
                              [&](const moodle::WorksheetRow& w) { return w.participant == number; });
    if (inSheet && !report::gradebookPoints(record, choice.options.ungradedAsZero)) ++r.emptyGrades;
  }
  book.bytes = std::move(filled.bytes);
  return book;
}

/// "a, b, c and 4 more".
std::string listed(const std::vector<std::string>& items, std::size_t most = 5) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < most; ++i) out += (i == 0 ? "" : ", ") + items[i];
  if (items.size() > most) out += " and " + std::to_string(items.size() - most) + " more";
  return out;
}

json gradebookJson(const GradebookReport& r) {
  json notes = json::array();
  for (const Diagnostic& d : r.notes) notes.push_back(formatDiagnostic(d));
  return {{"language", r.language},
          {"ungradedAsZero", r.ungradedAsZero},
          {"worksheet", r.worksheet},
          {"worksheetHash", r.worksheetHash},
          {"maximumGrade", r.maximumGrade},
          {"rubricTotal", r.rubricTotal},
          {"rows", r.rows},
          {"emptyGrades", r.emptyGrades},
          {"rowsWithoutSubmission", r.rowsWithoutSubmission},
          {"submissionsWithoutRow", r.submissionsWithoutRow},
          {"ambiguousParticipants", r.ambiguousParticipants},
          {"withoutParticipantNumber", r.withoutParticipantNumber},
          {"notes", notes}};
}

GradebookReport gradebookFrom(const json& j) {
  GradebookReport r;
  r.language = j.at("language").get<std::string>();
  r.ungradedAsZero = j.at("ungradedAsZero").get<bool>();
  r.worksheet = j.at("worksheet").get<std::string>();
  r.worksheetHash = j.at("worksheetHash").get<std::string>();
  r.maximumGrade = j.at("maximumGrade").get<double>();
  r.rubricTotal = j.at("rubricTotal").get<double>();
  r.rows = j.at("rows").get<std::size_t>();
  r.emptyGrades = j.at("emptyGrades").get<std::size_t>();
  r.rowsWithoutSubmission = j.at("rowsWithoutSubmission").get<std::vector<std::string>>();
  r.submissionsWithoutRow = j.at("submissionsWithoutRow").get<std::vector<std::string>>();
  r.ambiguousParticipants = j.at("ambiguousParticipants").get<std::vector<std::string>>();
  r.withoutParticipantNumber = j.at("withoutParticipantNumber").get<std::vector<std::string>>();
  return r;
}

}  // namespace

Diagnostics removeStaleStudentFolders(const OutputFolder& out, const std::vector<std::string>& studentIds) {
  static constexpr std::array<std::string_view, 3> kReports{"report.txt", "report.json", "report.html"};
  Diagnostics notes;
  std::set<std::string> current;
  for (const std::string& id : studentIds) current.insert(report::safeFileName(id));
  Result<std::vector<FolderEntry>> entries = out.list("students");
  if (!entries) return notes;
  for (const FolderEntry& entry : *entries) {
    const std::string folder = "students/" + entry.name;
    if (!entry.folder) continue;
    out.removeLeftoverTemporaries(folder);
    if (current.count(entry.name)) continue;
    Result<std::vector<FolderEntry>> inside = out.list(folder);
    if (!inside) continue;
    const bool onlyReports = std::all_of(inside->begin(), inside->end(), [](const FolderEntry& file) {
      return !file.folder && std::find(kReports.begin(), kReports.end(), file.name) != kReports.end();
    });
    if (onlyReports && out.removeTree(folder)) continue;
    notes.push_back({Severity::Warning, {out.pathOf(folder).string(), 0, 0},
                     "left " + out.pathOf(folder).string() +
                         ": no student of this run has it, but it holds files the grader did not write",
                     "remove it yourself if it is not needed"});
  }
  return notes;
}

Result<GradebookChoice> gradebookChoice(const std::string& worksheetPath, std::string_view language,
                                        bool ungradedAsZero) {
  GradebookChoice choice;
  choice.options.ungradedAsZero = ungradedAsZero;
  choice.options.language = moodle::parseLanguage(language).value_or(moodle::Language::English);
  if (worksheetPath.empty()) return choice;
  Result<std::string> bytes = readText(worksheetPath);
  if (!bytes) return bytes.failure();
  Result<moodle::Worksheet> sheet = moodle::readWorksheet(worksheetPath, std::move(bytes).value());
  if (!sheet) return sheet.failure();
  choice.worksheet = std::move(sheet).value();
  return choice;
}

Result<GradebookReport> writeClassOutputs(const OutputFolder& out, std::vector<report::StudentRecord> records,
                                          const report::RubricStamp& rubric, const SummaryWords& words,
                                          const GradebookChoice& gradebook, const report::ResultJsonOf& resultOf) {
  std::sort(records.begin(), records.end(), [](const report::StudentRecord& a, const report::StudentRecord& b) {
    return a.student.id < b.student.id;
  });
  // results.json first: it reads every result back from the journal, the one step here that can fail for a
  // reason other than a write, and then no output of this run has replaced a previous one's yet.
  if (Result<Done> written = out.writeFileInPieces("results.json",
                                                   [&](const OutputFolder::PieceSink& put) {
                                                     return report::classResultsJson(records, rubric, resultOf, put);
                                                   });
      !written)
    return written.failure();
  Gradebook book = makeGradebook(records, rubric, gradebook);
  if (gradebook.worksheet) {
    if (Result<Done> written = out.writeFile(kSavedWorksheet, gradebook.worksheet->bytes); !written)
      return written.failure();
  }
  if (Result<Done> written = out.writeFile("gradebook.csv", book.bytes); !written) return written.failure();
  if (Result<Done> written = out.writeFile("summary.csv", report::classSummaryCsv(records)); !written)
    return written.failure();
  if (Result<Done> written =
          out.writeFile("summary.html", report::classSummaryHtml(records, rubric, words.catalogue, words.language));
      !written)
    return written.failure();
  return std::move(book.report);
}

std::string gradebookSummaryText(const GradebookReport& r) {
  const moodle::Language language = moodle::parseLanguage(r.language).value_or(moodle::Language::English);
  const moodle::LanguageStrings& words = moodle::strings(language);
  std::string out;
  if (r.worksheet.empty()) {
    out += fmt::format(
        "gradebook.csv: for Moodle in {} (upload it with Moodle in that language: its importer "
        "matches the headers \"{}\", \"{}\" and \"{}\" exactly), grades out of {} (the rubric's total)\n",
        r.language, words.identifier, words.grade, words.lastModifiedGrade,
        fmt::format("{:g}", r.rubricTotal));
    out += fmt::format(
        "  the assignment's Maximum grade in Moodle must be {:g}: Moodle skips a grade above it and does "
        "not scale; --moodle-worksheet FILE fills the worksheet Moodle gives, scaled to its maximum\n",
        r.rubricTotal);
  } else {
    out += fmt::format(
        "gradebook.csv: {} filled (headers in {}): {} row{} graded, points scaled from {:g} to the "
        "worksheet's Maximum grade {:g}\n",
        r.worksheet, r.language, r.rows, r.rows == 1 ? "" : "s", r.rubricTotal, r.maximumGrade);
    if (!r.rowsWithoutSubmission.empty())
      out += fmt::format("  {} worksheet row{} without a submission, left as {}: {}\n",
                         r.rowsWithoutSubmission.size(), r.rowsWithoutSubmission.size() == 1 ? "" : "s",
                         r.rowsWithoutSubmission.size() == 1 ? "it was" : "they were",
                         listed(r.rowsWithoutSubmission));
    if (!r.submissionsWithoutRow.empty())
      out += fmt::format(
          "  warning: {} submission{} without a row in the worksheet, not in the gradebook: {} (a "
          "participant who left the course, or a worksheet of another assignment or group?)\n",
          r.submissionsWithoutRow.size(), r.submissionsWithoutRow.size() == 1 ? "" : "s",
          listed(r.submissionsWithoutRow));
    if (!r.ambiguousParticipants.empty())
      out += fmt::format(
          "  warning: two submissions claim participant {}: their row is left as it was; grade it by hand\n",
          listed(r.ambiguousParticipants));
  }
  if (!r.withoutParticipantNumber.empty())
    out += fmt::format(
        "  warning: {} student{} without a Moodle participant number ({}): {} folder{} not named as "
        "Moodle's \"Download all submissions\" names them (Full Name_12345_assignsubmission_file_), so "
        "Moodle matches no participant and drops {} row{} without a word; grade Moodle's download, or "
        "enter {} grade{} by hand\n",
        r.withoutParticipantNumber.size(), r.withoutParticipantNumber.size() == 1 ? "" : "s",
        listed(r.withoutParticipantNumber), r.withoutParticipantNumber.size() == 1 ? "its" : "their",
        r.withoutParticipantNumber.size() == 1 ? " is" : "s are",
        r.withoutParticipantNumber.size() == 1 ? "its" : "their",
        r.withoutParticipantNumber.size() == 1 ? "" : "s",
        r.withoutParticipantNumber.size() == 1 ? "that" : "those",
        r.withoutParticipantNumber.size() == 1 ? "" : "s");
  if (r.emptyGrades > 0)
    out += fmt::format(
        "  {} student{} not graded {} an empty grade (Moodle keeps what it has) and feedback saying why{}\n",
        r.emptyGrades, r.emptyGrades == 1 ? "" : "s", r.emptyGrades == 1 ? "has" : "have",
        r.ungradedAsZero ? "" : "; --ungraded-as-zero gives them 0 instead");
  for (const Diagnostic& d : r.notes) out += "  " + formatDiagnostic(d) + "\n";
  return out;
}

Result<std::optional<moodle::Worksheet>> savedWorksheet(const fs::path& outFolder,
                                                        const GradebookReport& report) {
  if (report.worksheet.empty()) return std::optional<moodle::Worksheet>();
  const fs::path path = outFolder / kSavedWorksheet;
  Result<std::string> bytes = readText(path);
  if (!bytes) return bytes.failure();
  if (intake::hashBytes(*bytes) != report.worksheetHash)
    return fail(path.string() + " is not the worksheet this run filled (it changed)", {path.string(), 0, 0},
                "grade the shard again with the same --moodle-worksheet");
  Result<moodle::Worksheet> sheet = moodle::readWorksheet(report.worksheet, std::move(bytes).value());
  if (!sheet) return sheet.failure();
  return std::optional<moodle::Worksheet>(std::move(sheet).value());
}

Result<Done> writeManifest(const OutputFolder& out, const RunManifest& m) {
  const json j{{"schema", "grader-run/1"},
               {"grader", m.graderVersion},
               {"rubric", stampJson(m.rubric)},
               {"rubricOrigin", m.rubricOrigin},
               {"gl", m.glDescription},
               {"glslang", m.glslangVersion},
               {"host", m.host},
               {"startedAt", m.startedAt},
               {"finishedAt", m.finishedAt},
               {"shard", m.shard},
               {"mergedFrom", m.mergedFrom},
               {"students", m.students},
               {"resumed", m.resumed},
               {"gradedNow", m.gradedNow},
               {"workers", m.workers},
               {"workerStarts", m.workerStarts},
               {"mesaDefaultRuns", m.mesaDefaultRuns},
               {"sharedRuns", m.sharedRuns},
               {"seconds", m.seconds},
               {"options", m.options},
               {"attention", m.attention},
               {"peakWorkerResidentKiB", m.peakWorkerResidentKiB},
               {"peakParentResidentKiB", m.peakParentResidentKiB},
               {"gradebook", gradebookJson(m.gradebook)}};
  return out.writeFile("run-manifest.json", j.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

Result<RunManifest> readManifest(const fs::path& outFolder) {
  const fs::path path = outFolder / "run-manifest.json";
  Result<std::string> text = readText(path);
  if (!text) return text.failure();
  try {
    const json j = json::parse(*text);
    RunManifest m;
    m.graderVersion = j.at("grader").get<std::string>();
    m.rubric = stampFrom(j.at("rubric"));
    m.rubricOrigin = j.at("rubricOrigin").get<std::string>();
    m.glDescription = j.at("gl").get<std::string>();
    m.glslangVersion = j.at("glslang").get<std::string>();
    m.host = j.at("host").get<std::string>();
    m.startedAt = j.at("startedAt").get<std::string>();
    m.finishedAt = j.at("finishedAt").get<std::string>();
    m.shard = j.at("shard").get<std::string>();
    m.students = j.at("students").get<std::size_t>();
    m.workers = j.at("workers").get<std::size_t>();
    m.resumed = j.value("resumed", std::size_t{0});
    m.gradedNow = j.value("gradedNow", std::size_t{0});
    m.workerStarts = j.value("workerStarts", std::size_t{0});
    m.mesaDefaultRuns = j.value("mesaDefaultRuns", std::size_t{0});
    m.sharedRuns = j.value("sharedRuns", std::size_t{0});
    m.seconds = j.at("seconds").get<double>();
    m.peakWorkerResidentKiB = j.at("peakWorkerResidentKiB").get<std::uint64_t>();
    m.peakParentResidentKiB = j.at("peakParentResidentKiB").get<std::uint64_t>();
    m.gradebook = gradebookFrom(j.at("gradebook"));
    m.options = j.value("options", std::string());
    return m;
  } catch (const std::exception& e) {
    return fail(path.string() + " is not a grader run manifest: " + e.what(), {path.string(), 0, 0},
                "give the output folders of `grader grade` runs");
  }
}

Result<ClassResults> readClassResults(const fs::path& outFolder) {
  const fs::path path = outFolder / "results.json";
  Result<std::string> text = readText(path);
  if (!text) {
    return fail("no results.json in " + outFolder.string(), {path.string(), 0, 0},
                "give the output folders of finished `grader grade` runs");
  }
  try {
    const json j = json::parse(*text);
    if (j.at("schema").get<std::string>() != "grader-class/1") return fail(path.string() + " has an unknown schema");
    ClassResults results;
    results.rubric = stampFrom(j.at("rubric"));
    for (const json& student : j.at("students")) {
      Result<report::StudentRecord> record = report::decodeRecord(student.dump());
      if (!record) return fail(path.string() + ": " + record.diagnostics().front().message, {path.string(), 0, 0});
      results.records.push_back(std::move(record).value());
    }
    return results;
  } catch (const std::exception& e) {
    return fail(path.string() + " is not a grader results file: " + e.what(), {path.string(), 0, 0});
  }
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace grader::batch
