#include "grader/batch/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "grader/pipeline/grade_submission.h"

namespace grader::batch {

bool recordIsTheStudents(const report::StudentRecord& record) {
  return record.verdict != pipeline::verdictName(pipeline::Verdict::InternalError);
}

Result<Journal> Journal::open(const OutputFolder& folder, std::string_view name, bool resume) {
  const std::filesystem::path path = folder.pathOf(name);
  const std::string where = path.string();
  Result<UniqueFd> fd = folder.openForAppend(name, !resume);
  if (!fd) return fd.failure();
  Journal journal(std::move(fd).value(), path);

  // Read back a block at a time, a line at a time: only where each student's last line is stays in memory.
  off_t lineStart = 0;  // of the line being read
  std::string line;
  int number = 1;
  std::string block(1 << 16, '\0');
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(journal.fd_.get(), block.data(), block.size(), at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("cannot read the journal " + where + ": " + std::strerror(errno), {where, 0, 0},
                           "check the output folder's permissions and the disk, then run again with --resume");
    if (n == 0) break;
    const char* const begin = block.data();
    const char* const stop = begin + n;
    for (const char* piece = begin; piece < stop;) {
      const char* newline = static_cast<const char*>(std::memchr(piece, '\n', static_cast<std::size_t>(stop - piece)));
      line.append(piece, newline != nullptr ? newline : stop);
      if (newline == nullptr) break;
      piece = newline + 1;
      if (!line.empty()) {
        Result<report::StudentRecord> record = report::decodeRecord(line);
        if (!record) {
          journal.notes_.push_back({Severity::Warning, {where, number, 0},
                                    "skipped an unreadable journal line (" + record.diagnostics().front().message +
                                        "): that submission is graded again",
                                    ""});
        } else {
          journal.byStudent_.insert_or_assign(
              record->student.id, Line{lineStart, line.size(), record->key, recordIsTheStudents(*record)});
        }
      }
      line.clear();
      ++number;
      lineStart = at + (piece - begin);
    }
    at += n;
  }
  // A torn last line (no newline) is cut off before appending, so the next record starts on its own line.
  if (!line.empty()) {
    journal.notes_.insert(journal.notes_.begin(), Diagnostic{Severity::Note, {where, 0, 0},
                              "the journal's last line was cut off (the run was stopped while writing it): that "
                              "submission is graded again",
                              ""});
  }
  if (::ftruncate(journal.fd_.get(), lineStart) != 0 || ::lseek(journal.fd_.get(), 0, SEEK_END) < 0)
    return writeFailure(path, errno);
  journal.end_ = lineStart;
  return journal;
}

Result<report::StudentRecord> Journal::readBack(const Line& line) const {
  std::string text(line.length, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::pread(fd_.get(), text.data() + got, text.size() - got, line.offset + static_cast<off_t>(got));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      return fail("cannot read back the journal " + path_.string() + ": " +
                      (n < 0 ? std::string(std::strerror(errno)) : std::string("it is shorter than it was")),
                  {path_.string(), 0, 0}, "check the output folder and the disk, then run again with --resume");
    }
    got += static_cast<std::size_t>(n);
  }
  return report::decodeRecord(text);
}

std::optional<report::StudentRecord> Journal::find(const std::string& studentId, const std::string& key) const {
  const auto found = byStudent_.find(studentId);
  if (found == byStudent_.end() || found->second.key != key || !found->second.theStudents) return std::nullopt;
  Result<report::StudentRecord> record = readBack(found->second);
  if (!record || record->student.id != studentId || record->key != key) return std::nullopt;
  std::string().swap(record->resultJson);  // its memory too (clear() and assigning "" keep the capacity)
  return std::move(record).value();
}

Result<std::string> Journal::resultJson(const std::string& studentId) const {
  const auto found = byStudent_.find(studentId);
  if (found == byStudent_.end())
    return fail("the journal " + path_.string() + " holds no record of " + studentId, {path_.string(), 0, 0},
                "run again with --resume");
  Result<report::StudentRecord> record = readBack(found->second);
  if (!record) return record.failure();
  if (record->student.id != studentId)
    return fail("the journal " + path_.string() + " changed while the run was writing it", {path_.string(), 0, 0},
                "make sure no other program writes into the output folder, then run again with --resume");
  return std::move(record->resultJson);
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
  // Indexed by the id as the line holds it (encodeRecord replaces what is not UTF-8), as open() indexes it.
  byStudent_.insert_or_assign(held->student.id, Line{end_, encoded.size(), held->key, recordIsTheStudents(*held)});
  end_ += static_cast<off_t>(line.size());
  std::string().swap(held->resultJson);  // its memory too (clear() and assigning "" keep the capacity)
  return held;
}

}  // namespace grader::batch
