#include "grader/intake/archive.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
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

ArchiveReader openArchive(const fs::path& file, std::string& error) {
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

enum class WriteStatus { Written, Skipped, Refused, Damaged };

/// Writes the current entry's data to `file`, counting it against the target's limit as it goes.
WriteStatus writeEntryData(struct archive* a, struct archive_entry* entry, UnpackTarget& target,
                           const fs::path& file, const EntryPath& path, std::string_view subject,
                           std::string_view archiveName, std::vector<char>& buffer, std::string& damage) {
  const std::uint64_t limit = target.limits.maxSubmissionBytes;
  if (archive_entry_size_is_set(entry) && archive_entry_size(entry) > 0 &&
      static_cast<std::uint64_t>(archive_entry_size(entry)) > limit - std::min(limit, target.bytes)) {
    target.refusal = overBytesRefusal(subject, target.limits, path.raw);
    return WriteStatus::Refused;
  }
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) {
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
    } else {
      target.notes.push_back(warning(archiveName, "skipped the entry " + inQuotes(path.raw) + " in " +
                                                      std::string(archiveName) + ": " +
                                                      std::strerror(error)));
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
      damage = errorText(a);
      removePartial();
      return WriteStatus::Damaged;
    }
    const auto size = static_cast<std::uint64_t>(read);
    if (size > limit - std::min(limit, target.bytes)) {
      target.refusal = overBytesRefusal(subject, target.limits, path.raw);
      removePartial();
      return WriteStatus::Refused;
    }
    target.bytes += size;
    for (std::size_t done = 0; done < size;) {
      const ssize_t written = ::write(out.get(), buffer.data() + done, size - done);
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) {
        target.refusal = "could not write " + inQuotes(path.raw) + " from " + std::string(archiveName) +
                         " into the work folder (" + std::strerror(errno) + "); this is the grader's problem";
        removePartial();
        return WriteStatus::Refused;
      }
      done += static_cast<std::size_t>(written);
    }
  }
  if (!out.close()) {
    target.refusal = "could not write " + inQuotes(path.raw) + " from " + std::string(archiveName) +
                     " into the work folder; this is the grader's problem";
    return WriteStatus::Refused;
  }
  return WriteStatus::Written;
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
  ArchiveReader reader = openArchive(archive, error);
  if (!reader) {
    outcome.damage = error;
    return outcome;
  }
  struct archive* a = reader.get();
  std::vector<char> buffer(kReadBlockBytes);
  const std::string name(archiveName);
  for (;;) {
    struct archive_entry* entry = nullptr;
    const int status = archive_read_next_header(a, &entry);
    if (status == ARCHIVE_EOF) break;
    if (status != ARCHIVE_OK && status != ARCHIVE_WARN) {
      outcome.damage = errorText(a);
      break;
    }
    const char* rawName = entryName(entry);
    if (!rawName) {
      Diagnostic unreadable = warning(name, "skipped an entry of " + name + " whose name cannot be read");
      (outcome.damagedTarget ? outcome.damagedTarget->notes : outcome.unrouted).push_back(unreadable);
      continue;
    }
    const EntryPath path = parseEntryPath(rawName);
    const EntryRoute where = route(path);
    if (!where.target) {
      if (std::optional<std::string> refused = pathRefusal(path, name))
        outcome.unrouted.push_back(warning(name, *refused));
      continue;
    }
    UnpackTarget& target = *where.target;
    if (target.refusal) continue;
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
        if (ec) {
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
      case WriteStatus::Refused:
        if (!classArchive) return outcome;
        break;
      case WriteStatus::Damaged:
        outcome.damage = error;
        return outcome;
    }
  }
  return outcome;
}

void unpackInto(const fs::path& archive, std::string_view archiveName, UnpackTarget& target,
                const std::vector<std::string>& into) {
  const UnpackOutcome outcome = unpackArchive(
      archive, archiveName,
      [&](const EntryPath& path) {
        EntryRoute where{&target, into};
        where.path.insert(where.path.end(), path.parts.begin(), path.parts.end());
        return where;
      },
      /*classArchive=*/false);
  target.notes.insert(target.notes.end(), outcome.unrouted.begin(), outcome.unrouted.end());
  if (target.refusal) return;
  if (outcome.damage) {
    target.refusal = damagedArchiveRefusal(archiveName, *outcome.damage);
    return;
  }
  const std::string files = std::to_string(outcome.files) + (outcome.files == 1 ? " file" : " files");
  target.notes.push_back(note(archiveName, "unpacked " + std::string(archiveName) + " (" + files + ")" +
                                               (into.empty() ? "" : " into " + joinParts(into) + "/")));
}

Result<ArchiveListing> listArchive(const fs::path& archive, std::string_view archiveName) {
  const ScopedUtf8Locale utf8;
  std::string error;
  ArchiveReader reader = openArchive(archive, error);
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
