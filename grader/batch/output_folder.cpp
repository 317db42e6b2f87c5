#include "grader/batch/output_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace grader::batch {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitRelative(std::string_view relative) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= relative.size()) {
    const std::size_t slash = relative.find('/', start);
    const std::size_t end = slash == std::string_view::npos ? relative.size() : slash;
    if (end > start) parts.emplace_back(relative.substr(start, end - start));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return parts;
}

std::string joined(const std::vector<std::string>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

bool isLink(int folder, const std::string& name) {
  struct stat info {};
  return ::fstatat(folder, name.c_str(), &info, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(info.st_mode);
}

/// Why `path` cannot be used: a link, or not a folder.
Failure notAFolder(const fs::path& path, bool link) {
  return fail(path.string() + (link ? " is a symbolic link" : " is not a folder") +
                  ": the grader never writes through links or over files it did not make in its output folder",
              {path.string(), 0, 0}, "remove it (or give another --out), then run again");
}

Failure linkRefused(const fs::path& path) {
  return fail(path.string() + " is a symbolic link: the grader never reads or writes through links in its output folder",
              {path.string(), 0, 0}, "remove it (or give another --out), then run again");
}

/// Writes all of `bytes` to `fd`; the errno of the failure otherwise.
int writeAll(int fd, std::string_view bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

/// Removes everything inside the open folder `folder`, links not followed. The first errno that stopped it, or 0.
int removeContents(int folder) {
  const int listing = ::fcntl(folder, F_DUPFD_CLOEXEC, 0);
  if (listing < 0) return errno;
  DIR* dir = ::fdopendir(listing);
  if (dir == nullptr) {
    const int error = errno;
    ::close(listing);
    return error;
  }
  std::vector<std::string> names;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  int firstError = 0;
  for (const std::string& name : names) {
    struct stat info {};
    if (::fstatat(folder, name.c_str(), &info, AT_SYMLINK_NOFOLLOW) != 0) continue;
    if (S_ISDIR(info.st_mode)) {
      const UniqueFd inner(::openat(folder, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
      if (inner) {
        const int error = removeContents(inner.get());
        if (error != 0 && firstError == 0) firstError = error;
      }
      if (::unlinkat(folder, name.c_str(), AT_REMOVEDIR) != 0 && firstError == 0) firstError = errno;
    } else if (::unlinkat(folder, name.c_str(), 0) != 0 && firstError == 0) {
      firstError = errno;
    }
  }
  return firstError;
}

std::string temporaryName(const std::string& name) {
  return "." + name + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(::syscall(SYS_gettid));
}

bool isTemporaryName(const std::string& name) {
  return name.size() > 1 && name.front() == '.' && name.find(".tmp-") != std::string::npos;
}

}  // namespace

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

Failure writeFailure(const fs::path& path, int error) {
  std::string hint;
  switch (error) {
    case ENOSPC:
    case EDQUOT:
    case EFBIG: hint = "free some disk space (or give another --out), then run again with --resume"; break;
    case EACCES:
    case EPERM:
    case EROFS: hint = "make the output folder writable for the grader, then run again with --resume"; break;
    case ELOOP: hint = "remove the symbolic link, then run again with --resume"; break;
    default: hint = "check the output folder and its disk, then run again with --resume";
  }
  return fail("cannot write " + path.string() + ": " + std::strerror(error), {path.string(), 0, 0}, hint);
}

Result<OutputFolder> OutputFolder::open(const fs::path& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  UniqueFd folder(::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!folder) {
    const int error = errno;
    if (error == ENOTDIR) return fail(path.string() + " is not a folder", {path.string(), 0, 0}, "give --out a folder");
    return fail("cannot open the output folder " + path.string() + ": " +
                    std::strerror(ec ? ec.value() : error),
                {path.string(), 0, 0}, "give --out a folder the grader may create and write");
  }
  const fs::path lockPath = path / kLockFileName;
  UniqueFd lock(::openat(folder.get(), std::string(kLockFileName).c_str(),
                         O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644));
  if (!lock) {
    if (errno == ELOOP) return linkRefused(lockPath);
    return writeFailure(lockPath, errno);
  }
  struct stat info {};
  if (::fstat(lock.get(), &info) != 0 || !S_ISREG(info.st_mode)) return notAFolder(lockPath, false);
  if (::flock(lock.get(), LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) {
      return fail("cannot lock the output folder " + path.string() + ": " + std::strerror(errno),
                  {lockPath.string(), 0, 0}, "give --out a folder on a local disk");
    }
    char text[32] = {};
    const ssize_t n = ::pread(lock.get(), text, sizeof text - 1, 0);
    std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
    holder.erase(std::remove_if(holder.begin(), holder.end(), [](char c) { return c < '0' || c > '9'; }),
                 holder.end());
    return fail("another grader run" + (holder.empty() ? std::string() : " (pid " + holder + ")") +
                    " is using the output folder " + path.string() +
                    ": two runs into one folder would overwrite each other's files",
                {path.string(), 0, 0}, "wait for it to finish, or give this run another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock.get(), 0) != 0 || ::pwrite(lock.get(), pid.data(), pid.size(), 0) < 0)
    return writeFailure(lockPath, errno);
  return OutputFolder(path, std::move(folder), std::move(lock));
}

fs::path OutputFolder::pathOf(std::string_view relative) const {
  fs::path out = path_;
  for (const std::string& part : splitRelative(relative)) out /= part;
  return out;
}

Result<UniqueFd> OutputFolder::openFolder(const std::vector<std::string>& parts, bool create) const {
  UniqueFd current(::fcntl(folder_.get(), F_DUPFD_CLOEXEC, 0));
  if (!current) return writeFailure(path_, errno);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part == "." || part == "..") return fail("bad folder name '" + part + "' in the output folder");
    UniqueFd next(::openat(current.get(), part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (!next && errno == ENOENT && create) {
      if (::mkdirat(current.get(), part.c_str(), 0755) != 0 && errno != EEXIST)
        return writeFailure(pathOf(joined(parts, i + 1)), errno);
      next = UniqueFd(::openat(current.get(), part.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    }
    if (!next) {
      const int error = errno;
      const fs::path where = pathOf(joined(parts, i + 1));
      if (error == ELOOP || error == ENOTDIR) return notAFolder(where, isLink(current.get(), part));
      if (error == ENOENT) return fail("no folder " + where.string(), {where.string(), 0, 0});
      return writeFailure(where, error);
    }
    current = std::move(next);
  }
  return current;
}

Result<Done> OutputFolder::writeFile(std::string_view relative, std::string_view bytes) const {
  return writeFileInPieces(relative, [bytes](const PieceSink& put) { return put(bytes); });
}

Result<Done> OutputFolder::writeFileInPieces(std::string_view relative,
                                             const std::function<Result<Done>(const PieceSink& put)>& produce) const {
  std::vector<std::string> parts = splitRelative(relative);
  if (parts.empty()) return fail("no file name to write in " + path_.string());
  const std::string name = parts.back();
  parts.pop_back();
  Result<UniqueFd> folder = openFolder(parts, true);
  if (!folder) return folder.failure();
  const fs::path where = pathOf(relative);
  const std::string temporary = temporaryName(name);
  constexpr int kFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  UniqueFd out(::openat(folder->get(), temporary.c_str(), kFlags, 0644));
  if (!out && errno == EEXIST) {  // left by a killed process that had this pid and thread id
    ::unlinkat(folder->get(), temporary.c_str(), 0);
    out = UniqueFd(::openat(folder->get(), temporary.c_str(), kFlags, 0644));
  }
  if (!out) return writeFailure(where, errno);
  int error = 0;
  const auto put = [&](std::string_view piece) -> Result<Done> {
    if (error == 0) error = writeAll(out.get(), piece);
    if (error != 0) return writeFailure(where, error);
    return Done{};
  };
  Result<Done> produced = Done{};
  try {
    produced = produce(put);
  } catch (...) {  // no temporary file is left behind
    ::close(out.release());
    ::unlinkat(folder->get(), temporary.c_str(), 0);
    throw;
  }
  if (!produced && error == 0) {  // the producer's own failure: nothing is written
    ::close(out.release());
    ::unlinkat(folder->get(), temporary.c_str(), 0);
    return produced.failure();
  }
  if (error == 0 && ::fdatasync(out.get()) != 0) error = errno;
  if (::close(out.release()) != 0 && error == 0) error = errno;
  if (error == 0 && ::renameat(folder->get(), temporary.c_str(), folder->get(), name.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlinkat(folder->get(), temporary.c_str(), 0);
    if (error == EISDIR || error == ENOTEMPTY || error == EEXIST)
      return fail(where.string() + " is a folder: the grader writes a file there", {where.string(), 0, 0},
                  "remove it, then run again with --resume");
    return writeFailure(where, error);
  }
  ::fsync(folder->get());  // makes the rename itself durable
  return Done{};
}

Result<std::optional<std::string>> OutputFolder::readFile(std::string_view relative) const {
  std::vector<std::string> parts = splitRelative(relative);
  if (parts.empty()) return fail("no file name to read in " + path_.string());
  const std::string name = parts.back();
  parts.pop_back();
  const fs::path where = pathOf(relative);
  Result<UniqueFd> folder = openFolder(parts, false);
  if (!folder) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(where.parent_path(), ec))) return std::optional<std::string>();
    return folder.failure();
  }
  UniqueFd in(::openat(folder->get(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
  if (!in) {
    if (errno == ENOENT) return std::optional<std::string>();
    if (errno == ELOOP) return linkRefused(where);
    return fail("cannot read " + where.string() + ": " + std::strerror(errno), {where.string(), 0, 0});
  }
  struct stat info {};
  if (::fstat(in.get(), &info) != 0 || !S_ISREG(info.st_mode))
    return fail(where.string() + " is not a regular file", {where.string(), 0, 0}, "remove it, then run again");
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(in.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("cannot read " + where.string() + ": " + std::strerror(errno), {where.string(), 0, 0});
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return std::optional<std::string>(std::move(text));
}

Result<Done> OutputFolder::removeFile(std::string_view relative) const {
  std::vector<std::string> parts = splitRelative(relative);
  if (parts.empty()) return Done{};
  const std::string name = parts.back();
  parts.pop_back();
  Result<UniqueFd> folder = openFolder(parts, false);
  if (!folder) return Done{};  // no folder, no file
  if (::unlinkat(folder->get(), name.c_str(), 0) != 0 && errno != ENOENT) {
    if (errno == EISDIR) return Done{};
    return writeFailure(pathOf(relative), errno);
  }
  return Done{};
}

Result<UniqueFd> OutputFolder::openForAppend(std::string_view relative, bool truncate) const {
  std::vector<std::string> parts = splitRelative(relative);
  if (parts.empty()) return fail("no file name to open in " + path_.string());
  const std::string name = parts.back();
  parts.pop_back();
  Result<UniqueFd> folder = openFolder(parts, true);
  if (!folder) return folder.failure();
  const fs::path where = pathOf(relative);
  // O_NONBLOCK: a FIFO planted under the name must not block the open; it is refused below.
  UniqueFd fd(::openat(folder->get(), name.c_str(),
                       O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0644));
  if (!fd) {
    if (errno == ELOOP) return linkRefused(where);
    return writeFailure(where, errno);
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0 || !S_ISREG(info.st_mode))
    return fail(where.string() + " is not a regular file", {where.string(), 0, 0}, "remove it, then run again");
  ::fcntl(fd.get(), F_SETFL, 0);
  return fd;
}

Result<std::vector<FolderEntry>> OutputFolder::list(std::string_view relative) const {
  const std::vector<std::string> parts = splitRelative(relative);
  Result<UniqueFd> folder = openFolder(parts, false);
  std::vector<FolderEntry> entries;
  if (!folder) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(pathOf(relative), ec))) return entries;
    return folder.failure();
  }
  const int listing = ::fcntl(folder->get(), F_DUPFD_CLOEXEC, 0);
  DIR* dir = listing < 0 ? nullptr : ::fdopendir(listing);
  if (dir == nullptr) {
    if (listing >= 0) ::close(listing);
    return fail("cannot list " + pathOf(relative).string() + ": " + std::strerror(errno));
  }
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name == "." || name == "..") continue;
    struct stat info {};
    const bool folderEntry =
        ::fstatat(folder->get(), name.c_str(), &info, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(info.st_mode);
    entries.push_back({name, folderEntry});
  }
  ::closedir(dir);
  std::sort(entries.begin(), entries.end(), [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; });
  return entries;
}

Result<Done> OutputFolder::removeTree(std::string_view relative) const {
  std::vector<std::string> parts = splitRelative(relative);
  if (parts.empty()) return fail("refusing to remove the output folder itself");
  const std::string name = parts.back();
  parts.pop_back();
  Result<UniqueFd> parent = openFolder(parts, false);
  if (!parent) return Done{};
  struct stat info {};
  if (::fstatat(parent->get(), name.c_str(), &info, AT_SYMLINK_NOFOLLOW) != 0) return Done{};
  if (!S_ISDIR(info.st_mode)) {  // a link or a file in a folder's place: removed itself, never followed
    if (::unlinkat(parent->get(), name.c_str(), 0) != 0) return writeFailure(pathOf(relative), errno);
    return Done{};
  }
  const UniqueFd folder(::openat(parent->get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  int error = folder ? removeContents(folder.get()) : errno;
  if (error == 0 && ::unlinkat(parent->get(), name.c_str(), AT_REMOVEDIR) != 0) error = errno;
  if (error != 0) return fail("cannot remove " + pathOf(relative).string() + ": " + std::strerror(error));
  return Done{};
}

Result<fs::path> OutputFolder::realFolder(std::string_view relative) const {
  Result<UniqueFd> folder = openFolder(splitRelative(relative), true);
  if (!folder) return folder.failure();
  return pathOf(relative);
}

void OutputFolder::removeLeftoverTemporaries(std::string_view relative) const {
  Result<std::vector<FolderEntry>> entries = list(relative);
  if (!entries) return;
  const std::string prefix = relative.empty() ? "" : std::string(relative) + "/";
  for (const FolderEntry& entry : *entries)
    if (!entry.folder && isTemporaryName(entry.name)) (void)removeFile(prefix + entry.name);
}

}  // namespace grader::batch
