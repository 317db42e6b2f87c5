#pragma once
/// Private to glsl/: reading SourceFacts from a linked shader's AST.

#include <glslang/MachineIndependent/localintermediate.h>

#include "grader/core/source_facts.h"

namespace grader::glsl {

/// Every use, call and assignment in the functions of `ast`, in tree order.
SourceFacts readSourceFacts(const glslang::TIntermediate& ast);

}  // namespace grader::glsl
