#pragma once
/// The harness sources built into the grader (generated from grader/program/harness/).

#include <span>

#include "grader/core/embedded.h"

namespace grader::program {

/// "harness_main.cpp": the main the student's program is built with.
std::span<const EmbeddedFile> harnessFiles();

}  // namespace grader::program
