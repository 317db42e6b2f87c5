#pragma once
/// catalogue.toml (the hand-written faults) and generated.toml (the error model's operators), built into the binary (grader/diagnose/CMakeLists.txt); read it through Catalogue.

#include <span>

#include "grader/core/embedded.h"

namespace grader::diagnose {

std::span<const EmbeddedFile> embeddedCatalogue();

}  // namespace grader::diagnose
