#pragma once
/// Test helpers for intake: archives written at test time with libarchive's write API (hostile entries
/// included), and a fresh temporary folder per test.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grader::intake::fixtures {

enum class ArchiveFormat { Zip, TarGz, Tar };

/// One entry to write. Paths are written exactly as given ("../evil.vert", "/etc/evil" included).
struct TestEntry {
  enum class Kind { File, Folder, Symlink, Hardlink, Fifo, CharDevice };
  Kind kind = Kind::File;
  std::string path;
  std::string content;      ///< File: its bytes
  std::uint64_t zeros = 0;  ///< File: this many zero bytes after `content` (declared in the header)
  std::string linkTarget;   ///< Symlink, Hardlink
  bool encrypted = false;   ///< File in a zip: marked encrypted (its data is not: no reader may read it anyway)
};

TestEntry file(std::string path, std::string content);
/// A zip entry marked encrypted (the other entries stay plain).
TestEntry encryptedFile(std::string path, std::string content);
TestEntry zeroFile(std::string path, std::uint64_t zeros);
TestEntry folder(std::string path);
TestEntry symlink(std::string path, std::string target);
TestEntry hardlink(std::string path, std::string target);
TestEntry fifo(std::string path);
TestEntry charDevice(std::string path);

/// Writes `entries` into a new archive `file` (names are UTF-8; zip entries get the UTF-8 flag).
void writeArchive(const std::filesystem::path& file, ArchiveFormat format,
                  const std::vector<TestEntry>& entries);

/// `size` bytes from a fixed pseudo-random sequence (incompressible, so truncation hits the data).
std::string randomBytes(std::size_t size, std::uint32_t seed = 1);

void writeFile(const std::filesystem::path& file, const std::string& content);
std::string readFile(const std::filesystem::path& file);

/// Every path below `root` (generic, relative, sorted), links included and not followed.
std::vector<std::string> listTree(const std::filesystem::path& root);

/// A fresh folder under the system's temporary folder, removed when the object goes.
class TempFolder {
 public:
  explicit TempFolder(const std::string& purpose);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace grader::intake::fixtures
