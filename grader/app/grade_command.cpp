#include "grader/app/grade_command.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "grader/app/exit_codes.h"
#include "grader/app/progress.h"
#include "grader/batch/class_grading.h"
#include "grader/batch/class_outputs.h"
#include "grader/batch/journal.h"
#include "grader/batch/output_folder.h"
#include "grader/batch/shard.h"
#include "grader/core/process_memory.h"
#include "grader/core/version.h"
#include "grader/intake/intake.h"
#include "grader/pipeline/grade_program.h"
#include "grader/report/class_report.h"

namespace grader::app {
namespace {

namespace fs = std::filesystem;

constexpr double kMiB = 1024.0 * 1024.0;

/// The jobs of this run: every submission intake found (of this shard), keyed by its content and the options.
std::vector<batch::ClassJob> classJobs(const intake::ClassIntake& taken, const std::optional<batch::Shard>& shard,
                                       const std::string& rubricHash, const std::string& options) {
  std::vector<batch::ClassJob> jobs;
  for (const intake::Submission& s : taken.submissions) {
    if (shard && !batch::inShard(*shard, s.id)) continue;
    const std::string content = s.problem   ? intake::hashBytes("not taken in\n")
                                : s.refusal ? intake::hashBytes("refused\n" + *s.refusal)
                                            : intake::hashSubmissionFolder(s.folder);
    jobs.push_back({{s.id, s.name, s.identifier},
                    s.folder,
                    s.refusal,
                    s.problem,
                    s.identityConflict,
                    s.notes,
                    batch::journalKey(content, rubricHash, options),
                    s.copied ? s.folder : fs::path()});
  }
  return jobs;
}

/// `path` made absolute and free of links as far as it exists, to compare folders.
fs::path resolved(const fs::path& path) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal() : out;
}

bool within(const fs::path& inner, const fs::path& outer) {
  const auto [end, unused] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return end == outer.end();
}

/// Why `out` cannot be the output folder for `input`, or "": the one inside the other would make the grader
/// take its own outputs for students (or remove the submissions while clearing its work folder).
std::string nestingProblem(const fs::path& input, const fs::path& out) {
  const fs::path in = resolved(input), o = resolved(out);
  if (in == o) return "the output folder " + out.string() + " is the input itself";
  if (within(o, in)) return "the output folder " + out.string() + " is inside the input " + input.string();
  if (within(in, o)) return "the input " + input.string() + " is inside the output folder " + out.string();
  return "";
}

/// The default class limit: half the free space of the disk `folder` is on (at least 1 MiB).
std::uint64_t defaultClassBytes(const fs::path& folder) {
  struct statvfs info {};
  if (::statvfs(folder.c_str(), &info) != 0) return UINT64_MAX;
  const std::uint64_t free = static_cast<std::uint64_t>(info.f_bavail) * info.f_frsize;
  return std::max<std::uint64_t>(free / 2, 1u << 20);
}

}  // namespace

CLI::App* addGradeCommand(CLI::App& app, GradeOptions& options) {
  CLI::App* grade = app.add_subcommand(
      "grade", "Grade a whole class: a folder of student folders or archives, or a course platform's archive");
  grade->add_option("input", options.input,
                    "a folder with one folder or archive per student, or one archive of the whole class (Moodle's "
                    "\"download all submissions\")")
      ->required();
  grade->add_option("-o,--out", options.outFolder,
                    "output folder (neither inside the input nor holding it): gradebook.csv, results.json, "
                    "run-manifest.json, journal.jsonl, students/")
      ->capture_default_str();
  grade->add_option("-j,--workers", options.workers, "worker processes (default: one per core)")
      ->check(CLI::Range(1, 256));
  grade->add_flag("--resume", options.resume,
                  "skip the submissions the output folder's journal already holds (those not graded for a reason "
                  "outside the student's work are graded again)");
  grade->add_option("--shard", options.shard, "grade only share K of N (e.g. 2/4); join the shards with `grader merge`");
  grade->add_option("--max-submission-mib", options.maxSubmissionMiB, "largest unpacked submission, MiB")
      ->check(finiteRange(1.0, 65536.0))
      ->capture_default_str();
  grade->add_option("--max-class-mib", options.maxClassMiB,
                    "most the whole class may unpack into OUT/intake, MiB (default: half the free space of the output "
                    "folder's disk)")
      ->check(finiteRange(1.0, 16.0 * 1024.0 * 1024.0));
  grade->add_flag("--keep-intake", options.keepIntake,
                  "keep OUT/intake's copies of the students' files once they are graded (default: removed)");
  grade->add_flag("-q,--quiet", options.quiet, "no progress lines");
  grade->add_flag("--html,!--no-html", options.html, "write report.html with pictures for every student (default)");
  grade->add_option("--moodle-worksheet", options.moodleWorksheet,
                    "the grading worksheet downloaded from the Moodle assignment: gradebook.csv is it, filled")
      ->check(CLI::ExistingFile);
  grade->add_option("--gradebook-lang", options.gradebookLanguage,
                    "language of gradebook.csv's headers without a worksheet: en, ca or es, as the Moodle you "
                    "upload it in (default: the rubric's)")
      ->check(CLI::IsMember({"en", "ca", "es"}));
  grade->add_flag("--ungraded-as-zero", options.ungradedAsZero,
                  "give 0 rather than an empty grade to students who could not be graded (no shader, refused, "
                  "timed out, crashed)");
  addRubricOptions(*grade, options.rubric);
  addOutputOptions(*grade, options.output);
  return grade;
}

int runGrade(const GradeOptions& options) {
  const std::string startedAt = batch::utcNow();
  std::optional<batch::Shard> shard;
  if (!options.shard.empty()) {
    Result<batch::Shard> parsed = batch::parseShard(options.shard);
    if (!parsed) {
      printDiagnostics(std::cerr, parsed.diagnostics());
      return toInt(ExitCode::UsageError);
    }
    shard = *parsed;
  }
  std::variant<Grading, ExitCode> prepared = prepareGrading(options.rubric);
  if (const ExitCode* failed = std::get_if<ExitCode>(&prepared)) return toInt(*failed);
  Grading& grading = std::get<Grading>(prepared);
  grading.setup.pictures = options.html;
  const pipeline::GradingSetup& setup = grading.setup;
  const report::ReportContext context{setup.rubric, grading.catalogue, reportLanguage(options.output, setup.rubric)};
  // A worksheet the grader cannot use is a usage error before any grading.
  const Result<batch::GradebookChoice> gradebook = batch::gradebookChoice(
      options.moodleWorksheet, options.gradebookLanguage.empty() ? setup.rubric.language : options.gradebookLanguage,
      options.ungradedAsZero);
  if (!gradebook) {
    printDiagnostics(std::cerr, gradebook.diagnostics());
    return toInt(ExitCode::UsageError);
  }

  std::error_code ec;
  if (!fs::exists(options.input, ec)) {
    if (ec && ec != std::errc::no_such_file_or_directory) {
      std::cerr << "grader: cannot read " << options.input << ": " << ec.message()
                << ": give the grader read access to it\n";
    } else {
      std::cerr << "grader: " << options.input << " does not exist: give the folder or archive of the class's "
                << "submissions\n";
    }
    return toInt(ExitCode::UsageError);
  }
  if (const std::string nested = nestingProblem(options.input, options.outFolder); !nested.empty()) {
    std::cerr << "grader: " << nested
              << ": the grader would take its own outputs for a student's submission, or clear the input with its "
                 "work folder\n  hint: give --out a folder outside the input, e.g. --out "
              << (resolved(options.input).parent_path() / "grader-results").string() << "\n";
    return toInt(ExitCode::UsageError);
  }
  // One run at a time in an output folder: the lock is held until this function returns.
  Result<batch::OutputFolder> opened = batch::OutputFolder::open(options.outFolder);
  if (!opened) {
    printDiagnostics(std::cerr, opened.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  const batch::OutputFolder& out = *opened;
  out.removeLeftoverTemporaries("");
  Result<fs::path> workFolder = out.realFolder("intake");
  if (!workFolder) {
    printDiagnostics(std::cerr, workFolder.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }

  intake::IntakeLimits limits;
  limits.maxSubmissionBytes = static_cast<std::uint64_t>(options.maxSubmissionMiB * kMiB);
  limits.maxClassBytes = options.maxClassMiB ? static_cast<std::uint64_t>(*options.maxClassMiB * kMiB)
                                             : defaultClassBytes(out.path());
  const intake::StudentFilter wanted =
      shard ? intake::StudentFilter([&](const std::string& id) { return batch::inShard(*shard, id); })
            : intake::StudentFilter();
  Result<intake::ClassIntake> taken = intake::takeIn(options.input, *workFolder, limits, wanted);
  if (!taken) {
    printDiagnostics(std::cerr, taken.diagnostics());
    return toInt(ExitCode::UsageError);
  }
  printDiagnostics(std::cerr, taken->notes);

  const report::RubricStamp stamp{setup.rubric.id, setup.rubric.title,
                                  setup.rubric.totalPoints + (setup.rubric.program ? setup.rubric.program->total : 0.0),
                                  intake::hashBytes(setup.rubric.text + pipeline::programJournalStamp(setup))};
  const batch::GradingOptions gradingOptions{setup.rubric.limits.timeoutSeconds, setup.rubric.limits.memoryMiB,
                                             diagnose::languageCode(context.language), options.html};
  const std::vector<batch::ClassJob> jobs = classJobs(*taken, shard, stamp.hash, gradingOptions.keyText());
  Result<batch::Journal> journal = batch::Journal::open(out, "journal.jsonl", options.resume);
  if (!journal) {
    printDiagnostics(std::cerr, journal.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  printDiagnostics(std::cerr, journal->notes());

  ProgressPrinter progress(std::cerr, ::isatty(STDERR_FILENO) != 0);
  std::unique_ptr<report::PictureMaker> pictures;
  if (options.html) pictures = startPictures();
  const batch::ClassOptions classOptions{options.workers, pictures.get(), options.keepIntake};
  Result<batch::ClassRun> run = batch::gradeClass(setup, context, jobs, *journal, out, classOptions,
                                                  [&](const batch::ClassProgress& p) {
                                                    if (!options.quiet) progress.update(p);
                                                  });
  progress.finish();
  if (!run) {
    printDiagnostics(std::cerr, run.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  if (pictures) announcePictures(*pictures);

  std::vector<report::StudentRecord> records = run->records;
  std::sort(records.begin(), records.end(),
            [](const report::StudentRecord& a, const report::StudentRecord& b) { return a.student.id < b.student.id; });
  // What the instructor must see to: every student not graded for a reason outside their work, and every grade
  // kept out of the gradebook.
  std::vector<std::string> attention;
  for (const report::StudentRecord& r : records) {
    if (!batch::recordIsTheStudents(r) || (r.graded && !r.points)) attention.push_back(r.student.id + ": " + r.summary);
  }

  // The records are kept without their results: those are read back from the journal a student at a time.
  const report::ResultJsonOf resultOf = [&journal](const report::StudentRecord& r) {
    return journal->resultJson(r.student.id);
  };
  Result<batch::GradebookReport> gradebookReport = batch::writeClassOutputs(
      out, std::move(run->records), stamp, {grading.catalogue, context.language}, *gradebook, resultOf);
  Result<Done> written = gradebookReport ? Result<Done>(Done{}) : Result<Done>(gradebookReport.failure());
  if (written) {
    std::vector<std::string> ids;
    for (const batch::ClassJob& job : jobs) ids.push_back(job.student.id);
    printDiagnostics(std::cerr, batch::removeStaleStudentFolders(out, ids));
    batch::RunManifest manifest;
    manifest.gradebook = *gradebookReport;
    manifest.graderVersion = std::string(graderVersion());
    manifest.rubric = stamp;
    manifest.rubricOrigin = setup.rubric.origin;
    manifest.glDescription = run->glDescription;
    manifest.glslangVersion = run->glslangVersion;
    manifest.host = batch::hostName();
    manifest.startedAt = startedAt;
    manifest.finishedAt = batch::utcNow();
    manifest.shard = shard ? shard->text() : "";
    manifest.students = records.size();
    manifest.resumed = run->resumed;
    manifest.gradedNow = run->gradedNow;
    manifest.workers = run->workers;
    manifest.workerStarts = run->workerStarts;
    manifest.mesaDefaultRuns = run->mesaDefaultRuns;
    manifest.sharedRuns = run->sharedRuns;
    manifest.seconds = run->seconds;
    manifest.options = gradingOptions.keyText();
    manifest.attention = attention;
    manifest.peakWorkerResidentKiB = run->peakWorkerResidentKiB;
    manifest.peakParentResidentKiB = peakResidentKiB();
    written = batch::writeManifest(out, manifest);
  }
  if (!written) {
    printDiagnostics(std::cerr, written.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }

  const report::ClassSummary summary = report::summariseClass(records);
  if (options.output.format == "json") {
    // The results.json just written, a block at a time: the same bytes, with no second pass over the journal.
    std::ifstream results(out.pathOf("results.json"), std::ios::binary);
    std::string block(1 << 16, '\0');
    while (results) {
      results.read(block.data(), static_cast<std::streamsize>(block.size()));
      std::cout.write(block.data(), results.gcount());
    }
    if (!results.eof()) {
      std::cerr << "grader: cannot read " << out.pathOf("results.json").string() << " back to print it; the file is "
                << "there, complete\n";
      return toInt(ExitCode::CouldNotGrade);
    }
  } else {
    std::cout << report::classTable(records) << "\n" << report::classSummaryText(summary, context);
    std::cout << batch::gradebookSummaryText(*gradebookReport);
    if (run->sharedRuns > 0)
      std::cout << run->sharedRuns << (run->sharedRuns == 1 ? " submission had" : " submissions had")
                << " the shaders of another one (comments and spacing aside): graded from its run, each with its own "
                   "report\n";
    std::vector<std::string> renamed;
    for (const report::StudentRecord& r : records)
      if (report::safeFileName(r.student.id) != r.student.id)
        renamed.push_back(r.student.id + ": " + batch::studentFolder(r.student.id) + "/");
    if (!renamed.empty()) {
      std::cout << "\nreport folders not named as their student (the id is not a safe folder name):\n";
      for (const std::string& item : renamed) std::cout << "  " << item << "\n";
    }
    if (!attention.empty()) {
      std::cout << "\nneeds your attention (" << attention.size() << "):\n";
      for (const std::string& item : attention) std::cout << "  " << item << "\n";
      std::cout << "then run the same command with --resume: only these are graded again\n";
    }
    std::cout << "gradebook: " << (out.path() / "gradebook.csv").string()
              << ", summary: " << (out.path() / "summary.html").string()
              << ", reports: " << (out.path() / "students").string() << "/\n";
  }
  return toInt(summary.notGraded == 0 && attention.empty() ? ExitCode::Passed : ExitCode::CouldNotGrade);
}

}  // namespace grader::app
