#pragma once
// Running a part of a test as a user that file permissions apply to. Root reads and writes everything, so a
// test of what the grader does with a folder it may not read means nothing as root (and CI runs as root): there
// the part runs as nobody (uid and gid 65534), in a child process, on files the test hands over to nobody.
// Not as root, it runs as the test's own user, to whom the permissions apply already. Nothing is skipped.

#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <system_error>

namespace grader::testing_support {

constexpr uid_t kNobodyUid = 65534;
constexpr gid_t kNobodyGid = 65534;

inline bool runningAsRoot() { return ::geteuid() == 0; }

/// Makes `path` and everything below it (links not followed) belong to the user runUnprivileged runs as.
inline void handOver(const std::filesystem::path& path) {
  if (!runningAsRoot()) return;
  std::error_code ec;
  (void)::lchown(path.c_str(), kNobodyUid, kNobodyGid);
  if (!std::filesystem::is_directory(std::filesystem::symlink_status(path, ec))) return;
  for (std::filesystem::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
    (void)::lchown(it->path().c_str(), kNobodyUid, kNobodyGid);
}

/// Runs `body` in a child process as nobody when the test runs as root (else as the test's user) and returns its
/// exit code: body's result, 125 when the child could not drop its privileges, -1 when it died of a signal.
inline int runUnprivileged(const std::function<int()>& body) {
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    if (runningAsRoot() && (::setgroups(0, nullptr) != 0 || ::setgid(kNobodyGid) != 0 || ::setuid(kNobodyUid) != 0))
      ::_exit(125);
    ::_exit(body());
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The command prefix that runs a program as nobody when the test runs as root ("" otherwise): setpriv, from
/// util-linux, which every Debian system has.
inline std::string unprivilegedPrefix() {
  return runningAsRoot() ? "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups -- " : "";
}

}  // namespace grader::testing_support
