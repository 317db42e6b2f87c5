#include "grader/batch/class_grading.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "grader/batch/class_outputs.h"
#include "grader/core/version.h"
#include "grader/intake/submission_hash.h"
#include "grader/pipeline/grade_program.h"
#include "grader/pipeline/shared_jobs.h"

namespace grader::batch {
namespace {

using Clock = std::chrono::steady_clock;

/// What the grading threads share; every member is guarded by `mutex`.
struct SharedState {
  std::mutex mutex;
  ClassProgress progress;
  std::vector<std::optional<report::StudentRecord>> records;
  std::optional<Failure> failure;  ///< the first write that failed: the batch stops taking new jobs
  std::size_t gradedNow = 0;
  std::size_t mesaDefaultRuns = 0;
  std::uint64_t peakWorkerKiB = 0;
  std::string glDescription;
  std::string glslangVersion;
};

pipeline::SubmissionResult gradeJob(const pipeline::GradingSetup& setup, const ClassJob& job,
                                    sandbox::WorkerProcess& worker, int attempt) {
  if (job.problem) return pipeline::notGraded(setup, job.student.id, *job.problem, job.notes, attempt);
  if (job.refusal) return pipeline::submissionRefused(setup, job.student.id, *job.refusal, job.notes);
  pipeline::SubmissionResult result = pipeline::gradeLab(setup, job.folder, worker, attempt);
  result.diagnostics.insert(result.diagnostics.begin(), job.notes.begin(), job.notes.end());
  return result;
}

/// The result and record of one job. An exception (out of memory in the grader, say) becomes this student's
/// internal error rather than the end of the batch.
struct GradedJob {
  pipeline::SubmissionResult result;
  report::StudentRecord record;
};

report::StudentRecord recordOf(const pipeline::SubmissionResult& result, const ClassJob& job,
                               const report::ReportContext& context) {
  report::StudentRecord record = report::studentRecord(result, job.student, job.key, context);
  // The instructor reads the record's summary (the terminal's table, results.json); the student reads the
  // report and the feedback, which keep the sentence meant for them.
  if (result.outsideFault) record.summary = result.outsideFault->forInstructor;
  if (job.identityConflict && record.points) {
    record.points.reset();
    record.summary = *job.identityConflict;
    record.feedback = "Your grade was not entered automatically: the download the instructor graded holds "
                      "another student with your participant number. The instructor will enter it.\n" +
                      record.feedback;
  }
  return record;
}

GradedJob gradeAndRecord(const pipeline::GradingSetup& setup, const report::ReportContext& context,
                         const ClassJob& job, sandbox::WorkerProcess& worker, int attempt) {
  try {
    pipeline::SubmissionResult result = gradeJob(setup, job, worker, attempt);
    result.submission = job.student.id;
    report::StudentRecord record = recordOf(result, job, context);
    return {std::move(result), std::move(record)};
  } catch (const std::exception& e) {
    pipeline::SubmissionResult result = pipeline::notGraded(
        setup, job.student.id,
        {FaultOrigin::Grader,
         std::string("the grader failed on this submission (") + e.what() +
             "): run again with --resume; if it fails again, report it",
         "the grader failed on your submission: this is a problem of the grader, not of your work, and it will be "
         "graded again"},
        job.notes, attempt);
    report::StudentRecord record = recordOf(result, job, context);
    return {std::move(result), std::move(record)};
  }
}

void removeIntakeCopy(const ClassJob& job, const ClassOptions& options) {
  if (options.keepIntake || job.intakeCopy.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(job.intakeCopy, ec);
}

}  // namespace

std::string journalKey(const std::string& submissionHash, const std::string& rubricHash, const std::string& options) {
  return intake::hashBytes(submissionHash + "\n" + rubricHash + "\n" + std::string(graderVersion()) + "\n" + options);
}

std::string GradingOptions::keyText() const {
  return fmt::format("timeout={} memory-mib={} lang={} html={}", timeoutSeconds, memoryMiB, language,
                     html ? "yes" : "no");
}

Result<ClassRun> gradeClass(const pipeline::GradingSetup& setup, const report::ReportContext& context,
                            const std::vector<ClassJob>& jobs, Journal& journal, const OutputFolder& out,
                            const ClassOptions& options, const ProgressListener& onProgress) {
  const Clock::time_point start = Clock::now();
  SharedState shared;
  shared.records.resize(jobs.size());
  shared.progress.total = jobs.size();

  // What the journal already holds is not graded again.
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (std::optional<report::StudentRecord> done = journal.find(jobs[i].student.id, jobs[i].key)) {
      shared.progress.notGraded += done->graded ? 0 : 1;
      shared.records[i] = std::move(done);
      ++shared.progress.resumed;
      ++shared.progress.done;
      removeIntakeCopy(jobs[i], options);
    } else {
      pending.push_back(i);
    }
  }
  if (onProgress) onProgress(shared.progress);

  // Identical submissions share one worker run (pipeline/shared_jobs.h): which are identical is known first.
  std::vector<std::optional<std::string>> identities(jobs.size());
  for (const std::size_t i : pending)
    if (!jobs[i].problem && !jobs[i].refusal) identities[i] = pipeline::shaderIdentity(setup, jobs[i].folder);
  pipeline::SharedJobs sharedJobs(identities);
  // Identical submissions graded one after the other: a shared run is held only until its last holder is done.
  std::stable_sort(pending.begin(), pending.end(), [&](std::size_t a, std::size_t b) {
    return identities[b] && (!identities[a] || *identities[a] < *identities[b]);
  });
  // Only what two submissions share is worth holding on to: a class of thousands keeps no text of the others.
  for (std::optional<std::string>& identity : identities)
    if (identity && !sharedJobs.isShared(*identity)) identity.reset();
  pipeline::GradingSetup sharing = setup;
  sharing.sharedJobs = &sharedJobs;

  const std::size_t cores = std::max<std::size_t>(1, std::thread::hardware_concurrency());
  const std::size_t workers = std::min(std::max<std::size_t>(1, options.workers == 0 ? cores : options.workers),
                                       std::max<std::size_t>(1, pending.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> workerStarts{0};
  // Jobs whose first run timed out or was stopped by the machine: graded again once every other job is done,
  // one at a time on an idle worker, before anything of theirs is written.
  std::vector<std::size_t> retries;

  // Writes a graded job's reports, then its journal line; false once a write failed (the batch stops).
  const auto keep = [&](std::size_t index, pipeline::SubmissionResult& result, const report::StudentRecord& graded) {
    const ClassJob& job = jobs[index];
    // The reports first, then the journal line: a run killed between the two grades the student again and
    // writes the same bytes.
    Result<Done> written =
        writeStudentReports(out, studentFolder(job.student.id), setup, result, context, options.html);
    std::unique_lock<std::mutex> lock(shared.mutex);
    if (!written) {
      if (!shared.failure) shared.failure = written.failure();
      return false;
    }
    Result<report::StudentRecord> held = journal.append(graded);
    if (!held) {
      if (!shared.failure) shared.failure = held.failure();
      return false;
    }
    // Kept as --resume will read it (the same bytes either way), in a record of its own: assigned over
    // `graded`, its strings would keep the capacity of the result they no longer hold.
    report::StudentRecord& kept = shared.records[index].emplace(std::move(held).value());
    ++shared.gradedNow;
    if (result.workerEnvironment.glSettings == sandbox::glSettingsName(sandbox::GlSettings::MesaDefault))
      ++shared.mesaDefaultRuns;
    shared.peakWorkerKiB = std::max(shared.peakWorkerKiB, result.workerEnvironment.peakResidentKiB);
    if (!result.workerEnvironment.glslangVersion.empty()) shared.glslangVersion = result.workerEnvironment.glslangVersion;
    if (!result.glDescription.empty()) shared.glDescription = result.glDescription;
    ++shared.progress.done;
    shared.progress.notGraded += kept.graded ? 0 : 1;
    shared.progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    shared.progress.last = &kept;
    if (onProgress) onProgress(shared.progress);
    shared.progress.last = nullptr;
    lock.unlock();
    removeIntakeCopy(job, options);  // journaled: the copy is no longer needed (outside the lock: it may be large)
    return true;
  };

  const auto gradeLoop = [&] {
    sandbox::WorkerProcess worker(setup.workerExecutable, pipeline::workerLimits(setup), setup.scene.vertexCount());
    for (;;) {
      {
        const std::lock_guard<std::mutex> lock(shared.mutex);
        if (shared.failure) break;
      }
      const std::size_t n = next.fetch_add(1);
      if (n >= pending.size()) break;
      auto [result, graded] = gradeAndRecord(sharing, context, jobs[pending[n]], worker, 1);
      sharedJobs.release(identities[pending[n]]);
      // A job intake could not take in is not retried within the run: nothing about it changes before the next.
      if (pipeline::deservesRetry(result) && !jobs[pending[n]].problem) {
        const std::lock_guard<std::mutex> lock(shared.mutex);
        retries.push_back(pending[n]);
        continue;
      }
      if (!keep(pending[n], result, graded)) break;
    }
    worker.stop();
    workerStarts += worker.starts();
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < workers && !pending.empty(); ++t) threads.emplace_back(gradeLoop);
  for (std::thread& thread : threads) thread.join();

  if (!retries.empty() && !shared.failure) {
    std::sort(retries.begin(), retries.end());
    // Under Mesa's defaults: a shader that timed out under the fast settings already ran under them once.
    sandbox::WorkerLimits limits = pipeline::workerLimits(setup);
    limits.gl = sandbox::GlSettings::MesaDefault;
    sandbox::WorkerProcess worker(setup.workerExecutable, limits, setup.scene.vertexCount());
    for (const std::size_t index : retries) {
      auto [result, graded] = gradeAndRecord(setup, context, jobs[index], worker, 2);
      if (!keep(index, result, graded)) break;
    }
    worker.stop();
    workerStarts += worker.starts();
  }

  if (shared.failure) return *shared.failure;
  ClassRun run;
  run.resumed = shared.progress.resumed;
  run.gradedNow = shared.gradedNow;
  run.workers = pending.empty() ? 0 : workers;
  run.workerStarts = workerStarts.load();
  run.mesaDefaultRuns = shared.mesaDefaultRuns;
  run.sharedRuns = sharedJobs.sharedSubmissions();
  run.peakWorkerResidentKiB = shared.peakWorkerKiB;
  run.glDescription = shared.glDescription;
  run.glslangVersion = shared.glslangVersion;
  for (std::optional<report::StudentRecord>& record : shared.records) run.records.push_back(std::move(*record));
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

}  // namespace grader::batch
