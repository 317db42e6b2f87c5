#pragma once
/// The harness sources built into the grader (generated from grader/program/harness/).

#include <span>

#include "grader/core/embedded.h"

namespace grader::program {

/// "grader_harness.cpp": the harness compiled into the student's program (grader/program/harness/harness.cpp).
std::span<const EmbeddedFile> harnessFiles();

}  // namespace grader::program
