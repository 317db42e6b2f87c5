#include "grader/core/process_memory.h"

#include <malloc.h>

#include <fstream>
#include <string>

namespace grader {

std::uint64_t peakResidentKiB() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      std::uint64_t kib = 0;
      status >> kib;
      return kib;
    }
    status.ignore(4096, '\n');
  }
  return 0;
}

void keepFreedMemoryForReuse() {
  // Setting either turns glibc's adaptive thresholds off; both are needed: a fixed mapping threshold alone
  // leaves the trim threshold at its 128 KiB default, which gives the freed blocks back all the same.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

void allocateFromOneArena() { ::mallopt(M_ARENA_MAX, 1); }

}  // namespace grader
