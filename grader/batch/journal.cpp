#include "grader/batch/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "grader/pipeline/grade_submission.h"

namespace grader::batch {

bool recordIsTheStudents(const report::StudentRecord& record) {
  return record.verdict != pipeline::verdictName(pipeline::Verdict::InternalError);
}

Result<Journal> Journal::open(const OutputFolder& folder, std::string_view name, bool resume) {
  const std::filesystem::path path = folder.pathOf(name);
  const std::string where = path.string();
  std::string existing;
  if (resume) {
    Result<std::optional<std::string>> read = folder.readFile(name);
    if (!read) return read.failure();
    existing = read->value_or("");
  }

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
  Result<UniqueFd> fd = folder.openForAppend(name, !resume);
  if (!fd) return fd.failure();
  if (::ftruncate(fd->get(), static_cast<off_t>(keep)) != 0 || ::lseek(fd->get(), 0, SEEK_END) < 0)
    return writeFailure(path, errno);
  Journal journal(std::move(fd).value(), path);
  journal.end_ = static_cast<off_t>(keep);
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

const report::StudentRecord* Journal::find(const std::string& studentId, const std::string& key) const {
  const auto found = byStudent_.find(studentId);
  if (found == byStudent_.end() || found->second.key != key || !recordIsTheStudents(found->second)) return nullptr;
  return &found->second;
}

Result<report::StudentRecord> Journal::append(const report::StudentRecord& record) {
  if (broken_) {
    return fail("the journal " + path_.string() + " could not be repaired after a failed write",
                {path_.string(), 0, 0}, "free some disk space, then run again with --resume");
  }
  const std::string encoded = report::encodeRecord(record);
  Result<report::StudentRecord> held = report::decodeRecord(encoded);
  if (!held) return held.failure();
  const std::string line = encoded + "\n";
  std::size_t written = 0;
  int error = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd_.get(), line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  if (error == 0 && ::fdatasync(fd_.get()) != 0) error = errno;
  if (error != 0) {
    // Cut the partial line off, so that a later append does not glue a record onto it.
    if (::ftruncate(fd_.get(), end_) != 0 || ::lseek(fd_.get(), end_, SEEK_SET) < 0) broken_ = true;
    return writeFailure(path_, error);
  }
  end_ += static_cast<off_t>(line.size());
  byStudent_.insert_or_assign(record.student.id, *held);
  return held;
}

}  // namespace grader::batch
