#include "grader/intake/submission_hash.h"

#include <xxhash.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <memory>
#include <system_error>
#include <vector>

namespace grader::intake {
namespace {

namespace fs = std::filesystem;

struct StateDeleter {
  void operator()(XXH3_state_t* state) const { XXH3_freeState(state); }
};
using HashState = std::unique_ptr<XXH3_state_t, StateDeleter>;

std::string hex(XXH128_hash_t hash) {
  XXH128_canonical_t canonical;
  XXH128_canonicalFromHash(&canonical, hash);
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(32);
  for (unsigned char byte : canonical.digest) {
    out += kDigits[byte >> 4];
    out += kDigits[byte & 0xf];
  }
  return out;
}

void updateWithLength(XXH3_state_t* state, std::uint64_t length) {
  std::array<unsigned char, 8> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(length >> (8 * i));
  XXH3_128bits_update(state, bytes.data(), bytes.size());
}

}  // namespace

std::string hashBytes(std::string_view bytes) {
  return hex(XXH3_128bits(bytes.data(), bytes.size()));
}

std::string hashSubmissionFolder(const fs::path& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code statusError;
    if (fs::is_regular_file(it->symlink_status(statusError)) && !statusError) {
      files.push_back(it->path().lexically_relative(folder).generic_string());
    }
  }
  std::sort(files.begin(), files.end());

  HashState state(XXH3_createState());
  XXH3_128bits_reset(state.get());
  std::vector<char> buffer(1 << 16);
  // Each file: its path, a NUL, then its length and bytes (or an all-ones length when unreadable), so no
  // two different folders feed the same byte stream.
  for (const std::string& file : files) {
    XXH3_128bits_update(state.get(), file.data(), file.size() + 1);  // with the terminating NUL
    std::ifstream in(folder / file, std::ios::binary);
    std::error_code sizeError;
    const std::uintmax_t size = fs::file_size(folder / file, sizeError);
    if (!in || sizeError) {
      updateWithLength(state.get(), ~std::uint64_t{0});
      continue;
    }
    updateWithLength(state.get(), size);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      XXH3_128bits_update(state.get(), buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
  }
  return hex(XXH3_128bits_digest(state.get()));
}

}  // namespace grader::intake
