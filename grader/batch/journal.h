#pragma once
/// The batch journal: one line of JSON per finished submission (a report::StudentRecord), appended, flushed
/// and synced to disk before the next. A batch killed at any moment (SIGKILL included) loses at most the
/// line it was writing; --resume reads the journal back and grades only what it does not hold.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "grader/core/result.h"
#include "grader/report/class_report.h"

namespace grader::batch {

class Journal {
 public:
  /// Opens the journal at `path` for appending, creating it. `resume`: its records are kept; a torn last line
  /// (a run killed while writing it) is cut off, with a note. Otherwise it starts empty.
  static Result<Journal> open(const std::filesystem::path& path, bool resume);

  Journal(Journal&& other) noexcept;
  Journal& operator=(Journal&& other) noexcept;
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  ~Journal();

  /// The record of `studentId` with journal key `key`, when the journal holds one (the last one appended wins).
  const report::StudentRecord* find(const std::string& studentId, const std::string& key) const;

  /// Appends `record`, durably: written, then fsync'ed. Not thread-safe: the caller serialises appends.
  Result<Done> append(const report::StudentRecord& record);

  /// What opening found worth telling: a torn line cut off, unreadable lines skipped.
  const Diagnostics& notes() const { return notes_; }
  std::size_t size() const { return byStudent_.size(); }

 private:
  Journal(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}

  int fd_ = -1;
  std::filesystem::path path_;
  std::map<std::string, report::StudentRecord> byStudent_;  ///< student id -> its last record
  Diagnostics notes_;
};

}  // namespace grader::batch
