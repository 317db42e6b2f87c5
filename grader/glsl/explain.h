#pragma once
/// Compile errors in the student's terms: a hint for the messages students of the lab meet most.

#include <string>

#include "grader/core/diagnostic.h"

namespace grader::glsl {

/// A one-sentence hint for a compiler message, or "" when we have nothing better than the message.
/// Examples: multiplying a vec3 by a mat4 ("use vec4(v, 1.0)"), assigning a vec4 to a vec3 (".xyz"),
/// an undeclared identifier ("check the spelling, or declare it as a uniform/in"), a missing ';'.
std::string hintFor(const Diagnostic& diagnostic);

}  // namespace grader::glsl
