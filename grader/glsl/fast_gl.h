#pragma once
/// Which shaders may run under the fast GL settings (GALLIVM_PERF=nopt: llvmpipe without LLVM's optimisation
/// passes, its code generator at -O0): most of a shader's cost is LLVM optimising it, and at the size of the
/// lab's shaders that buys nothing. The outputs are the same only as far as it was proven:
/// tests/sandbox/fast_gl_identity_test.cpp runs every sample and stress shader of every rubric under both
/// settings and finds every output bit-identical. A shader that uses an operation none of them uses is run
/// under Mesa's defaults instead (sandbox::WorkerProcess), so that no grade rests on an unproven setting.

#include <span>
#include <vector>

namespace grader::glsl {

/// readOperations' kinds for control flow without a glslang operator (negative: glslang's are not).
inline constexpr int kSelectionOperation = -1;  ///< if / else, ?:
inline constexpr int kLoopOperation = -2;       ///< for, while, do
inline constexpr int kSwitchOperation = -3;

/// The operations the identity test proved (glslang's operator numbers and the kinds above), sorted.
std::span<const int> fastGlProvenOperations();

/// Whether every one of `operations` (Validation::operations) is proven; the others into `unproven`.
bool provenUnderFastGl(const std::vector<int>& operations, std::vector<int>* unproven = nullptr);

}  // namespace grader::glsl
