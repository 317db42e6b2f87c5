#include "grader/intake/intake.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <system_error>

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
  std::string key;  ///< the id before duplicates are told apart
  std::string name;
  bool moodle = false;
  std::vector<Source> sources;
  Diagnostics notes;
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

/// Groups class-level items into students: Moodle's names by participant number (the online text left
/// out when the student also handed in files), every other folder or archive on its own.
std::vector<Student> groupStudents(const std::vector<Item>& items, Diagnostics& classNotes) {
  std::vector<Student> students;
  struct MoodleStudent {
    Student student;
    std::vector<Source> onlineText;
  };
  std::map<std::string, MoodleStudent> moodle;
  for (const Item& item : items) {
    if (ignoredName(item.name)) continue;
    if (std::optional<MoodleName> parsed = parseMoodleName(item.name)) {
      MoodleStudent& entry = moodle[parsed->participantNumber];
      entry.student.key = parsed->participantNumber;
      entry.student.name = parsed->fullName;
      entry.student.moodle = true;
      Source source{item.folder ? SourceKind::Folder : SourceKind::File, item.name, item.diskPath,
                    item.folder ? "" : parsed->fileName};
      if (!item.folder && source.fileName.empty()) source.fileName = item.name;
      (parsed->plugin == "onlinetext" ? entry.onlineText : entry.student.sources)
          .push_back(std::move(source));
      continue;
    }
    if (item.folder) {
      students.push_back(
          {item.name, item.name, false, {{SourceKind::Folder, item.name, item.diskPath, ""}}, {}});
    } else if (isArchiveName(item.name)) {
      const std::string stem = archiveStem(item.name);
      students.push_back({stem, stem, false, {{SourceKind::Archive, item.name, item.diskPath, ""}}, {}});
    } else {
      classNotes.push_back(makeNote("skipped the loose file " + inQuotes(item.name) +
                                    ": it is neither a student's folder nor an archive"));
    }
  }
  for (auto& [number, entry] : moodle) {
    if (entry.student.sources.empty()) {
      entry.student.sources = std::move(entry.onlineText);
    } else {
      for (const Source& ignored : entry.onlineText) {
        entry.student.notes.push_back(makeNote("ignored " + ignored.name +
                                               ": the online text, since the student also handed in files"));
      }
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

void unpackUploaded(UnpackTarget& target, const std::vector<UploadedArchive>& uploaded) {
  for (const UploadedArchive& archive : uploaded) {
    if (target.refusal) return;
    std::error_code ec;
    if (archive.inWorkFolder) {
      // Its unpacked files replace it: it no longer counts against the limits.
      const std::uintmax_t size = fs::file_size(archive.file, ec);
      if (!ec) target.bytes -= std::min<std::uint64_t>(target.bytes, size);
      if (target.entries > 0) --target.entries;
    }
    unpackInto(archive.file, archive.relative, target, unpackFolderFor(target.root, archive.relative));
    if (archive.inWorkFolder) fs::remove(archive.file, ec);
  }
}

/// Copies a regular file without following links on either side; false (with `error`) on failure.
bool copyRegularFile(const fs::path& from, const fs::path& to, std::string& error) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  if (ec) {
    error = ec.message();
    return false;
  }
  const int in = ::open(from.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (in < 0) {
    error = std::strerror(errno);
    return false;
  }
  struct stat info {};
  if (::fstat(in, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(in);
    error = "not a regular file";
    return false;
  }
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (out < 0) {
    error = std::strerror(errno);
    ::close(in);
    return false;
  }
  std::array<char, 64 * 1024> buffer{};
  bool ok = true;
  for (;;) {
    const ssize_t read = ::read(in, buffer.data(), buffer.size());
    if (read < 0 && errno == EINTR) continue;
    if (read <= 0) {
      ok = read == 0;
      break;
    }
    for (ssize_t done = 0; ok && done < read;) {
      const ssize_t written = ::write(out, buffer.data() + done, static_cast<std::size_t>(read - done));
      if (written < 0 && errno == EINTR) continue;
      ok = written > 0;
      if (ok) done += written;
    }
    if (!ok) break;
  }
  if (!ok) error = std::strerror(errno);
  ::close(in);
  if (::close(out) != 0) ok = false;
  return ok;
}

/// A student's folder as found on disk: its files (the archives apart), counted against the limits.
struct FolderScan {
  std::vector<std::string> files;     ///< generic paths relative to the folder
  std::vector<std::string> archives;  ///< archives among them
};

bool lexicallyWithin(const fs::path& path, const fs::path& folder) {
  const fs::path relative = path.lexically_normal().lexically_relative(folder.lexically_normal());
  return !relative.empty() && *relative.begin() != "..";
}

/// Scans `folder` (named `name` in messages) without following links. Sets target.refusal when over a
/// limit or unreadable; notes links and special files, which are ignored.
FolderScan scanFolder(const fs::path& folder, const std::string& name, UnpackTarget& target) {
  FolderScan scan;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path relative = it->path().lexically_relative(folder);
    const std::string shown = relative.generic_string();
    if (++target.entries > target.limits.maxEntries) {
      target.refusal = overEntriesRefusal("the folder " + name, target.limits, shown);
      return scan;
    }
    std::error_code statusError;
    const fs::file_status status = it->symlink_status(statusError);
    if (fs::is_symlink(status)) {
      const fs::path linkTarget = fs::read_symlink(it->path(), statusError);
      const fs::path resolved = linkTarget.is_absolute() ? linkTarget : it->path().parent_path() / linkTarget;
      if (lexicallyWithin(resolved, folder)) {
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
    if (fs::is_directory(status)) continue;
    if (!fs::is_regular_file(status)) {
      target.notes.push_back(makeWarning("ignored " + inQuotes(shown) + " in " + name +
                                         ": it is not a regular file (a device file, FIFO or socket)"));
      continue;
    }
    const std::string generic = relative.generic_string();
    if (isArchiveName(relative.filename().string())) {
      scan.archives.push_back(generic);
      continue;
    }
    const std::uintmax_t size = it->file_size(statusError);
    if (!statusError &&
        size > target.limits.maxSubmissionBytes - std::min(target.limits.maxSubmissionBytes, target.bytes)) {
      target.refusal = overBytesRefusal("the folder " + name, target.limits, shown);
      return scan;
    }
    target.bytes += statusError ? 0 : size;
    scan.files.push_back(generic);
  }
  if (ec) target.refusal = "cannot read the folder " + name + " (" + ec.message() + ")";
  return scan;
}

/// Prepares workFolder/<id> (removing a stale one) as the target of a student's files.
UnpackTarget prepareTarget(const fs::path& workFolder, const NamedStudent& named, const IntakeLimits& limits,
                           std::string& error) {
  UnpackTarget target;
  target.root = workFolder / named.id;
  target.name = named.student.sources.front().name;
  target.limits = limits;
  std::error_code ec;
  fs::remove_all(target.root, ec);
  if (!ec) fs::create_directories(target.root, ec);
  if (ec) error = "cannot create " + target.root.string() + " (" + ec.message() + ")";
  return target;
}

void finish(Submission& submission, UnpackTarget& target) {
  submission.notes.insert(submission.notes.end(), target.notes.begin(), target.notes.end());
  if (target.refusal) {
    submission.refusal = target.refusal;
    std::error_code ec;
    fs::remove_all(target.root, ec);
    submission.folder.clear();
  } else {
    submission.folder = target.root;
  }
}

/// A student found in an input folder: their folder as it is when it holds no archive, else a work copy.
Submission takeInFromDisk(const NamedStudent& named, const fs::path& workFolder, const IntakeLimits& limits) {
  Submission submission = emptySubmission(named);
  const std::vector<Source>& sources = named.student.sources;
  if (sources.size() == 1 && sources.front().kind == SourceKind::Folder) {
    UnpackTarget counting;
    counting.limits = limits;
    const FolderScan scan = scanFolder(sources.front().diskPath, sources.front().name, counting);
    if (counting.refusal || scan.archives.empty()) {
      submission.notes.insert(submission.notes.end(), counting.notes.begin(), counting.notes.end());
      submission.refusal = counting.refusal;
      if (!counting.refusal) submission.folder = sources.front().diskPath;
      return submission;
    }
  }

  std::string error;
  UnpackTarget target = prepareTarget(workFolder, named, limits, error);
  if (!error.empty()) {
    submission.refusal = error;
    return submission;
  }
  std::vector<UploadedArchive> uploaded;
  for (const Source& source : sources) {
    if (target.refusal) break;
    switch (source.kind) {
      case SourceKind::Folder: {
        const FolderScan scan = scanFolder(source.diskPath, source.name, target);
        for (const std::string& file : scan.files) {
          if (target.refusal) break;
          if (!copyRegularFile(source.diskPath / file, target.root / file, error)) {
            target.notes.push_back(
                makeWarning("could not copy " + inQuotes(file) + " from " + source.name + ": " + error));
          }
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
        } else if (!copyRegularFile(source.diskPath, target.root / source.fileName, error)) {
          target.notes.push_back(makeWarning("could not copy " + source.name + ": " + error));
        } else {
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

std::string containerFileName(const Source& source) {
  return ".intake-" + source.name;
}

Result<ClassIntake> takeInClassArchive(const fs::path& input, const fs::path& workFolder,
                                       const IntakeLimits& limits) {
  const std::string archiveName = input.filename().string();
  Result<ArchiveListing> listing = listArchive(input, archiveName);
  if (!listing) {
    return fail("cannot read " + input.string() + ": it is damaged or is not an archive (" +
                    listing.diagnostics().front().message + ")",
                {input.string(), 0, 0},
                "give the folder of submissions or the archive downloaded from Moodle");
  }

  ClassIntake intake;
  const ArchiveLayout layout = archiveLayout(*listing);
  std::vector<Student> students;
  if (layout.oneSubmission) {
    const std::string stem = archiveStem(archiveName).empty() ? archiveName : archiveStem(archiveName);
    students.push_back({stem, stem, false, {{SourceKind::Archive, archiveName, input, ""}}, {}});
    std::vector<NamedStudent> named = assignIds(std::move(students));
    intake.submissions.push_back(takeInFromDisk(named.front(), workFolder, limits));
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
  std::vector<NamedStudent> named = assignIds(std::move(students));

  // One target per student; every class-level item routes to its student.
  std::vector<UnpackTarget> targets;
  std::vector<Submission> submissions;
  targets.reserve(named.size());
  std::map<std::string, ItemRoute> routes;
  for (const NamedStudent& student : named) {
    std::string error;
    targets.push_back(prepareTarget(workFolder, student, limits, error));
    submissions.push_back(emptySubmission(student));
    if (!error.empty()) targets.back().refusal = error;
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
    if (outcome.damagedTarget && !outcome.damagedTarget->refusal) {
      outcome.damagedTarget->refusal = archiveName + " is damaged inside " + outcome.damagedTarget->name +
                                       " (" + *damage + "); download the submissions again.";
    }
  }

  for (std::size_t i = 0; i < named.size(); ++i) {
    UnpackTarget& target = targets[i];
    std::vector<UploadedArchive> uploaded;
    // A student's own archive first (unpacked into their folder), then the archives they uploaded.
    for (const Source& source : named[i].student.sources) {
      if (source.kind != SourceKind::Archive || target.refusal) continue;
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
Result<ClassIntake> takeInFolder(const fs::path& input, const fs::path& workFolder,
                                 const std::string& workItem, const IntakeLimits& limits) {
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
  for (const NamedStudent& named : assignIds(std::move(students)))
    intake.submissions.push_back(takeInFromDisk(named, workFolder, limits));
  return intake;
}

}  // namespace

std::string formatByteLimit(std::uint64_t bytes) {
  if (bytes >= kGiB && bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  if (bytes >= kKiB && bytes % kKiB == 0) return std::to_string(bytes / kKiB) + " KiB";
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

Result<ClassIntake> takeIn(const fs::path& input, const fs::path& workFolder, const IntakeLimits& limits) {
  std::error_code ec;
  const fs::file_status status = fs::status(input, ec);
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
  Result<ClassIntake> intake =
      fs::is_directory(status) ? takeInFolder(input, workFolder, firstPartWithin(workFolder, input), limits)
      : fs::is_regular_file(status)
          ? takeInClassArchive(input, workFolder, limits)
          : Result<ClassIntake>(
                fail(input.string() + " is neither a folder nor an archive", {input.string(), 0, 0}));
  if (intake) {
    std::sort(intake->submissions.begin(), intake->submissions.end(),
              [](const Submission& a, const Submission& b) { return a.id < b.id; });
  }
  return intake;
}

}  // namespace grader::intake
