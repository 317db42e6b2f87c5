#pragma once
/// catalogue.toml, built into the binary (grader/diagnose/CMakeLists.txt); read it through Catalogue.

#include <span>

#include "grader/core/embedded.h"

namespace grader::diagnose {

std::span<const EmbeddedFile> embeddedCatalogue();

}  // namespace grader::diagnose
