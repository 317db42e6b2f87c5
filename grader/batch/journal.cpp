#include "grader/batch/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace grader::batch {
namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Result<Journal> Journal::open(const std::filesystem::path& path, bool resume) {
  const std::string where = path.string();
  std::string existing;
  std::error_code ec;
  if (resume && std::filesystem::exists(path, ec)) existing = readAll(path);

  // A torn last line (no newline) is cut off before appending, so the next record starts on its own line.
  Diagnostics notes;
  std::size_t keep = existing.rfind('\n');
  keep = keep == std::string::npos ? 0 : keep + 1;
  if (keep < existing.size()) {
    notes.push_back({Severity::Note, {where, 0, 0},
                     "the journal's last line was cut off (the run was stopped while writing it): that submission is "
                     "graded again",
                     ""});
  }
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (resume ? 0 : O_TRUNC);
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    return fail("cannot open the journal " + where + ": " + std::strerror(errno), {where, 0, 0},
                "check that the output folder is writable");
  }
  if (::ftruncate(fd, static_cast<off_t>(keep)) != 0 || ::lseek(fd, 0, SEEK_END) < 0) {
    const int error = errno;
    ::close(fd);
    return fail("cannot prepare the journal " + where + ": " + std::strerror(error), {where, 0, 0});
  }
  Journal journal(fd, path);
  journal.notes_ = std::move(notes);
  std::istringstream lines(existing.substr(0, keep));
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.empty()) continue;
    Result<report::StudentRecord> record = report::decodeRecord(line);
    if (!record) {
      journal.notes_.push_back({Severity::Warning, {where, number, 0},
                                "skipped an unreadable journal line (" + record.diagnostics().front().message +
                                    "): that submission is graded again",
                                ""});
      continue;
    }
    const std::string id = record->student.id;
    journal.byStudent_.insert_or_assign(id, std::move(record).value());
  }
  return journal;
}

Journal::Journal(Journal&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      byStudent_(std::move(other.byStudent_)),
      notes_(std::move(other.notes_)) {}

Journal& Journal::operator=(Journal&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
    byStudent_ = std::move(other.byStudent_);
    notes_ = std::move(other.notes_);
  }
  return *this;
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

const report::StudentRecord* Journal::find(const std::string& studentId, const std::string& key) const {
  const auto found = byStudent_.find(studentId);
  return found != byStudent_.end() && found->second.key == key ? &found->second : nullptr;
}

Result<Done> Journal::append(const report::StudentRecord& record) {
  const std::string line = report::encodeRecord(record) + "\n";
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      return fail("cannot write the journal " + path_.string() + ": " + std::strerror(errno), {path_.string(), 0, 0},
                  "free some disk space, then run again with --resume");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd_) != 0)
    return fail("cannot sync the journal " + path_.string() + ": " + std::strerror(errno), {path_.string(), 0, 0});
  byStudent_.insert_or_assign(record.student.id, record);
  return Done{};
}

}  // namespace grader::batch
