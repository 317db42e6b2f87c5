#pragma once
/// Private to glsl/: reading SourceFacts from a linked shader's AST.

#include <glslang/MachineIndependent/localintermediate.h>

#include <vector>

#include "grader/core/source_facts.h"

namespace grader::glsl {

/// Every use, call and assignment in the functions of `ast`, in tree order.
SourceFacts readSourceFacts(const glslang::TIntermediate& ast);

/// Every operation in the code of `ast` (every function, called or not), sorted and without repeats: glslang's
/// operator numbers, and the kinds of glsl/fast_gl.h for loops, selections and switches.
std::vector<int> readOperations(const glslang::TIntermediate& ast);

}  // namespace grader::glsl
