#include "grader/batch/class_outputs.h"

#include <fcntl.h>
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

#include "grader/report/html_report.h"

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
                                 const pipeline::SubmissionResult& result, const report::ReportContext& context,
                                 bool html) {
  const std::string source = pipeline::shaderTextForQuoting(result);
  const std::string text = report::textReport(result, context, source, {false, true});
  if (Result<Done> written = out.writeFile(folder + "/report.txt", text); !written) return written;
  if (Result<Done> written = out.writeFile(folder + "/report.json", report::jsonReport(result, context)); !written)
    return written;
  if (!html) return out.removeFile(folder + "/report.html");
  Result<std::string> page = report::htmlReport(result, context, source, report::makePictures(setup, result));
  // Pictures that could not be encoded are the grader's trouble, not a reason to stop the class: the page says
  // everything else (as `check` does).
  if (!page) page = report::htmlReport(result, context, source, {});
  if (!page) return page.failure();
  return out.writeFile(folder + "/report.html", *page);
}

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

Result<Done> writeClassOutputs(const OutputFolder& out, std::vector<report::StudentRecord> records,
                               const report::RubricStamp& rubric, const SummaryWords& words) {
  std::sort(records.begin(), records.end(), [](const report::StudentRecord& a, const report::StudentRecord& b) {
    return a.student.id < b.student.id;
  });
  if (Result<Done> written = out.writeFile("gradebook.csv", report::gradebookCsv(records)); !written) return written;
  if (Result<Done> written = out.writeFile("results.json", report::classResultsJson(records, rubric)); !written)
    return written;
  if (Result<Done> written = out.writeFile("summary.csv", report::classSummaryCsv(records)); !written) return written;
  return out.writeFile("summary.html", report::classSummaryHtml(records, rubric, words.catalogue, words.language));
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
               {"seconds", m.seconds},
               {"options", m.options},
               {"attention", m.attention},
               {"peakWorkerResidentKiB", m.peakWorkerResidentKiB},
               {"peakParentResidentKiB", m.peakParentResidentKiB}};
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
    m.seconds = j.at("seconds").get<double>();
    m.peakWorkerResidentKiB = j.at("peakWorkerResidentKiB").get<std::uint64_t>();
    m.peakParentResidentKiB = j.at("peakParentResidentKiB").get<std::uint64_t>();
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
