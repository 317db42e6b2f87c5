#pragma once
/// The rubric files built into the binary (generated from rubrics/*.toml); use load.h's builtInRubric().

#include <span>

#include "grader/core/embedded.h"

namespace grader::rubric {

/// The embedded rubrics, the default first.
std::span<const EmbeddedFile> embeddedRubrics();

}  // namespace grader::rubric
