// Replays fuzz inputs without libFuzzer: calls the target's LLVMFuzzerTestOneInput on every file below the
// folders (or on the files) named on the command line, in path order. Files whose name begins with '.'
// (.gitkeep) are skipped. Exits 0 when every input ran; 2 when a folder is missing or there was no input
// at all. A crash, a failed check (abort) or an escaping exception ends the process, and fails the test.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool hidden(const fs::path& file) {
  return file.filename().string().starts_with(".");
}

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path given(argv[i]);
    std::error_code ec;
    if (fs::is_regular_file(given, ec)) {
      inputs.push_back(given);
      continue;
    }
    if (!fs::is_directory(given, ec)) {
      std::fprintf(stderr, "replay: no such file or folder: %s\n", given.c_str());
      return 2;
    }
    for (auto it = fs::recursive_directory_iterator(given, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it->is_regular_file(ec) && !hidden(it->path())) inputs.push_back(it->path());
    }
    if (ec) {
      std::fprintf(stderr, "replay: cannot read %s: %s\n", given.c_str(), ec.message().c_str());
      return 2;
    }
  }
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no inputs (usage: %s FOLDER_OR_FILE...)\n", argc > 0 ? argv[0] : "replay");
    return 2;
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path& input : inputs) {
    const std::string bytes = readFile(input);
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", input.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs\n", inputs.size());
  return 0;
}
