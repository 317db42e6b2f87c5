#include "tests/intake/archive_builder.h"

#include <archive.h>
#include <archive_entry.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "grader/intake/archive.h"

namespace grader::intake::fixtures {
namespace fs = std::filesystem;

TestEntry file(std::string path, std::string content) {
  return {TestEntry::Kind::File, std::move(path), std::move(content), 0, "", false};
}
TestEntry encryptedFile(std::string path, std::string content) {
  TestEntry entry = file(std::move(path), std::move(content));
  entry.encrypted = true;
  return entry;
}
TestEntry zeroFile(std::string path, std::uint64_t zeros) {
  return {TestEntry::Kind::File, std::move(path), "", zeros, "", false};
}
TestEntry folder(std::string path) {
  return {TestEntry::Kind::Folder, std::move(path), "", 0, "", false};
}
TestEntry symlink(std::string path, std::string target) {
  return {TestEntry::Kind::Symlink, std::move(path), "", 0, std::move(target), false};
}
TestEntry hardlink(std::string path, std::string target) {
  return {TestEntry::Kind::Hardlink, std::move(path), "", 0, std::move(target), false};
}
TestEntry fifo(std::string path) {
  return {TestEntry::Kind::Fifo, std::move(path), "", 0, "", false};
}
TestEntry charDevice(std::string path) {
  return {TestEntry::Kind::CharDevice, std::move(path), "", 0, "", false};
}

namespace {

struct WriterDeleter {
  void operator()(struct archive* a) const { archive_write_free(a); }
};
struct EntryDeleter {
  void operator()(struct archive_entry* e) const { archive_entry_free(e); }
};

void check(int status, struct archive* a, const std::string& what) {
  if (status < ARCHIVE_WARN) {
    throw std::runtime_error(what + ": " + (archive_error_string(a) ? archive_error_string(a) : "?"));
  }
}

}  // namespace

namespace {

/// Sets the "encrypted" bit of the zip entries marked so, in their local headers and the central directory:
/// what a reader sees of an encrypted entry (libarchive writes encryption for a whole archive or none).
void markEncrypted(const fs::path& file, const std::vector<TestEntry>& entries) {
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    bytes = text.str();
  }
  const auto u16 = [&](std::size_t at) {
    return static_cast<std::size_t>(static_cast<unsigned char>(bytes[at])) |
           static_cast<std::size_t>(static_cast<unsigned char>(bytes[at + 1])) << 8;
  };
  for (const TestEntry& spec : entries) {
    if (!spec.encrypted) continue;
    // Local header: signature, version (2), flags (2) at 6, ..., name length at 26, name at 30.
    // Central header: signature, made by (2), version (2), flags (2) at 8, ..., name length at 28, name at 46.
    for (const auto& [signature, flags, nameLength, name] :
         {std::tuple{std::string("PK\x03\x04", 4), 6u, 26u, 30u}, {std::string("PK\x01\x02", 4), 8u, 28u, 46u}}) {
      for (std::size_t at = bytes.find(signature); at != std::string::npos; at = bytes.find(signature, at + 4)) {
        if (at + name > bytes.size() || bytes.compare(at + name, u16(at + nameLength), spec.path) != 0 ||
            u16(at + nameLength) != spec.path.size())
          continue;
        bytes[at + flags] = static_cast<char>(bytes[at + flags] | 1);
      }
    }
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

void writeArchive(const fs::path& file, ArchiveFormat format, const std::vector<TestEntry>& entries) {
  const ScopedUtf8Locale utf8;  // so that non-ASCII names survive (see grader/intake/archive.h)
  std::unique_ptr<struct archive, WriterDeleter> writer(archive_write_new());
  struct archive* a = writer.get();
  if (format == ArchiveFormat::Zip) {
    check(archive_write_set_format_zip(a), a, "zip");
    check(archive_write_set_format_option(a, "zip", "hdrcharset", "UTF-8"), a, "hdrcharset");
  } else {
    check(archive_write_set_format_pax_restricted(a), a, "pax");
    if (format == ArchiveFormat::TarGz) check(archive_write_add_filter_gzip(a), a, "gzip");
  }
  check(archive_write_open_filename(a, file.c_str()), a, "open " + file.string());
  const std::string zeros(1 << 20, '\0');
  for (const TestEntry& spec : entries) {
    std::unique_ptr<struct archive_entry, EntryDeleter> entry(archive_entry_new());
    struct archive_entry* e = entry.get();
    archive_entry_set_pathname(e, spec.path.c_str());
    archive_entry_set_mtime(e, 1700000000, 0);
    switch (spec.kind) {
      case TestEntry::Kind::File:
        archive_entry_set_filetype(e, AE_IFREG);
        archive_entry_set_perm(e, 0644);
        archive_entry_set_size(e, static_cast<la_int64_t>(spec.content.size() + spec.zeros));
        break;
      case TestEntry::Kind::Folder:
        archive_entry_set_filetype(e, AE_IFDIR);
        archive_entry_set_perm(e, 0755);
        break;
      case TestEntry::Kind::Symlink:
        archive_entry_set_filetype(e, AE_IFLNK);
        archive_entry_set_perm(e, 0777);
        archive_entry_set_symlink(e, spec.linkTarget.c_str());
        break;
      case TestEntry::Kind::Hardlink:
        archive_entry_set_filetype(e, AE_IFREG);
        archive_entry_set_perm(e, 0644);
        archive_entry_set_hardlink(e, spec.linkTarget.c_str());
        archive_entry_set_size(e, 0);
        break;
      case TestEntry::Kind::Fifo:
        archive_entry_set_filetype(e, AE_IFIFO);
        archive_entry_set_perm(e, 0644);
        break;
      case TestEntry::Kind::CharDevice:
        archive_entry_set_filetype(e, AE_IFCHR);
        archive_entry_set_perm(e, 0644);
        archive_entry_set_rdev(e, makedev(1, 3));
        break;
    }
    check(archive_write_header(a, e), a, "header " + spec.path);
    if (spec.kind != TestEntry::Kind::File) continue;
    if (!spec.content.empty()) archive_write_data(a, spec.content.data(), spec.content.size());
    for (std::uint64_t left = spec.zeros; left > 0;) {
      const std::size_t chunk = left < zeros.size() ? static_cast<std::size_t>(left) : zeros.size();
      archive_write_data(a, zeros.data(), chunk);
      left -= chunk;
    }
  }
  check(archive_write_close(a), a, "close");
  writer.reset();
  if (format == ArchiveFormat::Zip) markEncrypted(file, entries);
}

std::string randomBytes(std::size_t size, std::uint32_t seed) {
  std::string out(size, '\0');
  std::uint32_t state = seed * 2654435761u + 1;
  for (char& c : out) {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    c = static_cast<char>(state & 0xff);
  }
  return out;
}

void writeFile(const fs::path& file, const std::string& content) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << content;
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> listTree(const fs::path& root) {
  std::vector<std::string> paths;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    paths.push_back(it->path().lexically_relative(root).generic_string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

TempFolder::TempFolder(const std::string& purpose) {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("grader-" + purpose + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempFolder::~TempFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace grader::intake::fixtures
