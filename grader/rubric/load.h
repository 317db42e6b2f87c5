#pragma once
/// Reading a rubric from TOML. Every problem is a diagnostic with the rubric's file:line and the key's
/// name: unknown keys, wrong types, impossible values, points that do not add up to the total.

#include <string>
#include <string_view>

#include "grader/core/result.h"
#include "grader/rubric/rubric.h"

namespace grader::rubric {

/// Parses rubric text; `origin` names it in diagnostics (a path, or "built-in:lab-3.1-phong").
Result<Rubric> parseRubric(std::string_view text, const std::string& origin);

/// Reads and parses a rubric file.
Result<Rubric> loadRubricFile(const std::string& path);

/// The rubrics built into the binary (copies of rubrics/*.toml made at build time).
/// "lab-3.1-phong" is the default; "lab-3.1-lambert" the Lambert-only exercise.
inline constexpr std::string_view kDefaultRubricId = "lab-3.1-phong";
Result<Rubric> builtInRubric(std::string_view id);
/// Ids of the built-in rubrics, default first.
std::vector<std::string> builtInRubricIds();

}  // namespace grader::rubric
