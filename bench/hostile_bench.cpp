// Benchmark of the hostile-input corpus (tests/hostile/corpus.h): each case through the real
// `grader check PATH --timeout T --format json`, under the budget its test uses, repeated; prints per case the
// verdict and the medians of the wall-clock time and of the processor time (the grader and its worker).
// The tests assert verdicts and messages only; what each case costs is measured here.
//
// Usage: hostile_bench [repetitions (default 3)] [case name ...]   (no names: every case)
// Prints medians; the machine is shared and noisy.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "bench/measure.h"
#include "tests/hostile/corpus.h"

namespace {

namespace fs = std::filesystem;
using namespace grader;
using namespace grader::hostile;

struct Measured {
  int exitCode = -1;
  double wallSeconds = 0.0;
  double cpuSeconds = 0.0;  ///< user + system of the grader and every child it waited for (its worker)
  std::string verdict;
};

/// Runs `grader check` on `path` with stdout into `outFile`; times it and reads its verdict.
Measured checkOnce(const fs::path& path, int timeoutSeconds, const fs::path& outFile) {
  const std::string timeout = std::to_string(timeoutSeconds);
  const std::vector<std::string> argv = {GRADER_EXE, "check", path.string(), "--timeout", timeout, "--format",
                                         "json"};
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::freopen(outFile.c_str(), "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Measured m;
  m.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // wait4 reports the child itself; its own waited-for children (the worker) are in its RUSAGE_CHILDREN,
  // which the kernel adds to the child's figures once it has reaped them.
  m.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  m.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const nlohmann::json report = nlohmann::json::parse(readFile(outFile), nullptr, false);
  m.verdict = report.is_object() ? report.value("verdict", "?") : "no report";
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::set<std::string> only;
  for (int i = 2; i < argc; ++i) only.insert(argv[i]);

  TempFolder dir("bench");
  std::printf("hostile corpus, %d repetitions per case, `grader check --timeout T --format json`, medians\n\n",
              repetitions);
  std::printf("| case | budget T (s) | verdict (exit) | wall (s) | processor (s) |\n|---|---|---|---|---|\n");
  std::fflush(stdout);  // else each child's freopen(stdout) writes the header again before it execs
  for (const HostileCase& c : hostileCases()) {
    if (!only.empty() && only.count(c.name) == 0) continue;
    std::vector<double> wall, cpu;
    std::set<std::string> verdicts;
    int exitCode = -1;
    for (int r = 0; r < repetitions; ++r) {
      const fs::path student = dir.path() / (c.name + "-" + std::to_string(r));
      const fs::path checked = makeStudent(c, student);
      const Measured m = checkOnce(checked, c.timeoutSeconds, dir.path() / "report.json");
      wall.push_back(m.wallSeconds);
      cpu.push_back(m.cpuSeconds);
      verdicts.insert(m.verdict);
      exitCode = m.exitCode;
      fs::remove_all(student);
    }
    std::string verdict;
    for (const std::string& v : verdicts) verdict += (verdict.empty() ? "" : " / ") + v;
    std::printf("| %s | %d | %s (%d) | %.2f | %.2f |\n", c.name.c_str(), c.timeoutSeconds, verdict.c_str(), exitCode,
                bench::median(wall), bench::median(cpu));
    std::fflush(stdout);
  }
  return 0;
}
