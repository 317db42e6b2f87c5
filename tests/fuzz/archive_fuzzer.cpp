// Fuzz target: archive intake (intake/archive.h). The bytes are an archive, written to a file in a
// per-process temporary folder; unpackInto unpacks it into a work folder nested a few levels down, with
// small limits (1 MiB, 200 entries), and listArchive lists it. After each input the target aborts when
// anything was written outside the work folder (an escape with '..' lands in the folders around it), when
// the work folder holds anything but regular files and folders (links, FIFOs, devices), or when it holds
// more than the limits allow.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "grader/intake/archive.h"
#include "tests/fuzz/fuzz_temp_folder.h"

namespace {

namespace fs = std::filesystem;
using namespace grader;

constexpr std::uint64_t kMaxBytes = 1 << 20;
constexpr std::size_t kMaxEntries = 200;

[[noreturn]] void escaped(const fs::path& path, const char* what) {
  std::fprintf(stderr, "archive_fuzzer: %s: %s\n", what, path.c_str());
  std::abort();
}

/// Aborts unless everything under `base` is the archive, the folders around the work folder, or inside it.
void checkNothingOutside(const fs::path& base, const fs::path& archive, const fs::path& work) {
  std::error_code ec;
  for (fs::path around = work; around != base; around = around.parent_path()) {
    if (!fs::is_directory(fs::symlink_status(around, ec))) escaped(around, "a folder around the work folder changed");
  }
  for (auto it = fs::recursive_directory_iterator(base, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path& path = it->path();
    if (path == archive) continue;
    const auto [end, rest] = std::mismatch(work.begin(), work.end(), path.begin(), path.end());
    if (end == work.end()) continue;  // the work folder or inside it
    // A folder on the way to the work folder (path is a prefix of work) is fine; anything else escaped.
    if (rest == path.end()) continue;
    escaped(path, "written outside the work folder");
  }
  if (ec) escaped(base, ec.message().c_str());
}

/// Aborts when the work folder holds a link or special file, or more than the limits allow.
void checkWorkFolder(const fs::path& work) {
  std::error_code ec;
  std::uint64_t bytes = 0;
  std::size_t files = 0;
  for (auto it = fs::recursive_directory_iterator(work, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::file_status status = it->symlink_status(ec);
    if (fs::is_directory(status)) continue;
    if (!fs::is_regular_file(status)) escaped(it->path(), "not a regular file or folder");
    bytes += fs::file_size(it->path(), ec);
    ++files;
  }
  if (bytes > kMaxBytes) escaped(work, "more bytes than the limit");
  if (files > kMaxEntries) escaped(work, "more files than the limit");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ProcessTempFolder kFolder("intake");
  const fs::path& base = kFolder.fresh();
  const fs::path archive = base / "student.zip";
  const fs::path work = base / "outer" / "a" / "b" / "work";
  {
    std::ofstream out(archive, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  std::error_code ec;
  fs::create_directories(work, ec);

  intake::UnpackTarget target;
  target.root = work / "student";
  target.name = "student";
  target.limits = intake::IntakeLimits{kMaxBytes, kMaxEntries};
  target.collectArchives = true;
  // Odd sizes unpack into a folder inside the student's, as a student's own lab3.zip is.
  const std::vector<std::string> into = size % 2 == 1 ? std::vector<std::string>{"lab3"} : std::vector<std::string>{};
  intake::unpackInto(archive, "student.zip", target, into);
  if (target.entries > kMaxEntries + 1) std::abort();  // unpacking stops at the first entry over the limit
  checkNothingOutside(base, archive, work);
  checkWorkFolder(work);

  const Result<intake::ArchiveListing> listing = intake::listArchive(archive, "student.zip");
  (void)listing;
  kFolder.fresh();
  return 0;
}
