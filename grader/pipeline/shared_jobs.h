#pragma once
/// Grading identical shaders once per class run. In a real class many submissions are the same shader (the
/// skeleton handed back, copies, files that differ only in comments or spacing); a submission whose shaders are
/// those of another (the same files at the same paths, the same code on every line) gets the worker run of the
/// other and is judged from it as if it had run itself: its own report, its own paths, its own lines (every line
/// is the same, only comments and spacing differ, so every line number is right for both). Within one process
/// and one run only: never across shards, never into a resumed run's journal.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grader/sandbox/worker_process.h"

namespace grader::pipeline {

struct GradingSetup;

/// `bytes` of a shader without its comments and spacing, every line where it was: a comment counts as a space,
/// a space stays only between two words or two punctuators (one space for a run; a preprocessor line keeps one
/// wherever it had some), and no line begins or ends with one. Nothing when the text is not one
/// whose meaning survives that for certain (not UTF-8, a byte-order mark, a carriage return, a NUL, an
/// unterminated comment, a line ending in a backslash): such a file shares only with a byte-identical one.
std::optional<std::string> normalisedShaderText(std::string_view bytes);

/// What a submission's shaders are for sharing under `setup`: each located shader's path in the submission and
/// its normalised text (else its bytes). Nothing when no shader is located or one cannot be read: such a
/// submission is graded on its own.
std::optional<std::string> shaderIdentity(const GradingSetup& setup, const std::filesystem::path& submission);

/// The same for shaders already located: (path in the submission, file) of each, the vertex shader first.
std::optional<std::string> shaderIdentity(const std::vector<std::pair<std::string, std::filesystem::path>>& shaders);

/// The runs the submissions of one class run share. Thread-safe: one object serves every grading thread.
class SharedJobs {
 public:
  /// `identities`: shaderIdentity of every submission this run will grade (repeats are what is shared).
  explicit SharedJobs(const std::vector<std::optional<std::string>>& identities);

  /// runAlone() (the submission's own worker.run(request)) for a submission of `identity`, or, when a submission
  /// of the same identity ran the same request (or is running it), that run (`shared` then true). Only a run
  /// that finished is shared: one that timed out, crashed or was stopped by the machine leaves the next
  /// submission to run on its own. Runs of different submissions go on at the same time.
  sandbox::WorkerRun run(const std::optional<std::string>& identity, const sandbox::WorkerRequest& request,
                         const std::function<sandbox::WorkerRun()>& runAlone, bool& shared);

  /// A submission of `identity` is done: once every one of them is, their runs are let go.
  void release(const std::optional<std::string>& identity);

  /// Whether any two submissions of the run share their shaders (else nothing is worth an identity).
  bool anyShared() const;
  /// Whether two submissions of the run or more have `identity`.
  bool isShared(const std::string& identity) const;

  /// Submissions whose grading job was another's, so far.
  std::size_t sharedSubmissions() const;

 private:
  struct Entry {
    std::size_t remaining = 0;  ///< submissions of this identity not yet released
    std::map<std::string, std::shared_future<sandbox::WorkerRun>> runs;  ///< by request, without its files
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;  ///< identities held by two submissions or more
  std::size_t shared_ = 0;
};

}  // namespace grader::pipeline
