#pragma once
/// The batch journal: one line of JSON per finished submission (a report::StudentRecord), appended, flushed
/// and synced to disk before the next. A batch killed at any moment (SIGKILL included) loses at most the
/// line it was writing; --resume reads the journal back and grades only what it does not hold.
///
/// What --resume takes from the journal: a record whose key matches (the same files, rubric, grader and
/// grading options) and whose result is the student's own doing. A record of a submission that was not graded
/// for a reason outside the student's work (verdict internal-error: the machine, the grader, the instructor's
/// input) is graded again on every resume until it is graded. A timed-out record is kept: its budget is
/// processor time, which the machine's load does not use up, and it was already run twice, the second time
/// alone (class_grading.h); running it again would give the same verdict at twice its budget's cost.
///
/// The journal keeps in memory only where each student's last line is, not the records: a class of thousands
/// is read back from the file a record at a time (find, resultJson), so the grader's memory does not grow
/// with the class.

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/batch/output_folder.h"
#include "grader/core/result.h"
#include "grader/report/class_report.h"

namespace grader::batch {

class Journal {
 public:
  /// Opens the journal `name` in `folder` for appending, creating it, never through a link. `resume`: its
  /// records are kept; a torn last line (a run killed while writing it) is cut off, with a note. Otherwise it
  /// starts empty.
  static Result<Journal> open(const OutputFolder& folder, std::string_view name, bool resume);

  Journal(Journal&& other) noexcept = default;
  Journal& operator=(Journal&& other) noexcept = default;
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// The record of `studentId` with journal key `key` that --resume may reuse (the last one appended wins):
  /// none when the journal holds none, or only one that was not the student's doing (see above), or when its
  /// line can no longer be read back (then the submission is graded again).
  std::optional<report::StudentRecord> find(const std::string& studentId, const std::string& key) const;

  /// The grader-result/1 document (StudentRecord::resultJson) of the last record appended or read for
  /// `studentId`, read back from the file. Fails naming the journal when there is none or it cannot be read.
  Result<std::string> resultJson(const std::string& studentId) const;

  /// Appends `record`, durably: written, then fsync'ed. Returns the record as the journal holds it, i.e. as
  /// --resume will read it back (names already valid UTF-8 stay as they are; report::encodeRecord replaces
  /// what is not), without its resultJson (read it back with resultJson()): the caller writes the class
  /// outputs from it, so a resumed run writes the same bytes.
  /// When the write fails (a full disk), the partial line is cut off again before the failure is returned.
  /// Not thread-safe: the caller serialises appends, and find() and resultJson() (which read the index that
  /// append() changes) never run at the same time as one.
  Result<report::StudentRecord> append(const report::StudentRecord& record);

  /// What opening found worth telling: a torn line cut off, unreadable lines skipped.
  const Diagnostics& notes() const { return notes_; }
  std::size_t size() const { return byStudent_.size(); }

 private:
  Journal(UniqueFd fd, std::filesystem::path path) : fd_(std::move(fd)), path_(std::move(path)) {}

  UniqueFd fd_;
  std::filesystem::path path_;
  off_t end_ = 0;       ///< the journal's length: where the next line goes
  bool broken_ = false; ///< a failed append could not be cut off again: no line may follow it
  /// Where a student's last line is, and what find() decides on without reading it.
  struct Line {
    off_t offset = 0;
    std::size_t length = 0;  ///< without its newline
    std::string key;
    bool theStudents = false;  ///< recordIsTheStudents
  };
  /// The record on `line`, read back from the file.
  Result<report::StudentRecord> readBack(const Line& line) const;

  std::map<std::string, Line> byStudent_;  ///< student id -> its last line
  Diagnostics notes_;
};

/// Whether a record is the student's own doing (graded, or a verdict about their work) rather than a
/// submission not graded for a reason outside it.
bool recordIsTheStudents(const report::StudentRecord& record);

}  // namespace grader::batch
