#pragma once
/// Memory figures of the running process, for run manifests and benchmarks.

#include <cstdint>

namespace grader {

/// This process's peak resident memory so far (VmHWM of /proc/self/status), in KiB; 0 when unknown.
std::uint64_t peakResidentKiB();

/// Makes the allocator keep the large blocks a process frees for its next allocations instead of handing them
/// back to the kernel. Grading allocates and frees buffers of megabytes per student and per scenario (captured
/// outputs, pictures, reports); with glibc's defaults each one is a fresh mapping that the kernel zeroes page by
/// page, which took a third of a class run's time (measured with perf on `grade`: page faults under the
/// pictures' and the outputs' buffers). Blocks up to 32 MiB come from the heap, and the heap's top is trimmed
/// only past 256 MiB free. Called once, first thing in main(), by the grader and by the worker.
void keepFreedMemoryForReuse();

/// Makes every thread of the process allocate from the main heap. Each further glibc arena reserves 64 MiB of
/// address space (and 128 MiB while it is made), which counts against a worker's RLIMIT_AS for its whole life;
/// the worker's only other thread is its short warm-up. Called first thing in the worker's main().
void allocateFromOneArena();

}  // namespace grader
