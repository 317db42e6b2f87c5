// bin/grader and bin/grader-worker of the bundle that scripts/make-bundle.sh packs: a static executable that
// starts the real executable (libexec/<its own name>) through the bundle's own dynamic loader, with the
// bundle's libraries only, so that the bundle runs on any x86-64 Linux from any folder, whatever the system
// has (Gradescope's Ubuntu images, an empty chroot). It finds the bundle from /proc/self/exe, so a symbolic
// link to it (/usr/local/bin/grader) works too. Linked with -static: it needs no library itself.
//
//   <bundle>/bin/NAME ARGS...  ->  <bundle>/lib/ld-linux-x86-64.so.2 --library-path <bundle>/lib
//                                    --argv0 ARGV0 <bundle>/libexec/NAME ARGS...
// with GRADER_WORKER=<bundle>/bin/grader-worker (unless set: `grader` finds its worker through it, as
// /proc/self/exe is the loader), GRADER_IMAGE_MODULE=<bundle>/libexec/grader_image.so (the pictures' module,
// likewise), LOCPATH and GCONV_PATH pointing into the bundle (the C.UTF-8 locale and the character set
// converters glibc loads at run time).

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace {

int fail(const std::string& what, const std::string& path) {
  fprintf(stderr, "grader bundle: %s %s: %s\n", what.c_str(), path.c_str(), strerror(errno));
  return 127;
}

/// `path` without its last component ("/a/b/c" -> "/a/b").
std::string parent(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

int main(int argc, char** argv) {
  char self[PATH_MAX];
  const ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
  if (length <= 0) return fail("cannot read", "/proc/self/exe (is /proc mounted?)");
  self[length] = '\0';
  const std::string exe = self;
  const std::string name = exe.substr(exe.rfind('/') + 1);
  const std::string root = parent(parent(exe));  // <bundle>/bin/NAME -> <bundle>
  const std::string lib = root + "/lib";
  const std::string loader = lib + "/ld-linux-x86-64.so.2";
  const std::string real = root + "/libexec/" + name;
  if (access(real.c_str(), X_OK) != 0) return fail("cannot run", real);
  setenv("GRADER_WORKER", (root + "/bin/grader-worker").c_str(), 0);
  setenv("GRADER_IMAGE_MODULE", (root + "/libexec/grader_image.so").c_str(), 0);
  setenv("LOCPATH", (lib + "/locale").c_str(), 1);
  setenv("GCONV_PATH", (lib + "/gconv").c_str(), 1);

  std::vector<char*> args{const_cast<char*>(loader.c_str()), const_cast<char*>("--library-path"),
                          const_cast<char*>(lib.c_str()),    const_cast<char*>("--argv0"),
                          argv[0],                           const_cast<char*>(real.c_str())};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(loader.c_str(), args.data());
  return fail("cannot start", loader);
}
