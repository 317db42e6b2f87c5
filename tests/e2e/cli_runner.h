#pragma once
// Runs the real `grader` executable, as a user would, and captures what it prints and its exit code.

#include <cstdio>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

namespace grader::e2e {

struct CliRun {
  int exitCode = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Quotes an argument for /bin/sh.
inline std::string shellQuote(const std::string& arg) {
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs GRADER_EXE with `args` (already quoted as needed); stderr goes to a temporary file.
inline CliRun runGrader(const std::string& args) {
  char errTemplate[] = "/tmp/grader-e2e-stderr-XXXXXX";
  const int errFd = ::mkstemp(errTemplate);
  if (errFd >= 0) ::close(errFd);
  const std::string errFile = errTemplate;
  const std::string command = shellQuote(GRADER_EXE) + " " + args + " 2>" + shellQuote(errFile);
  CliRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* err = std::fopen(errFile.c_str(), "r")) {
    while ((n = std::fread(buffer, 1, sizeof buffer, err)) > 0) run.err.append(buffer, n);
    std::fclose(err);
  }
  std::remove(errFile.c_str());
  return run;
}

}  // namespace grader::e2e
