#pragma once
// What the benchmarks share: medians, timing a piece of work, running a process to its end.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace grader::bench {

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Wall-clock seconds `work` takes.
inline double seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Runs `argv` to completion with stdout (and stderr, when `quiet`) discarded; returns its exit code.
inline int runProcess(const std::vector<std::string>& argv, bool quiet = false) {
  std::fflush(nullptr);  // else the child's freopen writes what this process had buffered a second time
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    if (quiet) std::freopen("/dev/null", "w", stderr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Mesa's settings for the GL a process runs itself (the floors): GALLIVM_PERF=nopt as the grader's workers
/// run by default (sandbox::GlSettings::Fast), or Mesa's defaults. Mesa reads them once, when the process makes
/// its first GL context: set them before.
inline void useFastGl(bool fast) {
  if (fast) ::setenv("GALLIVM_PERF", "nopt", 1);
  else ::unsetenv("GALLIVM_PERF");
}

/// Runs `work` in a child process (so that it may make a GL context under settings of its own) and returns
/// the numbers it returned; empty when the child failed.
inline std::vector<double> inChild(const std::function<std::vector<double>()>& work) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const std::vector<double> values = work();
    const char* data = reinterpret_cast<const char*>(values.data());
    std::size_t left = values.size() * sizeof(double);
    while (left > 0) {
      const ssize_t n = ::write(fds[1], data, left);
      if (n <= 0) ::_exit(1);
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    std::fflush(nullptr);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string bytes;
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) bytes.append(buffer, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  std::vector<double> values(bytes.size() / sizeof(double));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(double));
  return values;
}

}  // namespace grader::bench
