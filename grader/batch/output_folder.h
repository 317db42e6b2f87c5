#pragma once
/// The output folder of a class run (`grade --out`, `merge --out`) as the grader writes it: one run at a time,
/// and never through a link.
///
/// The folder itself is the instructor's choice: a link given as --out is followed once, when it is opened.
/// Below it, every folder is opened from its parent's descriptor with O_NOFOLLOW, and every file is written
/// into a new file (O_CREAT | O_EXCL | O_NOFOLLOW) beside its final name, synced, then renamed over it: a link
/// planted in the folder (journal.jsonl -> a file elsewhere, students -> /etc) is refused by name or replaced,
/// never written through.
///
/// The lock is flock(2) on OUT/.grader.lock, taken without waiting when the folder is opened and held while the
/// OutputFolder lives; the kernel drops it when the process ends, however it ends (SIGKILL included), so a
/// killed run never leaves the folder locked. The file holds the holder's pid, which a second run names.

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/core/result.h"

namespace grader::batch {

/// Owns a file descriptor.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd();
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

/// One entry of a folder, links not followed.
struct FolderEntry {
  std::string name;
  bool folder = false;  ///< a real folder (not a link to one)
};

class OutputFolder {
 public:
  /// The lock file's name inside the folder.
  static constexpr std::string_view kLockFileName = ".grader.lock";

  /// Opens `path` (created with its parents when missing) and locks it for this run. Fails, writing nothing,
  /// when it cannot be created or opened, or when another run holds the lock (the message names its pid).
  static Result<OutputFolder> open(const std::filesystem::path& path);

  OutputFolder(OutputFolder&&) noexcept = default;
  OutputFolder& operator=(OutputFolder&&) noexcept = default;

  /// The folder as given: for messages.
  const std::filesystem::path& path() const { return path_; }
  /// `relative` inside the folder, for messages ("lab3/students/12345/report.txt").
  std::filesystem::path pathOf(std::string_view relative) const;

  /// Writes `bytes` to the file `relative` ("gradebook.csv", "students/12345/report.txt") atomically: readers
  /// see the old file or the new one, never a part. Missing folders are created.
  Result<Done> writeFile(std::string_view relative, std::string_view bytes) const;
  /// Takes the pieces of a file made one after another (a class's results.json, a student at a time).
  using PieceSink = std::function<Result<Done>(std::string_view piece)>;
  /// Writes the file `relative` as writeFile does, its content the pieces `produce` gives `put` in turn, so
  /// that no more than a piece is held at once. When `produce` fails, nothing is written and its failure is
  /// returned.
  Result<Done> writeFileInPieces(std::string_view relative, const std::function<Result<Done>(const PieceSink& put)>& produce) const;
  /// The file `relative`, or nullopt when there is none. A link is refused.
  Result<std::optional<std::string>> readFile(std::string_view relative) const;
  /// Removes the file (or link) `relative` when there is one.
  Result<Done> removeFile(std::string_view relative) const;
  /// Opens the file `relative` for appending and reading back (created when missing, emptied when `truncate`),
  /// never through a link. The caller owns the descriptor.
  Result<UniqueFd> openForAppend(std::string_view relative, bool truncate) const;

  /// The entries of the folder `relative` ("" for the output folder itself), sorted by name; empty when it
  /// does not exist.
  Result<std::vector<FolderEntry>> list(std::string_view relative) const;
  /// Removes the folder `relative` and everything below it when it exists; links inside are removed, not
  /// followed. A link in its place is refused.
  Result<Done> removeTree(std::string_view relative) const;
  /// Makes sure `relative` is a real folder (created when missing), not a link: the path to give code that
  /// works with paths (intake's work folder).
  Result<std::filesystem::path> realFolder(std::string_view relative) const;

  /// Removes the temporary files (".NAME.tmp-*") that runs killed while writing left in `relative`.
  void removeLeftoverTemporaries(std::string_view relative) const;

 private:
  OutputFolder(std::filesystem::path path, UniqueFd folder, UniqueFd lock)
      : path_(std::move(path)), folder_(std::move(folder)), lock_(std::move(lock)) {}

  /// The descriptor of the folder `parts` (relative), opened without following links, created when `create`.
  /// Fails naming the part that is a link or not a folder.
  Result<UniqueFd> openFolder(const std::vector<std::string>& parts, bool create) const;

  std::filesystem::path path_;
  UniqueFd folder_;
  UniqueFd lock_;
};

/// Why a write into `path` failed, for the instructor, with what to do (free disk space, fix permissions).
Failure writeFailure(const std::filesystem::path& path, int error);

}  // namespace grader::batch
