#include "grader/intake/intake.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <string_view>
#include <system_error>

#include "grader/core/file_name.h"
#include "grader/intake/archive.h"
#include "grader/intake/moodle_name.h"

namespace grader::intake {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kKiB = 1024;
constexpr std::uint64_t kMiB = 1024 * kKiB;
constexpr std::uint64_t kGiB = 1024 * kMiB;

// ---------------------------------------------------------------------------------------------------------
// What the input holds: items at the class level, grouped into students.

enum class SourceKind {
  Folder,   ///< a student's folder
  Archive,  ///< an archive that is the student's whole submission ("anna.zip")
  File,     ///< one file of the student (Moodle's flat download: "..._assignsubmission_file_lab3.zip")
};

/// One piece of a student's submission, as found at the class level.
struct Source {
  SourceKind kind = SourceKind::Folder;
  std::string name;      ///< its name in the input: "anna.zip", "Anna Puig_12345_assignsubmission_file_"
  fs::path diskPath;     ///< where it is, when the input is a folder
  std::string fileName;  ///< File: its name in the student's folder ("lab3.zip")
};

struct Student {
  std::string key;  ///< the id before duplicates are told apart (valid UTF-8)
  std::string name;  ///< valid UTF-8
  bool moodle = false;
  std::vector<Source> sources;
  Diagnostics notes;
  std::optional<std::string> identityConflict;
};

/// A thing at the class level: a folder or a file (`diskPath` set when the input is a folder).
struct Item {
  std::string name;
  bool folder = false;
  fs::path diskPath;
};

// Messages name the files they are about themselves, so they carry no location.
Diagnostic makeNote(std::string message) {
  return {Severity::Note, {}, std::move(message), ""};
}
Diagnostic makeWarning(std::string message) {
  return {Severity::Warning, {}, std::move(message), ""};
}

std::string inQuotes(std::string_view text) {
  return "'" + std::string(text) + "'";
}

/// Names that are never submissions: macOS metadata and hidden files.
bool ignoredName(std::string_view name) {
  return name.empty() || name.front() == '.' || name == "__MACOSX";
}

/// Whether a folder of the input holds a grader's outputs (an earlier run's --out): never a student.
std::string graderOutputMarker(const Item& item) {
  if (!item.folder || item.diskPath.empty()) return "";
  for (const char* marker : {"run-manifest.json", "journal.jsonl", ".grader.lock"}) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(item.diskPath / marker, ec))) return marker;
  }
  return "";
}

/// Groups class-level items into students: Moodle's names by participant number and full name (the online
/// text left out when the student also handed in files), every other folder or archive on its own.
std::vector<Student> groupStudents(const std::vector<Item>& items, Diagnostics& classNotes) {
  std::vector<Student> students;
  struct MoodleStudent {
    Student student;
    std::vector<Source> onlineText;
  };
  std::map<std::pair<std::string, std::string>, MoodleStudent> moodle;  // (number, full name)
  for (const Item& item : items) {
    if (ignoredName(item.name)) continue;
    if (const std::string marker = graderOutputMarker(item); !marker.empty()) {
      classNotes.push_back(makeWarning("skipped " + inQuotes(item.name) + ": it holds " + marker +
                                       ", so it is the output folder of an earlier grader run, not a student's "
                                       "submission"));
      continue;
    }
    if (std::optional<MoodleName> parsed = parseMoodleName(item.name)) {
      const std::string fullName = validUtf8(parsed->fullName);
      MoodleStudent& entry = moodle[{parsed->participantNumber, fullName}];
      entry.student.key = parsed->participantNumber;
      entry.student.name = fullName;
      entry.student.moodle = true;
      Source source{item.folder ? SourceKind::Folder : SourceKind::File, item.name, item.diskPath,
                    item.folder ? "" : parsed->fileName};
      if (!item.folder && source.fileName.empty()) source.fileName = item.name;
      (parsed->plugin == "onlinetext" ? entry.onlineText : entry.student.sources)
          .push_back(std::move(source));
      continue;
    }
    if (item.folder) {
      const std::string name = validUtf8(item.name);
      students.push_back({name, name, false, {{SourceKind::Folder, item.name, item.diskPath, ""}}, {}, {}});
    } else if (isArchiveName(item.name)) {
      const std::string stem = validUtf8(archiveStem(item.name));
      students.push_back({stem, stem, false, {{SourceKind::Archive, item.name, item.diskPath, ""}}, {}, {}});
    } else {
      classNotes.push_back(makeNote("skipped the loose file " + inQuotes(item.name) +
                                    ": it is neither a student's folder nor an archive"));
    }
  }
  // One participant number under two names: two people (two downloads mixed), each graded on their own files.
  std::map<std::string, std::vector<std::string>> namesOfNumber;
  for (const auto& [key, entry] : moodle) namesOfNumber[key.first].push_back(key.second);
  for (auto& [key, entry] : moodle) {
    if (entry.student.sources.empty()) {
      entry.student.sources = std::move(entry.onlineText);
    } else {
      for (const Source& ignored : entry.onlineText) {
        entry.student.notes.push_back(makeNote("ignored " + ignored.name +
                                               ": the online text, since the student also handed in files"));
      }
    }
    if (const std::vector<std::string>& names = namesOfNumber[key.first]; names.size() > 1) {
      std::string listed;
      for (std::size_t i = 0; i < names.size(); ++i)
        listed += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + inQuotes(names[i]);
      entry.student.identityConflict = "participant number " + key.first + " is on " + std::to_string(names.size()) +
                                       " students of the download (" + listed +
                                       "): each is graded on their own files, but Moodle's worksheet cannot tell "
                                       "them apart, so no grade of theirs goes into the gradebook; check the "
                                       "download (two assignments mixed?) and enter their grades by hand";
      // The warning once per number, not once per student.
      const bool told = std::any_of(classNotes.begin(), classNotes.end(), [&](const Diagnostic& d) {
        return d.message == *entry.student.identityConflict;
      });
      if (!told) classNotes.push_back(makeWarning(*entry.student.identityConflict));
    }
    students.push_back(std::move(entry.student));
  }
  return students;
}

struct NamedStudent {
  Student student;
  std::string id;
};

/// Sorts students by key (then by the name of what they handed in) and gives each a unique id: the key,
/// or the key with "-2", "-3", ... for the second, third, ... student with that key.
std::vector<NamedStudent> assignIds(std::vector<Student> students) {
  std::sort(students.begin(), students.end(), [](const Student& a, const Student& b) {
    return a.key != b.key ? a.key < b.key : a.sources.front().name < b.sources.front().name;
  });
  std::set<std::string> taken;
  for (const Student& student : students) taken.insert(student.key);
  std::vector<NamedStudent> named;
  std::map<std::string, std::string> firstWithKey;  // key -> the name of what its first student handed in
  for (Student& student : students) {
    std::string id = student.key;
    auto [first, isFirst] = firstWithKey.emplace(student.key, student.sources.front().name);
    if (!isFirst) {
      for (int suffix = 2; taken.count(id = student.key + "-" + std::to_string(suffix)); ++suffix) {
      }
      taken.insert(id);
      student.notes.push_back(makeNote(inQuotes(student.sources.front().name) + " has the same id " +
                                       inQuotes(student.key) + " as " + inQuotes(first->second) +
                                       ": its id is " + inQuotes(id)));
      if (!student.moodle) student.name = id;
    }
    named.push_back({std::move(student), id});
  }
  return named;
}

Submission emptySubmission(const NamedStudent& named) {
  Submission submission;
  submission.id = named.id;
  submission.name = named.student.name;
  submission.identifier = named.student.moodle ? "Participant " + named.student.key : named.id;
  submission.notes = named.student.notes;
  submission.identityConflict = named.student.identityConflict;
  return submission;
}

// ---------------------------------------------------------------------------------------------------------
// Making a student's folder.

std::vector<std::string> splitGeneric(const std::string& path) {
  return parseEntryPath(path).parts;
}

/// A folder name beside an archive for its contents: its stem, or the stem with "-unpacked" when taken.
std::vector<std::string> unpackFolderFor(const fs::path& root, const std::string& archiveRelative) {
  std::vector<std::string> parts = splitGeneric(archiveRelative);
  for (std::string& part : parts) part = validUtf8(part);
  const std::string stem = archiveStem(parts.back());
  parts.back() = stem.empty() ? "unpacked" : stem;
  for (int attempt = 1;; ++attempt) {
    fs::path candidate = root;
    for (const std::string& part : parts) candidate /= part;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(candidate, ec))) return parts;
    parts.back() =
        (stem.empty() ? "unpacked" : stem) + "-unpacked" + (attempt > 1 ? "-" + std::to_string(attempt) : "");
  }
}

/// An archive the student uploaded, to be unpacked once into a folder beside it.
struct UploadedArchive {
  fs::path file;
  std::string relative;       ///< its place in the student's folder, generic form: names it in messages
  bool inWorkFolder = false;  ///< a copy in the student's work folder (removed once unpacked)
};

/// Gives back the room of a file intake wrote into the work folder and then removed.
void releaseRoom(UnpackTarget& target, std::uint64_t size) {
  size = std::min(size, target.written);
  target.written -= size;
  if (target.budget != nullptr) target.budget->usedBytes -= std::min(target.budget->usedBytes, size);
}

/// Whether `folder` holds a regular file anywhere below it (links not followed).
bool holdsAFile(const fs::path& folder) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code statusError;
    if (fs::is_regular_file(it->symlink_status(statusError))) return true;
  }
  return false;
}

/// Unpacks the archives a student uploaded, each into a folder beside it. One that cannot be unpacked is left
/// out with a warning (unpackInto, incidental), unless nothing else of the student's remains: then that
/// damaged archive was the submission, and it is refused.
void unpackUploaded(UnpackTarget& target, const std::vector<UploadedArchive>& uploaded) {
  std::optional<std::string> damagedRefusal;
  for (const UploadedArchive& archive : uploaded) {
    if (target.stopped()) return;
    std::error_code ec;
    std::uintmax_t size = 0;
    if (archive.inWorkFolder) {
      // Its unpacked files replace it: it no longer counts against the limits.
      size = fs::file_size(archive.file, ec);
      if (ec) size = 0;
      target.bytes -= std::min<std::uint64_t>(target.bytes, size);
      if (target.entries > 0) --target.entries;
    }
    std::string damage;
    if (!unpackInto(archive.file, archive.relative, target, unpackFolderFor(target.root, archive.relative),
                    /*incidental=*/true, &damage) &&
        !damage.empty() && !damagedRefusal) {
      damagedRefusal = damagedArchiveRefusal(archive.relative, damage);
    }
    if (archive.inWorkFolder) {
      fs::remove(archive.file, ec);
      releaseRoom(target, size);
    }
  }
  if (damagedRefusal && !target.stopped() && !holdsAFile(target.root)) target.refusal = damagedRefusal;
}

/// Copies a regular file into the work folder without following links on either side. False when it did
/// not: a file that is no longer a regular file is skipped with a warning; one the grader cannot read, or a
/// copy it cannot write, sets target.problem (never skipped: the missing file could be the shader).
bool copyRegularFile(const fs::path& from, const fs::path& to, UnpackTarget& target, const std::string& shown) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  if (ec) {
    if (nameError(ec.value())) {
      target.notes.push_back(makeWarning("could not copy " + inQuotes(shown) + ": " + ec.message()));
    } else {
      target.problem = workFolderUnwritable(to.parent_path(), ec.value());
    }
    return false;
  }
  const int in = ::open(from.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (in < 0) {
    target.problem = unreadableInput(from, errno);
    return false;
  }
  struct stat info {};
  if (::fstat(in, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(in);
    target.notes.push_back(makeWarning("could not copy " + inQuotes(shown) + ": it is not a regular file"));
    return false;
  }
  if (!takeRoom(target, static_cast<std::uint64_t>(info.st_size), shown)) {
    ::close(in);
    return false;
  }
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (out < 0) {
    const int error = errno;
    ::close(in);
    if (nameError(error) || error == EEXIST) {
      target.notes.push_back(makeWarning("could not copy " + inQuotes(shown) + ": " + std::strerror(error)));
    } else {
      target.problem = workFolderUnwritable(to, error);
    }
    return false;
  }
  std::array<char, 64 * 1024> buffer{};
  int readError = 0, writeError = 0;
  for (;;) {
    const ssize_t read = ::read(in, buffer.data(), buffer.size());
    if (read < 0 && errno == EINTR) continue;
    if (read < 0) readError = errno;
    if (read <= 0) break;
    for (ssize_t done = 0; writeError == 0 && done < read;) {
      const ssize_t written = ::write(out, buffer.data() + done, static_cast<std::size_t>(read - done));
      if (written < 0 && errno == EINTR) continue;
      if (written <= 0) writeError = written < 0 ? errno : EIO;
      else done += written;
    }
    if (writeError != 0) break;
  }
  ::close(in);
  if (::close(out) != 0 && writeError == 0) writeError = errno;
  if (readError != 0) target.problem = unreadableInput(from, readError);
  if (writeError != 0) target.problem = workFolderUnwritable(to, writeError);
  if (target.problem) {
    fs::remove(to, ec);
    return false;
  }
  return true;
}

/// A student's folder as found on disk: its files (the archives apart), counted against the limits.
struct FolderScan {
  std::vector<std::string> files;     ///< generic paths relative to the folder
  std::vector<std::string> archives;  ///< archives among them
  bool validNames = true;             ///< every name in it is valid UTF-8
};

/// `relative` (generic) with each part made valid UTF-8: the name intake gives a copy.
std::string utf8Path(const std::string& relative) {
  std::string out;
  for (const std::string& part : parseEntryPath(relative).parts) out += (out.empty() ? "" : "/") + validUtf8(part);
  return out;
}

bool lexicallyWithin(const fs::path& path, const fs::path& folder) {
  const fs::path relative = path.lexically_normal().lexically_relative(folder.lexically_normal());
  return !relative.empty() && *relative.begin() != "..";
}

/// Scans the folder `dir` (`relative` inside the student's `root`, named `name` in messages) without following
/// links, each folder's names read whole before going deeper. Sets target.refusal when over a limit,
/// target.problem when a part cannot be read; notes links and special files, which are ignored.
void scanInto(const fs::path& root, const std::string& relative, const std::string& name, UnpackTarget& target,
              FolderScan& scan) {
  const fs::path dirPath = relative.empty() ? root : root / relative;
  DIR* dir = ::opendir(dirPath.c_str());
  if (dir == nullptr) {
    target.problem = unreadableInput(dirPath, errno);
    return;
  }
  std::vector<std::string> names;
  errno = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string entryName = entry->d_name;
    if (entryName != "." && entryName != "..") names.push_back(entryName);
    errno = 0;
  }
  const int listError = errno;
  ::closedir(dir);
  if (listError != 0) {
    target.problem = unreadableInput(dirPath, listError);
    return;
  }
  std::sort(names.begin(), names.end());
  for (const std::string& entryName : names) {
    if (target.stopped()) return;
    const std::string shown = relative.empty() ? entryName : relative + "/" + entryName;
    const fs::path full = root / shown;
    scan.validNames = scan.validNames && isValidUtf8(entryName);
    if (++target.entries > target.limits.maxEntries) {
      target.refusal = overEntriesRefusal("the folder " + name, target.limits, shown);
      return;
    }
    struct stat info {};
    if (::lstat(full.c_str(), &info) != 0) {
      target.problem = unreadableInput(full, errno);
      return;
    }
    if (S_ISLNK(info.st_mode)) {
      std::error_code linkError;
      const fs::path linkTarget = fs::read_symlink(full, linkError);
      const fs::path resolved = linkTarget.is_absolute() ? linkTarget : full.parent_path() / linkTarget;
      if (lexicallyWithin(resolved, root)) {
        target.notes.push_back(makeNote("ignored the symbolic link " + inQuotes(shown) + " -> " +
                                        inQuotes(linkTarget.string()) + " in " + name +
                                        " (links are not followed)"));
      } else {
        target.notes.push_back(makeWarning("ignored the symbolic link " + inQuotes(shown) + " -> " +
                                           inQuotes(linkTarget.string()) + " in " + name +
                                           ": it points outside the submission"));
      }
      continue;
    }
    if (S_ISDIR(info.st_mode)) {
      scanInto(root, shown, name, target, scan);
      continue;
    }
    if (!S_ISREG(info.st_mode)) {
      target.notes.push_back(makeWarning("ignored " + inQuotes(shown) + " in " + name +
                                         ": it is not a regular file (a device file, FIFO or socket)"));
      continue;
    }
    if (isArchiveName(entryName)) {
      scan.archives.push_back(shown);
      continue;
    }
    const auto size = static_cast<std::uint64_t>(info.st_size);
    if (size > target.limits.maxSubmissionBytes - std::min(target.limits.maxSubmissionBytes, target.bytes)) {
      target.refusal = overBytesRefusal("the folder " + name, target.limits, shown);
      return;
    }
    target.bytes += size;
    scan.files.push_back(shown);
  }
}

FolderScan scanFolder(const fs::path& folder, const std::string& name, UnpackTarget& target) {
  FolderScan scan;
  scanInto(folder, "", name, target, scan);
  return scan;
}

/// Prepares workFolder/<name> as the target of a student's files.
UnpackTarget prepareTarget(const fs::path& workFolder, const NamedStudent& named, const IntakeLimits& limits,
                           ClassBudget& budget) {
  UnpackTarget target;
  target.root = workFolder / safeFileName(named.id);
  target.name = named.student.sources.front().name;
  target.limits = limits;
  target.budget = &budget;
  std::error_code ec;
  fs::remove_all(target.root, ec);
  if (!ec) fs::create_directories(target.root, ec);
  if (ec) target.problem = workFolderUnwritable(target.root, ec.value());
  return target;
}

void finish(Submission& submission, UnpackTarget& target) {
  submission.notes.insert(submission.notes.end(), target.notes.begin(), target.notes.end());
  if (target.stopped()) {
    submission.refusal = target.problem ? std::nullopt : target.refusal;
    submission.problem = target.problem;
    std::error_code ec;
    fs::remove_all(target.root, ec);
    releaseRoom(target, target.written);
    submission.folder.clear();
  } else {
    submission.folder = target.root;
    submission.copied = true;
  }
}

/// A student found in an input folder: their folder as it is when it holds no archive, else a work copy.
Submission takeInFromDisk(const NamedStudent& named, const fs::path& workFolder, const IntakeLimits& limits,
                          ClassBudget& budget) {
  Submission submission = emptySubmission(named);
  const std::vector<Source>& sources = named.student.sources;
  if (sources.size() == 1 && sources.front().kind == SourceKind::Folder) {
    UnpackTarget counting;
    counting.limits = limits;
    const FolderScan scan = scanFolder(sources.front().diskPath, sources.front().name, counting);
    // Taken as it is unless it holds archives to unpack, or names that are not UTF-8 (a copy gets valid ones).
    if (counting.stopped() || (scan.archives.empty() && scan.validNames)) {
      submission.notes.insert(submission.notes.end(), counting.notes.begin(), counting.notes.end());
      submission.refusal = counting.problem ? std::nullopt : counting.refusal;
      submission.problem = counting.problem;
      if (!counting.stopped()) submission.folder = sources.front().diskPath;
      return submission;
    }
  }

  UnpackTarget target = prepareTarget(workFolder, named, limits, budget);
  std::vector<UploadedArchive> uploaded;
  for (const Source& source : sources) {
    if (target.stopped()) break;
    switch (source.kind) {
      case SourceKind::Folder: {
        const FolderScan scan = scanFolder(source.diskPath, source.name, target);
        for (const std::string& file : scan.files) {
          if (target.stopped()) break;
          copyRegularFile(source.diskPath / file, target.root / utf8Path(file), target, file + " from " + source.name);
        }
        for (const std::string& archive : scan.archives)
          uploaded.push_back({source.diskPath / archive, archive, false});
        break;
      }
      case SourceKind::Archive: {
        target.collectArchives = true;
        unpackInto(source.diskPath, source.name, target, {});
        target.collectArchives = false;
        for (const std::string& archive : target.archives)
          uploaded.push_back({target.root / archive, archive, true});
        target.archives.clear();
        break;
      }
      case SourceKind::File: {
        if (isArchiveName(source.fileName)) {
          uploaded.push_back({source.diskPath, source.fileName, false});
          break;
        }
        std::error_code ec;
        const std::uintmax_t size = fs::file_size(source.diskPath, ec);
        if (++target.entries > limits.maxEntries) {
          target.refusal = overEntriesRefusal(named.student.name + "'s files", limits, source.name);
        } else if (!ec &&
                   size > limits.maxSubmissionBytes - std::min(limits.maxSubmissionBytes, target.bytes)) {
          target.refusal = overBytesRefusal(named.student.name + "'s files", limits, source.name);
        } else if (copyRegularFile(source.diskPath, target.root / utf8Path(source.fileName), target, source.name)) {
          target.bytes += ec ? 0 : size;
        }
        break;
      }
    }
  }
  unpackUploaded(target, uploaded);
  finish(submission, target);
  return submission;
}

// ---------------------------------------------------------------------------------------------------------
// Inputs.

bool isSourceFileName(std::string_view name) {
  static constexpr std::array<std::string_view, 11> kExtensions{
      ".cpp", ".h", ".hpp", ".pro", ".qrc", ".vert", ".frag", ".glsl", ".vs", ".fs", ".ui"};
  if (name == "CMakeLists.txt") return true;
  return std::any_of(kExtensions.begin(), kExtensions.end(), [&](std::string_view extension) {
    return name.size() > extension.size() && name.ends_with(extension);
  });
}

bool isShadersFolderName(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower == "shaders";
}

/// The class-level layout of an archive: the items below `wrapper` (empty: no wrapper folder).
struct ArchiveLayout {
  std::string wrapper;
  std::vector<Item> items;
  bool oneSubmission = false;
};

ArchiveLayout archiveLayout(const ArchiveListing& listing) {
  const auto level = [&](const std::string& wrapper) {
    std::map<std::string, bool> items;  // name -> is a folder
    for (const ListedEntry& entry : listing.entries) {
      const std::vector<std::string>& parts = entry.path.parts;
      if (entry.path.absolute || entry.path.climbs) continue;
      std::size_t depth = 0;
      if (!wrapper.empty()) {
        if (parts.empty() || parts.front() != wrapper) continue;
        depth = 1;
      }
      if (parts.size() <= depth) continue;
      bool& folder = items[parts[depth]];
      folder = folder || entry.directory || parts.size() > depth + 1;
    }
    return items;
  };
  ArchiveLayout layout;
  std::map<std::string, bool> top = level("");
  std::erase_if(top, [](const auto& item) { return ignoredName(item.first); });
  if (top.size() == 1 && top.begin()->second && !parseMoodleName(top.begin()->first)) {
    layout.wrapper = top.begin()->first;
    top = level(layout.wrapper);
  }
  bool anyMoodle = false, looksLikeAProject = false;
  for (const auto& [name, folder] : top) {
    layout.items.push_back({name, folder, {}});
    anyMoodle = anyMoodle || parseMoodleName(name).has_value();
    looksLikeAProject = looksLikeAProject || (folder ? isShadersFolderName(name) : isSourceFileName(name));
  }
  layout.oneSubmission = !anyMoodle && looksLikeAProject;
  return layout;
}

/// Where a class archive's entries go: per class-level item, the student's target and how the entry maps.
struct ItemRoute {
  UnpackTarget* target = nullptr;
  const Source* source = nullptr;
};

/// As unpackArchive writes it: valid UTF-8.
std::string containerFileName(const Source& source) {
  return validUtf8(".intake-" + source.name);
}

/// The students `wanted` keeps (all when it is empty).
std::vector<NamedStudent> keepWanted(std::vector<NamedStudent> named, const StudentFilter& wanted) {
  if (wanted) std::erase_if(named, [&](const NamedStudent& n) { return !wanted(n.id); });
  return named;
}

Result<ClassIntake> takeInClassArchive(const fs::path& input, const fs::path& workFolder, const IntakeLimits& limits,
                                       const StudentFilter& wanted, ClassBudget& budget) {
  const std::string archiveName = input.filename().string();
  int openError = 0;
  Result<ArchiveListing> listing = listArchive(input, archiveName, &openError);
  if (!listing) {
    if (openError != 0) {
      return fail("cannot read " + input.string() + ": " + std::strerror(openError), {input.string(), 0, 0},
                  "give the grader read access to it");
    }
    return fail("cannot read " + input.string() + ": it is damaged or is not an archive (" +
                    listing.diagnostics().front().message + ")",
                {input.string(), 0, 0},
                "give the folder of submissions or the archive downloaded from Moodle");
  }

  ClassIntake intake;
  const ArchiveLayout layout = archiveLayout(*listing);
  std::vector<Student> students;
  if (layout.oneSubmission) {
    const std::string stem = validUtf8(archiveStem(archiveName).empty() ? archiveName : archiveStem(archiveName));
    students.push_back({stem, stem, false, {{SourceKind::Archive, archiveName, input, ""}}, {}, {}});
    for (const NamedStudent& named : keepWanted(assignIds(std::move(students)), wanted))
      intake.submissions.push_back(takeInFromDisk(named, workFolder, limits, budget));
    return intake;
  }
  students = groupStudents(layout.items, intake.notes);
  if (students.empty()) {
    Failure failure =
        fail("no submissions in " + archiveName +
                 ": expected one folder or archive per student (as Moodle's \"download all submissions\" "
                 "makes them)",
             {archiveName, 0, 0});
    failure.diagnostics.insert(failure.diagnostics.end(), intake.notes.begin(), intake.notes.end());
    return failure;
  }
  const std::vector<NamedStudent> named = keepWanted(assignIds(std::move(students)), wanted);

  // One target per student; every class-level item routes to its student.
  std::vector<UnpackTarget> targets;
  std::vector<Submission> submissions;
  targets.reserve(named.size());
  std::map<std::string, ItemRoute> routes;
  for (const NamedStudent& student : named) {
    targets.push_back(prepareTarget(workFolder, student, limits, budget));
    submissions.push_back(emptySubmission(student));
    targets.back().collectArchives = true;
  }
  for (std::size_t i = 0; i < named.size(); ++i)
    for (const Source& source : named[i].student.sources) routes[source.name] = {&targets[i], &source};

  const std::size_t depth = layout.wrapper.empty() ? 0 : 1;
  const EntryRouter router = [&](const EntryPath& path) -> EntryRoute {
    if (path.parts.size() <= depth || (depth == 1 && path.parts.front() != layout.wrapper)) return {};
    const auto found = routes.find(path.parts[depth]);
    if (found == routes.end()) return {};
    const Source& source = *found->second.source;
    EntryRoute where{found->second.target, {}};
    switch (source.kind) {
      case SourceKind::Folder:
        where.path.assign(path.parts.begin() + static_cast<std::ptrdiff_t>(depth) + 1, path.parts.end());
        break;
      case SourceKind::Archive:
        where.path = {containerFileName(source)};
        break;
      case SourceKind::File:
        where.path = {source.fileName};
        break;
    }
    return where;
  };
  const UnpackOutcome outcome = unpackArchive(input, archiveName, router, /*classArchive=*/true);
  intake.notes.insert(intake.notes.end(), outcome.unrouted.begin(), outcome.unrouted.end());
  const std::optional<std::string> damage = outcome.damage ? outcome.damage : listing->damage;
  if (damage) {
    intake.notes.push_back(makeWarning(archiveName + " is damaged (" + *damage +
                                       "): the submissions after the damage are missing or incomplete; "
                                       "download it again"));
    // The download is damaged, not the students' work: a student with an entry at or after the damage was not
    // taken in whole, and is not graded on what was.
    const std::size_t complete = outcome.damage ? outcome.completeEntries : listing->entries.size();
    std::set<const UnpackTarget*> incomplete;
    // A listing cut short by the damage does not show the later entries: the student it was at may have had more.
    if (listing->damage && outcome.damagedTarget != nullptr) incomplete.insert(outcome.damagedTarget);
    for (std::size_t e = complete; e < listing->entries.size(); ++e)
      if (const EntryRoute where = router(listing->entries[e].path); where.target) incomplete.insert(where.target);
    for (UnpackTarget& target : targets) {
      if (!incomplete.count(&target) || target.problem) continue;
      target.refusal.reset();
      target.problem = OutsideFault{
          FaultOrigin::Instructor,
          "the class archive " + input.string() + " is damaged (" + *damage + ") inside " + target.name +
              ": download the submissions again, then run again with --resume",
          "the grader could not read your submission from the instructor's download: this is not a problem of your "
          "work, and it will be graded again"};
    }
  }

  for (std::size_t i = 0; i < named.size(); ++i) {
    UnpackTarget& target = targets[i];
    std::vector<UploadedArchive> uploaded;
    // A student's own archive first (unpacked into their folder), then the archives they uploaded.
    for (const Source& source : named[i].student.sources) {
      if (source.kind != SourceKind::Archive || target.stopped()) continue;
      const std::string container = containerFileName(source);
      std::erase(target.archives, container);
      const fs::path file = target.root / container;
      std::error_code ec;
      const std::uintmax_t size = fs::file_size(file, ec);
      if (ec) continue;  // not in the class archive after all (damaged)
      target.bytes -= std::min<std::uint64_t>(target.bytes, size);
      if (target.entries > 0) --target.entries;
      unpackInto(file, source.name, target, {});
      fs::remove(file, ec);
      releaseRoom(target, size);
    }
    target.collectArchives = false;
    for (const std::string& archive : target.archives)
      uploaded.push_back({target.root / archive, archive, true});
    unpackUploaded(target, uploaded);
    finish(submissions[i], target);
  }
  intake.submissions = std::move(submissions);
  intake.notes.push_back(makeNote("unpacked " + archiveName + ": " +
                                  std::to_string(intake.submissions.size()) +
                                  (intake.submissions.size() == 1 ? " submission" : " submissions")));
  return intake;
}

/// The first part of `path` below `folder` ("" when `path` is not strictly inside it), symbolic links
/// resolved.
std::string firstPartWithin(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path canonicalPath = fs::weakly_canonical(path, ec);
  const fs::path canonicalFolder = fs::weakly_canonical(folder, ec);
  const auto [end, unused] = std::mismatch(canonicalFolder.begin(), canonicalFolder.end(),
                                           canonicalPath.begin(), canonicalPath.end());
  if (end != canonicalFolder.end() || unused == canonicalPath.end()) return "";
  return unused->string();
}

bool sameOrWithin(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  return fs::weakly_canonical(path, ec) == fs::weakly_canonical(folder, ec) ||
         !firstPartWithin(path, folder).empty();
}

/// `workItem`: the name of the input's entry that holds the work folder ("" if none); it is left out.
Result<ClassIntake> takeInFolder(const fs::path& input, const fs::path& workFolder, const std::string& workItem,
                                 const IntakeLimits& limits, const StudentFilter& wanted, ClassBudget& budget) {
  ClassIntake intake;
  std::vector<Item> items;
  std::error_code ec;
  fs::directory_iterator it(input, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (ignoredName(name)) continue;
    if (name == workItem) {
      intake.notes.push_back(
          makeNote("skipped " + inQuotes(name) + ": it holds the work folder " + workFolder.string()));
      continue;
    }
    std::error_code statusError;
    const fs::file_status status = it->symlink_status(statusError);
    if (fs::is_symlink(status)) {
      const fs::path target = fs::read_symlink(it->path(), statusError);
      const fs::path resolved = target.is_absolute() ? target : input / target;
      if (lexicallyWithin(resolved, input)) {
        intake.notes.push_back(makeNote("skipped the symbolic link " + inQuotes(name) + " -> " +
                                        inQuotes(target.string()) + " (links are not followed)"));
      } else {
        intake.notes.push_back(makeWarning("skipped the symbolic link " + inQuotes(name) + " -> " +
                                           inQuotes(target.string()) + ": it points outside " +
                                           input.string()));
      }
      continue;
    }
    if (fs::is_directory(status)) {
      items.push_back({name, true, it->path()});
    } else if (fs::is_regular_file(status)) {
      items.push_back({name, false, it->path()});
    } else {
      intake.notes.push_back(
          makeWarning("skipped " + inQuotes(name) + ": it is not a regular file or folder"));
    }
  }
  if (ec) {
    return fail("cannot read the folder " + input.string() + ": " + ec.message(), {input.string(), 0, 0});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.name < b.name; });
  std::vector<Student> students = groupStudents(items, intake.notes);
  if (students.empty()) {
    Failure failure =
        fail("no submissions in " + input.string() +
                 ": expected one folder or archive per student, or one archive of the whole class",
             {input.string(), 0, 0});
    failure.diagnostics.insert(failure.diagnostics.end(), intake.notes.begin(), intake.notes.end());
    return failure;
  }
  for (const NamedStudent& named : keepWanted(assignIds(std::move(students)), wanted))
    intake.submissions.push_back(takeInFromDisk(named, workFolder, limits, budget));
  return intake;
}

}  // namespace

std::string formatByteLimit(std::uint64_t bytes) {
  if (bytes >= kGiB && bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

Result<ClassIntake> takeIn(const fs::path& input, const fs::path& workFolder, const IntakeLimits& limits,
                           const StudentFilter& wanted) {
  std::error_code ec;
  const fs::file_status status = fs::status(input, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    return fail("cannot read " + input.string() + ": " + ec.message(), {input.string(), 0, 0},
                "give the grader read access to it");
  }
  if (!fs::exists(status)) {
    return fail("no such file or folder: " + input.string(), {input.string(), 0, 0},
                "give the folder of submissions or the archive downloaded from Moodle");
  }
  if (sameOrWithin(input, workFolder)) {
    return fail("the input " + input.string() + " is inside the work folder " + workFolder.string() +
                    ": intake replaces what it finds there",
                {input.string(), 0, 0}, "choose a work folder outside the input");
  }
  fs::create_directories(workFolder, ec);
  if (ec) {
    return fail("cannot create the work folder " + workFolder.string() + ": " + ec.message(),
                {workFolder.string(), 0, 0});
  }
  // The work folder is intake's alone: what an earlier run left there (students who have left the class
  // included) goes. remove_all removes links, never what they point to.
  for (fs::directory_iterator it(workFolder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code removeError;
    fs::remove_all(it->path(), removeError);
  }
  ClassBudget budget{limits.maxClassBytes, 0, workFolder};
  Result<ClassIntake> intake =
      fs::is_directory(status)
          ? takeInFolder(input, workFolder, firstPartWithin(workFolder, input), limits, wanted, budget)
      : fs::is_regular_file(status)
          ? takeInClassArchive(input, workFolder, limits, wanted, budget)
          : Result<ClassIntake>(
                fail(input.string() + " is neither a folder nor an archive", {input.string(), 0, 0}));
  if (intake) {
    std::sort(intake->submissions.begin(), intake->submissions.end(),
              [](const Submission& a, const Submission& b) { return a.id < b.id; });
    intake->workBytes = budget.usedBytes;
    for (const Submission& s : intake->submissions) {
      if (const std::string folder = safeFileName(s.id); folder != s.id) {
        intake->notes.push_back(makeNote(inQuotes(s.id) + " is not a safe folder name (too long, or it holds '/', "
                                         "'\\', control characters or a leading '.'): its folders are named " +
                                         inQuotes(folder)));
      }
    }
  }
  return intake;
}

}  // namespace grader::intake
