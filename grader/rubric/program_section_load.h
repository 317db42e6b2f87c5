#pragma once
/// Reading the rubric's [program] section (program_section.h): called once by parseRubric (load.cpp).

#include <optional>
#include <string>
#include <toml++/toml.h>

#include "grader/core/diagnostic.h"
#include "grader/rubric/program_section.h"

namespace grader::rubric {

/// Reads root's [program] table, when there is one, into `program`. Problems are diagnostics with the
/// rubric's file:line and the key; the skeleton is resolved against the folder of `origin` (a path).
Diagnostics readProgramSection(const toml::table& root, const std::string& origin, std::optional<ProgramSpec>& program);

}  // namespace grader::rubric
