#include "grader/intake/archive.h"

#include "grader/core/file_name.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <memory>
#include <system_error>

namespace grader::intake {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kReadBlockBytes = 64 * 1024;

constexpr std::array<std::string_view, 13> kArchiveExtensions{".tar.gz", ".tgz", ".tar.bz2", ".tbz2", ".tbz",
                                                              ".tar.xz", ".txz", ".tar.zst", ".tzst", ".tar",
                                                              ".zip",    ".7z",  ".rar"};

std::string lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string_view archiveExtension(std::string_view fileName) {
  const std::string lower = lowercase(fileName);
  for (std::string_view extension : kArchiveExtensions) {
    if (lower.size() > extension.size() && lower.ends_with(extension)) return extension;
  }
  return {};
}

std::string joinParts(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) out += (out.empty() ? "" : "/") + part;
  return out;
}

fs::path toPath(const fs::path& root, const std::vector<std::string>& parts) {
  fs::path out = root;
  for (const std::string& part : parts) out /= part;
  return out;
}

/// Whether an errno libarchive reports is the system's (the file could not be opened or read) rather than its
/// own word for a malformed archive (ARCHIVE_ERRNO_FILE_FORMAT, ARCHIVE_ERRNO_MISC).
bool isSystemError(int error) {
  switch (error) {
    case EACCES:
    case EPERM:
    case EIO:
    case ENOENT:
    case ENOTDIR:
    case ENOMEM:
    case ENFILE:
    case EMFILE:
    case ELOOP:
    case EISDIR: return true;
    default: return false;
  }
}

struct ArchiveDeleter {
  void operator()(struct archive* a) const { archive_read_free(a); }
};
using ArchiveReader = std::unique_ptr<struct archive, ArchiveDeleter>;

/// Closes a file descriptor when it goes out of scope.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

std::string errorText(struct archive* a) {
  const char* text = archive_error_string(a);
  return text ? text : "unknown error";
}

ArchiveReader openArchive(const fs::path& file, std::string& error, int* openError = nullptr) {
  ArchiveReader reader(archive_read_new());
  struct archive* a = reader.get();
  archive_read_support_format_zip(a);
  archive_read_support_format_tar(a);
  archive_read_support_format_gnutar(a);
  archive_read_support_format_7zip(a);
  archive_read_support_format_rar(a);
  archive_read_support_format_rar5(a);
  archive_read_support_filter_gzip(a);
  archive_read_support_filter_bzip2(a);
  archive_read_support_filter_xz(a);
  archive_read_support_filter_lzma(a);
  archive_read_support_filter_zstd(a);
  if (archive_read_open_filename(a, file.c_str(), kReadBlockBytes) != ARCHIVE_OK) {
    error = errorText(a);
    if (openError != nullptr) *openError = archive_errno(a) > 0 && isSystemError(archive_errno(a)) ? archive_errno(a) : 0;
    return nullptr;
  }
  return reader;
}

const char* entryName(struct archive_entry* entry) {
  const char* name = archive_entry_pathname(entry);
  return name ? name : archive_entry_pathname_utf8(entry);
}

const char* symlinkTarget(struct archive_entry* entry) {
  const char* target = archive_entry_symlink(entry);
  return target ? target : archive_entry_symlink_utf8(entry);
}

const char* hardlinkTarget(struct archive_entry* entry) {
  const char* target = archive_entry_hardlink(entry);
  return target ? target : archive_entry_hardlink_utf8(entry);
}

/// Whether a relative link target, followed from the folder `from` (parts relative to the submission's
/// root), stays inside the submission.
bool staysInside(std::vector<std::string> from, const EntryPath& target) {
  if (target.absolute) return false;
  for (const std::string& part : target.parts) {
    if (part != "..") {
      from.push_back(part);
    } else if (from.empty()) {
      return false;
    } else {
      from.pop_back();
    }
  }
  return true;
}

// Messages name the archive and the entry themselves, so they carry no location.
Diagnostic warning(std::string_view /*archiveName*/, std::string message) {
  return {Severity::Warning, {}, std::move(message), ""};
}
Diagnostic note(std::string_view /*archiveName*/, std::string message) {
  return {Severity::Note, {}, std::move(message), ""};
}

std::string inQuotes(std::string_view text) {
  return "'" + std::string(text) + "'";
}

/// The refusal of an entry whose path would leave the submission, or nullopt.
std::optional<std::string> pathRefusal(const EntryPath& path, std::string_view archiveName) {
  if (path.absolute) {
    return "refused the entry " + inQuotes(path.raw) + " in " + std::string(archiveName) +
           ": its path is absolute, so it would be written outside the submission";
  }
  if (path.climbs) {
    return "refused the entry " + inQuotes(path.raw) + " in " + std::string(archiveName) +
           ": its path climbs out of its folder with '..'";
  }
  return std::nullopt;
}

enum class WriteStatus { Written, Skipped, Stopped, Damaged };

/// Writes the current entry's data to `file`, counting it against the target's limit as it goes.
WriteStatus writeEntryData(struct archive* a, struct archive_entry* entry, UnpackTarget& target,
                           const fs::path& file, const EntryPath& path, std::string_view subject,
                           std::string_view archiveName, std::vector<char>& buffer, std::string& damage) {
  const std::uint64_t limit = target.limits.maxSubmissionBytes;
  if (archive_entry_size_is_set(entry) && archive_entry_size(entry) > 0 &&
      static_cast<std::uint64_t>(archive_entry_size(entry)) > limit - std::min(limit, target.bytes)) {
    target.refusal = overBytesRefusal(subject, target.limits, path.raw);
    return WriteStatus::Stopped;
  }
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) {
    if (!nameError(ec.value())) {
      target.problem = workFolderUnwritable(file.parent_path(), ec.value());
      return WriteStatus::Stopped;
    }
    target.notes.push_back(warning(archiveName, "skipped the entry " + inQuotes(path.raw) + " in " +
                                                    std::string(archiveName) +
                                                    ": cannot create its folder (" + ec.message() + ")"));
    return WriteStatus::Skipped;
  }
  FileDescriptor out(::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644));
  if (out.get() < 0) {
    const int error = errno;
    if (error == EEXIST) {
      target.notes.push_back(note(archiveName, "skipped the second entry named " + inQuotes(path.raw) +
                                                   " in " + std::string(archiveName)));
    } else if (nameError(error)) {
      target.notes.push_back(warning(archiveName, "skipped the entry " + inQuotes(path.raw) + " in " +
                                                      std::string(archiveName) + ": " +
                                                      std::strerror(error)));
    } else {
      target.problem = workFolderUnwritable(file, error);
      return WriteStatus::Stopped;
    }
    return WriteStatus::Skipped;
  }
  const auto removePartial = [&] {
    out.close();
    fs::remove(file, ec);
  };
  for (;;) {
    const la_ssize_t read = archive_read_data(a, buffer.data(), buffer.size());
    if (read == 0) break;
    if (read < 0) {
      if (archive_errno(a) == EIO) {
        target.problem = unreadableInput(std::string(archiveName), EIO);
        removePartial();
        return WriteStatus::Stopped;
      }
      damage = errorText(a);
      removePartial();
      return WriteStatus::Damaged;
    }
    const auto size = static_cast<std::uint64_t>(read);
    if (size > limit - std::min(limit, target.bytes)) {
      target.refusal = overBytesRefusal(subject, target.limits, path.raw);
      removePartial();
      return WriteStatus::Stopped;
    }
    if (!takeRoom(target, size, subject)) {
      removePartial();
      return WriteStatus::Stopped;
    }
    target.bytes += size;
    for (std::size_t done = 0; done < size;) {
      const ssize_t written = ::write(out.get(), buffer.data() + done, size - done);
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) {
        target.problem = workFolderUnwritable(file, written < 0 ? errno : EIO);
        removePartial();
        return WriteStatus::Stopped;
      }
      done += static_cast<std::size_t>(written);
    }
  }
  if (!out.close()) {
    target.problem = workFolderUnwritable(file, errno);
    fs::remove(file, ec);
    return WriteStatus::Stopped;
  }
  return WriteStatus::Written;
}

std::string freeSpaceText(const fs::path& folder) {
  struct statvfs info {};
  if (folder.empty() || ::statvfs(folder.c_str(), &info) != 0) return "an unknown amount";
  return formatByteLimit(static_cast<std::uint64_t>(info.f_bavail) * info.f_frsize / (1024 * 1024) * 1024 * 1024);
}

}  // namespace

bool isArchiveName(std::string_view fileName) {
  return !archiveExtension(fileName).empty();
}

std::string archiveStem(std::string_view fileName) {
  return std::string(fileName.substr(0, fileName.size() - archiveExtension(fileName).size()));
}

EntryPath parseEntryPath(std::string_view raw) {
  EntryPath path;
  path.raw = std::string(raw);
  path.absolute = !raw.empty() && (raw.front() == '/' || raw.front() == '\\');
  if (raw.size() >= 2 && raw[1] == ':' &&
      ((raw[0] >= 'A' && raw[0] <= 'Z') || (raw[0] >= 'a' && raw[0] <= 'z')))
    path.absolute = true;
  std::size_t start = 0;
  while (start <= raw.size()) {
    std::size_t end = raw.find_first_of("/\\", start);
    if (end == std::string_view::npos) end = raw.size();
    const std::string_view part = raw.substr(start, end - start);
    if (!part.empty() && part != ".") {
      path.parts.emplace_back(part);
      if (part == "..") path.climbs = true;
    }
    start = end + 1;
  }
  return path;
}

std::string overBytesRefusal(std::string_view subject, const IntakeLimits& limits,
                             std::string_view stoppedAt) {
  return std::string(subject) + " is larger than the " + formatByteLimit(limits.maxSubmissionBytes) +
         " limit per submission (stopped at " + inQuotes(stoppedAt) +
         "); hand it in again without build folders, binaries or videos.";
}

std::string overEntriesRefusal(std::string_view subject, const IntakeLimits& limits,
                               std::string_view stoppedAt) {
  return std::string(subject) + " holds more than the " + std::to_string(limits.maxEntries) +
         " files allowed per submission (stopped at " + inQuotes(stoppedAt) +
         "); hand it in again without build folders.";
}

std::string damagedArchiveRefusal(std::string_view archiveName, std::string_view libarchiveMessage) {
  return std::string(archiveName) + " is damaged or is not an archive the grader can read (" +
         std::string(libarchiveMessage) + "); pack it again as a .zip and hand it in again.";
}

UnpackOutcome unpackArchive(const fs::path& archive, std::string_view archiveName, const EntryRouter& route,
                            bool classArchive) {
  const ScopedUtf8Locale utf8;
  UnpackOutcome outcome;
  std::string error;
  ArchiveReader reader = openArchive(archive, error, &outcome.openError);
  if (!reader) {
    outcome.damage = error;
    return outcome;
  }
  struct archive* a = reader.get();
  std::vector<char> buffer(kReadBlockBytes);
  const std::string name(archiveName);
  std::size_t headers = 0;  // entries whose header was read
  for (;;) {
    struct archive_entry* entry = nullptr;
    const int status = archive_read_next_header(a, &entry);
    if (status == ARCHIVE_EOF) break;
    if (status != ARCHIVE_OK && status != ARCHIVE_WARN) {
      outcome.damage = errorText(a);
      outcome.completeEntries = headers;
      break;
    }
    ++headers;
    const char* rawName = entryName(entry);
    if (!rawName) {
      Diagnostic unreadable = warning(name, "skipped an entry of " + name + " whose name cannot be read");
      (outcome.damagedTarget ? outcome.damagedTarget->notes : outcome.unrouted).push_back(unreadable);
      continue;
    }
    const EntryPath path = parseEntryPath(rawName);
    EntryRoute where = route(path);
    // Every name written is valid UTF-8: a name in a legacy code page ("Iluminaci\xa2", from an old Windows zip
    // tool) would not survive the way to the worker (its request is JSON).
    for (std::string& part : where.path) part = validUtf8(part);
    if (!where.target) {
      if (std::optional<std::string> refused = pathRefusal(path, name))
        outcome.unrouted.push_back(warning(name, *refused));
      continue;
    }
    UnpackTarget& target = *where.target;
    if (target.stopped()) continue;
    outcome.damagedTarget = &target;
    outcome.damagedEntry = path.raw;
    const std::string subject = classArchive ? target.name + " (in " + name + ")" : name;
    if (++target.entries > target.limits.maxEntries) {
      target.refusal = overEntriesRefusal(subject, target.limits, path.raw);
      if (classArchive) continue;
      break;
    }
    if (std::optional<std::string> refused = pathRefusal(path, name)) {
      target.notes.push_back(warning(name, *refused));
      continue;
    }
    if (where.path.empty()) continue;  // the student's own folder
    const std::vector<std::string> parent(where.path.begin(), where.path.end() - 1);

    if (const char* linkTarget = hardlinkTarget(entry)) {
      // A hard link names another entry of the archive: inside when that entry belongs to the same target.
      const EntryPath linked = parseEntryPath(linkTarget);
      const bool inside = !linked.absolute && !linked.climbs && route(linked).target == &target;
      if (inside) {
        target.notes.push_back(note(name, "skipped the hard link " + inQuotes(path.raw) + " -> " +
                                              inQuotes(linkTarget) + " in " + name +
                                              " (links are not unpacked; it points inside the submission)"));
      } else {
        target.notes.push_back(warning(name, "refused the hard link " + inQuotes(path.raw) + " -> " +
                                                 inQuotes(linkTarget) + " in " + name +
                                                 ": it points outside the submission"));
      }
      continue;
    }
    switch (archive_entry_filetype(entry)) {
      case AE_IFDIR: {
        std::error_code ec;
        fs::create_directories(toPath(target.root, where.path), ec);
        if (ec && !nameError(ec.value())) {
          target.problem = workFolderUnwritable(toPath(target.root, where.path), ec.value());
          if (!classArchive) return outcome;
        } else if (ec) {
          target.notes.push_back(warning(
              name, "skipped the folder " + inQuotes(path.raw) + " in " + name + ": " + ec.message()));
        }
        continue;
      }
      case AE_IFLNK: {
        const char* linkTarget = symlinkTarget(entry);
        const std::string shown = linkTarget ? linkTarget : "";
        if (staysInside(parent, parseEntryPath(shown))) {
          target.notes.push_back(
              note(name, "skipped the symbolic link " + inQuotes(path.raw) + " -> " + inQuotes(shown) +
                             " in " + name + " (links are not unpacked; it points inside the submission)"));
        } else {
          target.notes.push_back(warning(name, "refused the symbolic link " + inQuotes(path.raw) + " -> " +
                                                   inQuotes(shown) + " in " + name +
                                                   ": it points outside the submission"));
        }
        continue;
      }
      case AE_IFCHR:
      case AE_IFBLK:
        target.notes.push_back(warning(name, "refused the device file " + inQuotes(path.raw) + " in " + name +
                                                 ": device files are not unpacked"));
        continue;
      case AE_IFIFO:
        target.notes.push_back(warning(
            name, "refused the FIFO " + inQuotes(path.raw) + " in " + name + ": FIFOs are not unpacked"));
        continue;
      case AE_IFSOCK:
        target.notes.push_back(warning(
            name, "refused the socket " + inQuotes(path.raw) + " in " + name + ": sockets are not unpacked"));
        continue;
      case AE_IFREG:
        if (archive_entry_is_encrypted(entry)) {
          target.notes.push_back(warning(name, "skipped the encrypted entry " + inQuotes(path.raw) + " in " + name +
                                                   ": it cannot be read without its password"));
          continue;
        }
        break;
      default:
        target.notes.push_back(warning(name, "skipped the entry " + inQuotes(path.raw) + " in " + name +
                                                 ": it is not a regular file or folder"));
        continue;
    }

    const fs::path file = toPath(target.root, where.path);
    switch (writeEntryData(a, entry, target, file, path, subject, name, buffer, error)) {
      case WriteStatus::Written:
        ++outcome.files;
        if (target.collectArchives && isArchiveName(where.path.back()))
          target.archives.push_back(joinParts(where.path));
        break;
      case WriteStatus::Skipped:
        break;
      case WriteStatus::Stopped:
        if (!classArchive) return outcome;
        break;
      case WriteStatus::Damaged:
        outcome.damage = error;
        outcome.completeEntries = headers - 1;
        return outcome;
    }
  }
  return outcome;
}

bool unpackInto(const fs::path& archive, std::string_view archiveName, UnpackTarget& target,
                const std::vector<std::string>& into, bool incidental, std::string* damage) {
  const std::uint64_t bytesBefore = target.bytes, writtenBefore = target.written;
  const std::size_t entriesBefore = target.entries;
  const UnpackOutcome outcome = unpackArchive(
      archive, archiveName,
      [&](const EntryPath& path) {
        EntryRoute where{&target, into};
        where.path.insert(where.path.end(), path.parts.begin(), path.parts.end());
        return where;
      },
      /*classArchive=*/false);
  target.notes.insert(target.notes.end(), outcome.unrouted.begin(), outcome.unrouted.end());
  if (target.stopped()) return false;
  if (outcome.openError != 0) {
    target.problem = unreadableInput(archive, outcome.openError);
    return false;
  }
  if (outcome.damage) {
    if (!incidental || into.empty()) {
      target.refusal = damagedArchiveRefusal(archiveName, *outcome.damage);
      return false;
    }
    // Not the submission itself: left out, and what it had unpacked removed, so nothing half-unpacked is graded.
    if (damage != nullptr) *damage = *outcome.damage;
    std::error_code ec;
    fs::remove_all(toPath(target.root, into), ec);
    target.bytes = bytesBefore;
    target.entries = entriesBefore;
    if (target.budget != nullptr) target.budget->usedBytes -= std::min(target.budget->usedBytes, target.written - writtenBefore);
    target.written = writtenBefore;
    target.notes.push_back(warning(archiveName, "could not unpack " + std::string(archiveName) + " (" + *outcome.damage +
                                                    "): it is left out; if it holds your work, pack it again as a "
                                                    ".zip and hand it in again"));
    return false;
  }
  const std::string files = std::to_string(outcome.files) + (outcome.files == 1 ? " file" : " files");
  target.notes.push_back(note(archiveName, "unpacked " + std::string(archiveName) + " (" + files + ")" +
                                               (into.empty() ? "" : " into " + joinParts(into) + "/")));
  return true;
}

Result<ArchiveListing> listArchive(const fs::path& archive, std::string_view archiveName, int* openError) {
  const ScopedUtf8Locale utf8;
  std::string error;
  if (openError != nullptr) *openError = 0;
  ArchiveReader reader = openArchive(archive, error, openError);
  if (!reader) return fail(error, {std::string(archiveName), 0, 0});
  ArchiveListing listing;
  for (;;) {
    struct archive_entry* entry = nullptr;
    const int status = archive_read_next_header(reader.get(), &entry);
    if (status == ARCHIVE_EOF) break;
    if (status != ARCHIVE_OK && status != ARCHIVE_WARN) {
      if (listing.entries.empty()) {
        return fail(errorText(reader.get()), {std::string(archiveName), 0, 0});
      }
      listing.damage = errorText(reader.get());
      listing.damagedAfter = listing.entries.back().path.raw;
      break;
    }
    if (const char* name = entryName(entry)) {
      listing.entries.push_back({parseEntryPath(name), archive_entry_filetype(entry) == AE_IFDIR});
    }
  }
  return listing;
}

bool takeRoom(UnpackTarget& target, std::uint64_t size, std::string_view subject) {
  if (target.budget == nullptr) return true;
  ClassBudget& budget = *target.budget;
  if (size > budget.maxBytes - std::min(budget.maxBytes, budget.usedBytes)) {
    target.problem = classLimitReached(budget, subject);
    return false;
  }
  budget.usedBytes += size;
  target.written += size;
  return true;
}

bool nameError(int error) { return error == ENAMETOOLONG || error == EILSEQ || error == EINVAL; }

OutsideFault unreadableInput(const fs::path& path, int error) {
  const bool permissions = error == EACCES || error == EPERM;
  return {permissions ? FaultOrigin::Instructor : FaultOrigin::Machine,
          "cannot read " + path.string() + " (" + std::strerror(error) + "): " +
              (permissions ? "give the grader read access to the class's files (chmod -R a+rX), then run again with "
                             "--resume"
                           : "check the disk it is on, then run again with --resume"),
          "the grader could not read your submission: this is a problem of the grading machine, not of your work, "
          "and it will be graded again"};
}

OutsideFault workFolderUnwritable(const fs::path& path, int error) {
  const bool full = error == ENOSPC || error == EDQUOT || error == EFBIG;
  return {FaultOrigin::Machine,
          "cannot write " + path.string() + " (" + std::strerror(error) + "): " +
              (full ? "free some disk space (or give another --out), then run again with --resume"
                    : "check the output folder's disk and permissions, then run again with --resume"),
          std::string("the grader could not unpack your submission") + (full ? " (its disk was full)" : "") +
              ": this is not a problem of your work, and it will be graded again"};
}

OutsideFault classLimitReached(const ClassBudget& budget, std::string_view subject) {
  return {FaultOrigin::Instructor,
          "the class's unpacked files reached the class limit of " + formatByteLimit(budget.maxBytes) +
              " (--max-class-mib) while taking in " + std::string(subject) + "; the disk of " +
              budget.workFolder.string() + " has " + freeSpaceText(budget.workFolder) +
              " free: raise --max-class-mib or grade the class in shards (--shard K/N), then run again with --resume",
          "the grader ran out of room for the class's files before it took in yours: this is not a problem of your "
          "work, and it will be graded again"};
}

ScopedUtf8Locale::ScopedUtf8Locale() {
  for (const char* name : {"C.UTF-8", "C.utf8", "en_US.UTF-8"}) {
    locale_ = newlocale(LC_CTYPE_MASK, name, static_cast<locale_t>(nullptr));
    if (locale_) break;
  }
  if (locale_) previous_ = uselocale(locale_);
}

ScopedUtf8Locale::~ScopedUtf8Locale() {
  if (!locale_) return;
  uselocale(previous_);
  freelocale(locale_);
}

}  // namespace grader::intake
