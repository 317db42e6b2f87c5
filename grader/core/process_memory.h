#pragma once
/// Memory figures of the running process, for run manifests and benchmarks.

#include <cstdint>

namespace grader {

/// This process's peak resident memory so far (VmHWM of /proc/self/status), in KiB; 0 when unknown.
std::uint64_t peakResidentKiB();

}  // namespace grader
