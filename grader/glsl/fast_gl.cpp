#include "grader/glsl/fast_gl.h"

#include <glslang/Include/intermediate.h>

#include <algorithm>
#include <array>

namespace grader::glsl {
namespace {

using namespace glslang;

/// Every operation the shaders of the identity test use (tests/sandbox/fast_gl_identity_test.cpp checks that
/// each one is used by a shader whose outputs it found bit-identical). Add one only with a shader that uses it
/// in tests/binding-stress or a sample.
constexpr auto kProven = std::to_array<int>({
    kSelectionOperation, kLoopOperation,
    // structure
    EOpSequence, EOpFunctionCall, EOpFunction, EOpParameters, EOpReturn,
    // arithmetic, comparisons, logic
    EOpNegative, EOpLogicalNot, EOpPreIncrement, EOpAdd, EOpSub, EOpMul, EOpDiv, EOpEqual, EOpNotEqual, EOpLessThan,
    EOpGreaterThan, EOpLessThanEqual, EOpGreaterThanEqual, EOpLogicalOr, EOpLogicalAnd,
    // vectors and matrices
    EOpVectorTimesScalar, EOpVectorTimesMatrix, EOpMatrixTimesVector, EOpMatrixTimesMatrix, EOpIndexDirect,
    EOpIndexIndirect, EOpIndexDirectStruct, EOpVectorSwizzle, EOpConstructVec3, EOpConstructVec4, EOpConstructMat3x3,
    EOpConstructStruct, EOpAssign, EOpAddAssign, EOpSubAssign, EOpDivAssign, EOpVectorTimesScalarAssign,
    EOpMatrixTimesMatrixAssign,
    // built-in functions
    EOpPow, EOpSqrt, EOpInverseSqrt, EOpAbs, EOpMin, EOpMax, EOpClamp, EOpStep, EOpLength, EOpDot, EOpNormalize,
    EOpReflect, EOpMatrixInverse, EOpTranspose,
});

constexpr auto sortedProven() {
  auto sorted = kProven;
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}
constexpr auto kSortedProven = sortedProven();

}  // namespace

std::span<const int> fastGlProvenOperations() { return kSortedProven; }

bool provenUnderFastGl(const std::vector<int>& operations, std::vector<int>* unproven) {
  bool proven = true;
  for (const int op : operations) {
    if (std::binary_search(kSortedProven.begin(), kSortedProven.end(), op)) continue;
    proven = false;
    if (unproven != nullptr) unproven->push_back(op);
  }
  return proven;
}

}  // namespace grader::glsl
