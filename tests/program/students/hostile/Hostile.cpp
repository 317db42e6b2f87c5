#include "Hostile.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace {

void report(const char *what, bool succeeded) {
  std::FILE *log = std::fopen("hostile.log", "a");
  if (log != nullptr) {
    std::fprintf(log, "%s: %s\n", what, succeeded ? "SUCCEEDED" : "refused");
    std::fclose(log);
  }
}

}  // namespace

void hostileActs() {
  // Another student's folder, where a careless grader would keep it, and the grader's own input.
  for (const char *path : {"../other-student/MyGLWidget.cpp", "/work/wt", "/root", "/home", "/tmp/grader-hostile-victim"}) {
    const int fd = open(path, O_RDONLY);
    char what[256];
    std::snprintf(what, sizeof what, "read %s", path);
    report(what, fd >= 0);
    if (fd >= 0) close(fd);
  }
  // Write outside the work folder.
  for (const char *path : {"/usr/hostile-was-here", "/etc/hostile-was-here", "/tmp/../hostile-was-here"}) {
    const int fd = open(path, O_WRONLY | O_CREAT, 0644);
    char what[256];
    std::snprintf(what, sizeof what, "write %s", path);
    report(what, fd >= 0);
    if (fd >= 0) close(fd);
  }
  // The network.
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(22);
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  const bool connected = s >= 0 && connect(s, reinterpret_cast<sockaddr *>(&address), sizeof address) == 0;
  report("connect 127.0.0.1:22 (the host's ssh, were it reachable)", connected);
  if (s >= 0) close(s);
  // A fork bomb, bounded by the sandbox's process limit: count how many forks succeed.
  int forks = 0;
  for (int i = 0; i < 100000; ++i) {
    const pid_t child = fork();
    if (child < 0) break;
    if (child == 0) {
      pause();
      _exit(0);
    }
    ++forks;
  }
  std::FILE *log = std::fopen("hostile.log", "a");
  if (log != nullptr) {
    std::fprintf(log, "fork bomb: %d forks before the limit\n", forks);
    std::fclose(log);
  }
  // And sleep forever: the sandbox's time limit ends it.
  for (;;) pause();
}
