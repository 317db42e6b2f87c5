#pragma once
/// Safe unpacking of archives with libarchive's reading API, for the intake stage. Nothing is written
/// outside a target's folder: entries with an absolute path or a ".." component are refused, symbolic and
/// hard links are never created (refused when they point outside the submission, skipped with a note when
/// inside), device files, FIFOs and sockets are refused; files are created with O_EXCL | O_NOFOLLOW, and
/// every target's size and entry count are checked while its data is read, so an archive bomb stops early.
///
/// Formats read: zip, tar (ustar, pax, GNU), 7z, rar; compressions: gzip, bzip2, xz, lzma, zstd. Not
/// libarchive's format_all: its mtree reader takes file contents from the grading machine's own disk.

#include <locale.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/core/outside_fault.h"
#include "grader/core/result.h"
#include "grader/intake/intake.h"

namespace grader::intake {

/// True for the names intake unpacks (case-insensitive): .zip, .tar, .tar.gz, .tgz, .tar.bz2, .tbz2,
/// .tar.xz, .txz, .tar.zst, .7z, .rar.
bool isArchiveName(std::string_view fileName);
/// The name without its archive extension ("lab3.tar.gz" -> "lab3"); the name itself when it has none.
std::string archiveStem(std::string_view fileName);

/// An archive entry's path as intake judges it.
struct EntryPath {
  std::string raw;                 ///< as the archive names it, for messages
  std::vector<std::string> parts;  ///< split on '/' and '\\', without empty and "." parts; ".." kept
  bool absolute = false;           ///< began with '/', '\\' or a drive letter ("C:")
  bool climbs = false;             ///< holds a ".." part
};
EntryPath parseEntryPath(std::string_view raw);

/// The room the whole class may take in the work folder (IntakeLimits::maxClassBytes), shared by every student's
/// target: bytes written, less those of students whose folders were removed again.
struct ClassBudget {
  std::uint64_t maxBytes = UINT64_MAX;
  std::uint64_t usedBytes = 0;
  std::filesystem::path workFolder;  ///< for the free space a message reports
};

/// One student's destination, shared by every archive and file unpacked for them: what was written so far
/// and what may still be written (IntakeLimits).
struct UnpackTarget {
  std::filesystem::path root;  ///< the student's folder in the work folder; created when first needed
  std::string name;            ///< names the submission in refusals when it comes from a class archive
  IntakeLimits limits;
  std::uint64_t bytes = 0;  ///< bytes of the files written into root
  std::size_t entries = 0;  ///< entries unpacked or files copied
  Diagnostics notes;
  std::optional<std::string> refusal;  ///< the student's doing (damaged, over a limit): nothing more is written
  /// Not the student's doing: the input could not be read, the work folder could not be written, the class
  /// limit was reached. Once set, nothing more is written for this target.
  std::optional<OutsideFault> problem;
  ClassBudget* budget = nullptr;  ///< the class's room, when the target writes into the work folder
  std::uint64_t written = 0;      ///< bytes this target wrote into the work folder (counted in budget)
  bool stopped() const { return refusal || problem; }
  bool collectArchives = false;        ///< record the archive files written, to unpack them afterwards
  std::vector<std::string> archives;   ///< generic paths (relative to root) of archive files written
};

/// Where an entry goes: a target and a path inside its root (as parts; still holding the entry's ".." or
/// coming from an absolute path when the entry is refused), or nowhere (target nullptr: ignored).
struct EntryRoute {
  UnpackTarget* target = nullptr;
  std::vector<std::string> path;
};
using EntryRouter = std::function<EntryRoute(const EntryPath&)>;

struct UnpackOutcome {
  std::optional<std::string> damage;      ///< libarchive's message when reading stopped on an error
  UnpackTarget* damagedTarget = nullptr;  ///< whose entry was being read then (or the last one routed)
  std::string damagedEntry;               ///< that entry's name, when known
  Diagnostics unrouted;                   ///< refused entries that no target claims
  std::size_t files = 0;                  ///< regular files written
  int openError = 0;                      ///< the errno when the archive could not even be opened (EACCES, EIO)
  /// With damage: how many entries, in the archive's order, were read whole before it (the later ones were
  /// not, or only in part).
  std::size_t completeEntries = 0;
};

/// Unpacks `archive` (named `archiveName` in messages), sending each entry where `route` says. A class
/// archive (`classArchive`) goes on past a target's refusal and names the target in its refusal; otherwise
/// unpacking stops at the first refusal and names the archive. Damage is reported in the outcome, not as
/// a refusal.
UnpackOutcome unpackArchive(const std::filesystem::path& archive, std::string_view archiveName,
                            const EntryRouter& route, bool classArchive);

/// Unpacks every entry of `archive` into target.root / `into` (parts); notes "unpacked ..." when done. Over a
/// limit the target is refused; an archive that cannot be read for a reason outside the student's (permission
/// denied, an I/O error) or a work folder that cannot be written sets target.problem. A damaged archive
/// refuses the target, unless `incidental`: an archive the student uploaded among other files (an old zip, a
/// file merely named .zip) is then left out with a warning, what it had unpacked removed again, and false
/// returned. The caller removes root when the target is refused or has a problem.
/// `damage`, when given, gets libarchive's message for a damaged incidental archive.
bool unpackInto(const std::filesystem::path& archive, std::string_view archiveName, UnpackTarget& target,
                const std::vector<std::string>& into, bool incidental = false, std::string* damage = nullptr);

/// An archive's entries without their data, to decide the layout of a class archive.
struct ListedEntry {
  EntryPath path;
  bool directory = false;
};
struct ArchiveListing {
  std::vector<ListedEntry> entries;
  std::optional<std::string> damage;  ///< libarchive's message when listing stopped on an error
  std::string damagedAfter;           ///< the last entry listed before the damage ("" if none)
};
/// Fails (with libarchive's message) when the archive cannot be opened or its first entry cannot be read.
/// `openError`, when given, gets the errno of a failed open (0 when the file opened but is not a readable
/// archive): EACCES is the instructor's permissions, not a damaged archive.
Result<ArchiveListing> listArchive(const std::filesystem::path& archive, std::string_view archiveName,
                                   int* openError = nullptr);

/// The outside faults of intake (core/outside_fault.h), for the instructor and the student:
/// `path` of the input could not be read (the instructor's permissions, or the disk)...
OutsideFault unreadableInput(const std::filesystem::path& path, int error);
/// ...`path` in the work folder could not be written (a full disk, most likely)...
OutsideFault workFolderUnwritable(const std::filesystem::path& path, int error);
/// ...or the class's room (--max-class-mib) was used up while taking in `subject`.
OutsideFault classLimitReached(const ClassBudget& budget, std::string_view subject);

/// Counts `size` more bytes that `target` writes into the work folder against the class's room (target.budget);
/// false, with target.problem set (classLimitReached naming `subject`), when there is no room left.
bool takeRoom(UnpackTarget& target, std::uint64_t size, std::string_view subject);

/// Whether a failure to create a file or folder named by an archive entry comes from the name itself
/// (ENAMETOOLONG, EILSEQ, EINVAL: the entry is skipped with a warning) rather than from the disk.
bool nameError(int error);

/// Refusals over a limit: "<subject> is larger than the 64 MiB limit per submission (stopped at 'x'); ..."
/// and "<subject> holds more than the 20000 files allowed per submission (stopped at 'x'); ...".
std::string overBytesRefusal(std::string_view subject, const IntakeLimits& limits,
                             std::string_view stoppedAt);
std::string overEntriesRefusal(std::string_view subject, const IntakeLimits& limits,
                               std::string_view stoppedAt);

/// The refusal of a damaged archive, naming it and what libarchive said.
std::string damagedArchiveRefusal(std::string_view archiveName, std::string_view libarchiveMessage);

/// libarchive converts entry names between UTF-8 and the current locale's charset; in the "C" locale
/// (every program's until it calls setlocale) a non-ASCII name cannot be converted and is lost. While alive,
/// this thread's LC_CTYPE is UTF-8 (C.UTF-8); the process-wide locale is left alone.
class ScopedUtf8Locale {
 public:
  ScopedUtf8Locale();
  ~ScopedUtf8Locale();
  ScopedUtf8Locale(const ScopedUtf8Locale&) = delete;
  ScopedUtf8Locale& operator=(const ScopedUtf8Locale&) = delete;

 private:
  locale_t locale_ = nullptr;
  locale_t previous_ = nullptr;
};

}  // namespace grader::intake
