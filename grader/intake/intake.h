#pragma once
/// The intake stage: turns what an instructor downloaded (a folder of student folders or archives, or one
/// class archive as Moodle's "download all submissions" makes it) into a list of student submissions, each
/// a folder on disk that the rest of the pipeline reads. Archives are unpacked safely (no entry written
/// outside its submission, no links or devices created, sizes checked while unpacking).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grader/core/outside_fault.h"
#include "grader/core/result.h"
#include "grader/intake/submission_hash.h"

namespace grader::intake {

/// What one student's submission may hold once unpacked. Checked while unpacking, so an archive bomb stops
/// early. Also applied to a student's folder taken as it is.
struct IntakeLimits {
  std::uint64_t maxSubmissionBytes = 64ull << 20;  ///< unpacked bytes per student
  std::size_t maxEntries = 20000;                  ///< files per student (archive entries or folder files)
  /// Bytes the whole class may write into the work folder (unpacked archives, copies). A student whose files
  /// do not fit is not refused (it is not their doing): they get Submission::problem, and a later run with a
  /// higher limit (or in shards) takes them in.
  std::uint64_t maxClassBytes = UINT64_MAX;
};

/// One student's submission.
struct Submission {
  /// Stable, unique key of the student: Moodle's participant number ("12345") when the name follows Moodle's
  /// pattern ("Full Name_12345_assignsubmission_file_"), else the folder or archive name without extension.
  /// A repeated id gets "-2", "-3", ... (in the order of the original names) and a note.
  std::string id;
  /// For people: "Anna Puig" for "Anna Puig_12345_assignsubmission_file_"; else the same as id.
  std::string name;
  /// What Moodle's grading-worksheet import matches on: "Participant 12345"; else the id.
  std::string identifier;
  /// The folder holding the student's files: the original folder when it holds no archive (it is read,
  /// never written), else workFolder/<id> (unpacked archives plus copies of the loose files). Empty when
  /// refused.
  std::filesystem::path folder;
  /// What intake did or refused: unpacked archives (Note), refused entries (Warning: absolute path, '..',
  /// link pointing outside, device file), each naming the archive and the entry.
  Diagnostics notes;
  /// Set when the submission cannot be graded for a reason of the student's (a damaged archive that is the
  /// submission itself, over a limit): a sentence for the instructor and the student, naming the file and the
  /// limit.
  std::optional<std::string> refusal;
  /// Set when the submission could not be taken in for a reason outside the student's work: a file of the
  /// input the grader may not read, a work folder it cannot write (a full disk), the class limit. Never a
  /// refusal: the student is not graded, and a later run takes them in.
  std::optional<OutsideFault> problem;
  /// Set when the download holds another student with the same participant number (and another name): both
  /// are graded on their own files under their own ids, but Moodle's worksheet cannot tell them apart. For the
  /// instructor: names both.
  std::optional<std::string> identityConflict;
  /// Whether `folder` is intake's copy in the work folder (removable once the student is graded), rather than
  /// the input's own folder.
  bool copied = false;
};

struct ClassIntake {
  std::vector<Submission> submissions;  ///< sorted by id; ids are unique
  Diagnostics notes;                    ///< about the input as a whole (e.g. skipped loose files)
  std::uint64_t workBytes = 0;          ///< bytes written into the work folder
};

/// Which students to take in, by id (a shard's); empty: all.
using StudentFilter = std::function<bool(const std::string& id)>;

/// Takes in a class.
///
/// `input` is one of
/// - a folder holding one sub-folder per student, or one archive (.zip, .tar, .tar.gz, .tgz, .tar.bz2,
///   .tar.xz, .7z, .rar) per student, or a mix; Moodle's flat files ("Anna Puig_12345_assignsubmission_file_
///   lab3.zip") go to their student; other loose files are skipped with a note;
/// - one archive holding the whole class, laid out the same way (Moodle: one folder per student named
///   "Full Name_12345_assignsubmission_file_"; "..._onlinetext_" is ignored when a _file_ folder of the same
///   student exists). A class archive whose top level is a single folder is unwrapped once. An archive whose
///   top level (after unwrapping) holds Qt sources or shaders (.cpp, .h, .pro, .qrc, .vert, .frag, .glsl,
///   CMakeLists.txt) or a "shaders" folder, and no Moodle folder, is one student's submission (id: its name
///   without extension).
///
/// Inside a student's submission, archives the student uploaded (lab3.zip) are unpacked once, not
/// recursively, each into a folder beside it named after it (lab3/); the archive itself is left out. An
/// uploaded archive that cannot be unpacked (damaged, a file merely named .zip) is left out with a warning
/// when the student handed in other files; it refuses the submission only when it is all of it. Encrypted
/// entries are skipped with a warning.
///
/// Names are made valid UTF-8 once, here (grader::validUtf8), for every output. Moodle folders with one
/// participant number and different names are two students (ids "N" and "N-2"), each with
/// identityConflict. A folder holding a grader's outputs (run-manifest.json, journal.jsonl or .grader.lock)
/// is not a student: it is left out with a warning.
///
/// Parts of the input that cannot be read (permission denied) are never skipped: the student gets
/// Submission::problem naming them, as when the work folder cannot be written or the class limit is reached.
///
/// Writes only inside `workFolder` (created, and emptied first: it is intake's alone): workFolder/<name>/
/// for each student whose submission is an archive, comes from a class archive, or holds archives, <name>
/// being grader::safeFileName(id). Symbolic links in the input are never followed. A work folder inside the
/// input folder is allowed: the input's entry holding it is left out (with a note). Only the students
/// `wanted` are taken in (the others are not unpacked). Fails only when `input` does not exist or is
/// unreadable, when it holds no submission at all, when `input` is (inside) `workFolder`, or when
/// `workFolder` cannot be created.
Result<ClassIntake> takeIn(const std::filesystem::path& input, const std::filesystem::path& workFolder,
                           const IntakeLimits& limits = {}, const StudentFilter& wanted = {});

/// "64 MiB", "512 KiB", "1000 bytes": a limit as refusals show it.
std::string formatByteLimit(std::uint64_t bytes);

}  // namespace grader::intake
