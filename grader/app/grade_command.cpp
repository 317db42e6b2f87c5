#include "grader/app/grade_command.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "grader/app/exit_codes.h"
#include "grader/app/progress.h"
#include "grader/batch/class_grading.h"
#include "grader/batch/class_outputs.h"
#include "grader/batch/journal.h"
#include "grader/batch/shard.h"
#include "grader/core/process_memory.h"
#include "grader/core/version.h"
#include "grader/intake/intake.h"
#include "grader/pipeline/grade_program.h"
#include "grader/report/class_report.h"

namespace grader::app {
namespace {

namespace fs = std::filesystem;

/// The jobs of this run: every submission intake found (of this shard), keyed by its content.
std::vector<batch::ClassJob> classJobs(const intake::ClassIntake& taken, const std::optional<batch::Shard>& shard,
                                       const std::string& rubricHash) {
  std::vector<batch::ClassJob> jobs;
  for (const intake::Submission& s : taken.submissions) {
    if (shard && !batch::inShard(*shard, s.id)) continue;
    const std::string content = s.refusal ? intake::hashBytes("refused\n" + *s.refusal) : intake::hashSubmissionFolder(s.folder);
    jobs.push_back({{s.id, s.name, s.identifier}, s.folder, s.refusal, s.notes, batch::journalKey(content, rubricHash)});
  }
  return jobs;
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
                    "output folder: gradebook.csv, results.json, run-manifest.json, journal.jsonl, students/")
      ->capture_default_str();
  grade->add_option("-j,--workers", options.workers, "worker processes (default: one per core)")
      ->check(CLI::Range(1, 256));
  grade->add_flag("--resume", options.resume, "skip the submissions the output folder's journal already holds");
  grade->add_option("--shard", options.shard, "grade only share K of N (e.g. 2/4); join the shards with `grader merge`");
  grade->add_option("--max-submission-mib", options.maxSubmissionMiB, "largest unpacked submission, MiB")
      ->check(CLI::Range(1.0, 65536.0))
      ->capture_default_str();
  grade->add_flag("-q,--quiet", options.quiet, "no progress lines");
  grade->add_flag("--html,!--no-html", options.html, "write report.html with pictures for every student (default)");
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
  const Grading& grading = std::get<Grading>(prepared);
  const pipeline::GradingSetup& setup = grading.setup;
  const report::ReportContext context{setup.rubric, grading.catalogue, reportLanguage(options.output, setup.rubric)};

  std::error_code ec;
  if (!fs::exists(options.input, ec)) {
    std::cerr << "grader: " << options.input << " does not exist: give the folder or archive of the class's "
              << "submissions\n";
    return toInt(ExitCode::UsageError);
  }
  const fs::path out = options.outFolder;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << "grader: cannot create the output folder " << out.string() << ": " << ec.message() << "\n";
    return toInt(ExitCode::UsageError);
  }
  const auto limitBytes = static_cast<std::uint64_t>(options.maxSubmissionMiB * 1024.0 * 1024.0);
  Result<intake::ClassIntake> taken = intake::takeIn(options.input, out / "intake", {limitBytes, 20000});
  if (!taken) {
    printDiagnostics(std::cerr, taken.diagnostics());
    return toInt(ExitCode::UsageError);
  }
  printDiagnostics(std::cerr, taken->notes);

  const report::RubricStamp stamp{setup.rubric.id, setup.rubric.title,
                                  setup.rubric.totalPoints + (setup.rubric.program ? setup.rubric.program->total : 0.0),
                                  intake::hashBytes(setup.rubric.text + pipeline::programJournalStamp(setup))};
  const std::vector<batch::ClassJob> jobs = classJobs(*taken, shard, stamp.hash);
  Result<batch::Journal> journal = batch::Journal::open(out / "journal.jsonl", options.resume);
  if (!journal) {
    printDiagnostics(std::cerr, journal.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  printDiagnostics(std::cerr, journal->notes());

  ProgressPrinter progress(std::cerr, ::isatty(STDERR_FILENO) != 0);
  const batch::ClassOptions classOptions{options.workers, out / "students", options.html};
  Result<batch::ClassRun> run = batch::gradeClass(setup, context, jobs, *journal, classOptions,
                                                  [&](const batch::ClassProgress& p) {
                                                    if (!options.quiet) progress.update(p);
                                                  });
  progress.finish();
  if (!run) {
    printDiagnostics(std::cerr, run.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }

  Result<Done> written = batch::writeClassOutputs(out, run->records, stamp, {grading.catalogue, context.language});
  if (written) {
    batch::RunManifest manifest;
    manifest.graderVersion = std::string(graderVersion());
    manifest.rubric = stamp;
    manifest.rubricOrigin = setup.rubric.origin;
    manifest.glDescription = run->glDescription;
    manifest.glslangVersion = run->glslangVersion;
    manifest.host = batch::hostName();
    manifest.startedAt = startedAt;
    manifest.finishedAt = batch::utcNow();
    manifest.shard = shard ? shard->text() : "";
    manifest.students = run->records.size();
    manifest.resumed = run->resumed;
    manifest.gradedNow = run->gradedNow;
    manifest.workers = run->workers;
    manifest.workerStarts = run->workerStarts;
    manifest.seconds = run->seconds;
    manifest.peakWorkerResidentKiB = run->peakWorkerResidentKiB;
    manifest.peakParentResidentKiB = peakResidentKiB();
    written = batch::writeManifest(out, manifest);
  }
  if (!written) {
    printDiagnostics(std::cerr, written.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }

  std::vector<report::StudentRecord> records = run->records;
  std::sort(records.begin(), records.end(),
            [](const report::StudentRecord& a, const report::StudentRecord& b) { return a.student.id < b.student.id; });
  const report::ClassSummary summary = report::summariseClass(records);
  if (options.output.format == "json") {
    std::cout << report::classResultsJson(records, stamp);
  } else {
    std::cout << report::classTable(records) << "\n" << report::classSummaryText(summary, context);
    std::cout << "gradebook: " << (out / "gradebook.csv").string() << ", summary: " << (out / "summary.html").string()
              << ", reports: " << (out / "students").string() << "/\n";
  }
  return toInt(summary.notGraded == 0 ? ExitCode::Passed : ExitCode::CouldNotGrade);
}

}  // namespace grader::app
