#include "grader/pipeline/shared_jobs.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "grader/core/utf8.h"
#include "grader/locate/locate.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/sandbox/protocol.h"

namespace grader::pipeline {
namespace {

/// Larger shader files are graded on their own (the worker refuses them anyway).
constexpr std::size_t kMaxIdentityBytes = 1u << 20;

/// Characters of identifiers and numbers ('.' too: "1 .5" is two tokens, "1.5" one).
bool wordCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
         static_cast<unsigned char>(c) >= 0x80;
}

std::optional<std::string> readLimited(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes(kMaxIdentityBytes + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() > kMaxIdentityBytes || in.bad()) return std::nullopt;
  return bytes;
}

/// One shader's part of an identity: its path, then its normalised text or, failing that, its bytes.
std::string identityPart(const std::string& displayPath, const std::string& bytes) {
  const std::optional<std::string> normalised = normalisedShaderText(bytes);
  return displayPath + (normalised ? "\nnormalised\n" + *normalised : "\nbytes\n" + bytes) + "\n\x1f";
}

}  // namespace

std::optional<std::string> normalisedShaderText(std::string_view bytes) {
  // What the worker reads differently (with a warning, glsl::prepareSource) or glslang's scanner does not take
  // for spacing (a form feed is a bad token there), and the marker below.
  if (bytes.find_first_of(std::string_view("\r\0\f\v\x01", 5)) != std::string_view::npos ||
      bytes.starts_with("\xEF\xBB\xBF") || firstInvalidUtf8(bytes))
    return std::nullopt;
  std::string out;
  out.reserve(bytes.size());
  bool pendingSpace = false;  // spacing (or a comment) seen since the last character written on this line
  bool directive = false;     // this line is a preprocessor directive: spacing there can matter (#define F (x))
  bool lineStart = true;
  bool numeric = false;       // the word being written is a number ("1e" then "-5" must keep their spacing)
  const auto endLine = [&] {
    if (!out.empty() && out.back() == '\\') return false;  // a line continuation: its meaning depends on spacing
    out += '\n';
    pendingSpace = false;
    directive = false;
    lineStart = true;
    return true;
  };
  for (std::size_t i = 0; i < bytes.size();) {
    const char c = bytes[i];
    if (c == '/' && i + 1 < bytes.size() && bytes[i + 1] == '/') {
      const std::size_t end = bytes.find('\n', i);
      const std::string_view comment = bytes.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i);
      if (!comment.empty() && comment.back() == '\\') return std::nullopt;  // continued onto the next line
      i = end == std::string_view::npos ? bytes.size() : end;
      pendingSpace = true;
    } else if (c == '/' && i + 1 < bytes.size() && bytes[i + 1] == '*') {
      const std::size_t end = bytes.find("*/", i + 2);
      if (end == std::string_view::npos) return std::nullopt;
      // A line break inside a comment does not end a directive, and the GL counts lines around it its own way:
      // each is kept as a marked line break, so that only comments broken the same way match.
      for (std::size_t k = i; k < end; ++k)
        if (bytes[k] == '\n') out += "\x01\n";
      i = end + 2;
      pendingSpace = true;
    } else if (c == ' ' || c == '\t') {
      pendingSpace = true;
      ++i;
    } else if (c == '\n') {
      if (!endLine()) return std::nullopt;
      ++i;
    } else {
      if (lineStart) directive = c == '#';
      lineStart = false;
      // A space stays only where it separates two tokens that would otherwise run together: two words, or two
      // punctuators (`a - -b`, `x = /**/ -1`); between a word and a punctuator it goes (`x = a` is `x=a`).
      const bool exponent = numeric && !out.empty() &&
                            (((out.back() == 'e' || out.back() == 'E') && (c == '+' || c == '-')) ||
                             (out.back() == '+' || out.back() == '-'));  // `1e - 5` is no number, `1e-5` is
      if (pendingSpace && !out.empty() && out.back() != '\n' &&
          (directive || exponent || wordCharacter(out.back()) == wordCharacter(c)))
        out += ' ';
      if (!wordCharacter(c) && !(numeric && (c == '+' || c == '-') && !out.empty() &&
                                 (out.back() == 'e' || out.back() == 'E')))
        numeric = false;
      else if (wordCharacter(c) && (out.empty() || !wordCharacter(out.back())))
        numeric = (c >= '0' && c <= '9') || c == '.';
      pendingSpace = false;
      out += c;
      ++i;
    }
  }
  if (!out.empty() && out.back() == '\\') return std::nullopt;
  // Nothing but comments and spacing: the worker tells an empty file from one of comments only.
  if (out.find_first_not_of("\x01\n") == std::string::npos) return std::nullopt;
  return out;
}

std::optional<std::string> shaderIdentity(const std::vector<std::pair<std::string, std::filesystem::path>>& shaders) {
  std::string identity;
  for (const auto& [displayPath, file] : shaders) {
    const std::optional<std::string> bytes = readLimited(file);
    if (!bytes) return std::nullopt;
    identity += identityPart(displayPath, *bytes);
  }
  return identity;
}

std::optional<std::string> shaderIdentity(const GradingSetup& setup, const std::filesystem::path& submission) {
  const locate::Location vertex = locate::findVertexShader(submission, setup.rubric.vertexShaderGlobs);
  if (vertex.unreadable || !vertex.shader) return std::nullopt;
  std::vector<std::pair<std::string, std::filesystem::path>> shaders{{vertex.shader->displayPath, vertex.shader->file}};
  if (setup.rubric.perFragment()) {
    const locate::Location fragment =
        locate::findFragmentShader(submission, setup.rubric.fragmentShaderGlobs, *vertex.shader);
    if (fragment.unreadable || !fragment.shader) return std::nullopt;
    shaders.emplace_back(fragment.shader->displayPath, fragment.shader->file);
  }
  return shaderIdentity(shaders);
}

SharedJobs::SharedJobs(const std::vector<std::optional<std::string>>& identities) {
  std::map<std::string, std::size_t> counts;
  for (const std::optional<std::string>& identity : identities)
    if (identity) ++counts[*identity];
  for (const auto& [identity, count] : counts)
    if (count > 1) entries_[identity].remaining = count;
}

sandbox::WorkerRun SharedJobs::run(const std::optional<std::string>& identity, const sandbox::WorkerRequest& request,
                                   const std::function<sandbox::WorkerRun()>& runAlone, bool& shared) {
  shared = false;
  if (!identity) return runAlone();
  // The request without where this submission's files are: what the run depends on beyond the identity.
  sandbox::WorkerRequest general = request;
  general.shaderFile.clear();
  general.fragmentFile.clear();
  const std::string key = sandbox::encodeRequest(general);
  std::promise<sandbox::WorkerRun> produced;
  std::shared_future<sandbox::WorkerRun> waiting;
  bool alone = false;
  {
    // Only the lookup under the lock: the runs themselves go on in parallel.
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto entry = entries_.find(*identity);
    if (entry == entries_.end()) {
      alone = true;  // nobody else has these shaders
    } else if (const auto found = entry->second.runs.find(key); found != entry->second.runs.end()) {
      waiting = found->second;
    } else {
      entry->second.runs.emplace(key, produced.get_future().share());
    }
  }
  if (alone) return runAlone();
  if (waiting.valid()) {
    try {
      sandbox::WorkerRun run = waiting.get();
      // A message with a column (the GL's) points into the other student's spacing: this one runs itself.
      const bool columns = run.result && std::any_of(run.result->diagnostics.begin(), run.result->diagnostics.end(),
                                                     [](const Diagnostic& d) { return d.where.column != 0; });
      if (run.exit == sandbox::WorkerExit::Finished && !columns) {
        shared = true;
        if (!request.pictureBinding) {
          const std::lock_guard<std::mutex> lock(mutex_);
          ++shared_;
        }
        return run;
      }
    } catch (...) {
      // The other submission's run ended in an exception: this one runs on its own.
    }
    return runAlone();
  }
  sandbox::WorkerRun run;
  try {
    run = runAlone();
  } catch (...) {
    produced.set_exception(std::current_exception());
    throw;
  }
  if (run.exit != sandbox::WorkerExit::Finished) {
    // Not shared: the next submission of these shaders runs on its own (a time-out or the machine's trouble
    // is judged, and retried, per submission).
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto entry = entries_.find(*identity); entry != entries_.end()) entry->second.runs.erase(key);
  }
  produced.set_value(run);
  return run;
}

void SharedJobs::release(const std::optional<std::string>& identity) {
  if (!identity) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto entry = entries_.find(*identity);
  if (entry == entries_.end()) return;
  if (entry->second.remaining <= 1) {
    entries_.erase(entry);
  } else {
    --entry->second.remaining;
  }
}

bool SharedJobs::isShared(const std::string& identity) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.count(identity) != 0;
}

bool SharedJobs::anyShared() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return !entries_.empty();
}

std::size_t SharedJobs::sharedSubmissions() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return shared_;
}

}  // namespace grader::pipeline
