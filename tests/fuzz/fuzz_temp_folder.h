#pragma once
/// A folder of the fuzz target's own under the system's temporary folder, one per process (the pid in its
/// name), so that two fuzzers or a fuzzer and a replay can run side by side. Made empty on each `fresh()`.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace grader::fuzz {

class ProcessTempFolder {
 public:
  explicit ProcessTempFolder(const std::string& target)
      : path_(std::filesystem::temp_directory_path() /
              ("grader-fuzz-" + target + "-" + std::to_string(::getpid()))) {}
  ~ProcessTempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ProcessTempFolder(const ProcessTempFolder&) = delete;
  ProcessTempFolder& operator=(const ProcessTempFolder&) = delete;

  /// Empties the folder (creating it when needed) and returns it.
  const std::filesystem::path& fresh() const {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    std::filesystem::create_directories(path_, ec);
    return path_;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace grader::fuzz
