// A class at scale: synthetic classes of growing size (from every sample of the project, each student's shader
// made distinct by a line of code of its own: bench/class_generator.h) through the real `grader grade` on N
// workers, with the HTML reports (the default). Per size: the throughput, the grader's and a worker's peak
// resident memory (from the run manifest: they must stay flat as the class grows), the journal's size and the
// output folder's.
//
// Usage: scale_bench [workers (default 2)] [size ...]   (default sizes: 500 5000)

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench/class_generator.h"
#include "bench/measure.h"

namespace {

namespace fs = std::filesystem;
using grader::bench::runProcess;
using grader::bench::seconds;

std::uintmax_t folderBytes(const fs::path& folder) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) bytes += entry.file_size();
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  const int workers = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2;
  std::vector<std::size_t> sizes;
  for (int i = 2; i < argc; ++i) sizes.push_back(static_cast<std::size_t>(std::max(10, std::atoi(argv[i]))));
  if (sizes.empty()) sizes = {500, 5000};
  ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const fs::path root = fs::temp_directory_path() / ("scale-bench-" + std::to_string(::getpid()));
  std::printf("scale_bench: %d workers, grader grade with the HTML reports\n", workers);
  std::printf("  %8s %10s %14s %14s %14s %14s %12s\n", "students", "seconds", "submissions/s", "grader peak", "worker peak",
              "journal", "outputs");
  for (const std::size_t students : sizes) {
    fs::remove_all(root);
    const fs::path classFolder = root / "class", out = root / "out";
    fs::create_directories(classFolder);
    grader::bench::generateClass(classFolder, students);
    const double s = seconds([&] {
      runProcess({GRADER_EXE, "grade", classFolder.string(), "--out", out.string(), "-q", "--workers",
                  std::to_string(workers)}, true);
    });
    std::ifstream in(out / "run-manifest.json");
    std::ostringstream text;
    text << in.rdbuf();
    const nlohmann::json manifest = nlohmann::json::parse(text.str());
    const double journal = static_cast<double>(fs::file_size(out / "journal.jsonl"));
    std::printf("  %8zu %10.1f %14.1f %10.0f MiB %10.0f MiB %10.1f MiB %8.0f MiB   (%.1f KiB journal a student)\n",
                students, s, static_cast<double>(students) / s,
                manifest.value("peakParentResidentKiB", 0.0) / 1024.0, manifest.value("peakWorkerResidentKiB", 0.0) / 1024.0,
                journal / (1024.0 * 1024.0), static_cast<double>(folderBytes(out)) / (1024.0 * 1024.0),
                journal / 1024.0 / static_cast<double>(students));
    std::fflush(stdout);
  }
  fs::remove_all(root);
  return 0;
}
