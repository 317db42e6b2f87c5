#pragma once
/// The one parser of compiler logs into diagnostics: glslang's info log and Mesa's GL info log.

#include <string>
#include <string_view>

#include "grader/core/diagnostic.h"

namespace grader::glsl {

/// glslang: lines like "ERROR: student.vert:10: 'x' : undeclared identifier" or "WARNING: 0:3: ...".
/// Every diagnostic's file is `file` (glslang's own file name or string number is replaced). Lines that
/// are not diagnostics ("1 compilation errors.  No code generated.") are dropped. Column stays 0.
/// Messages keep glslang's words with runs of blanks made one and its empty-token prefix "'' : " dropped
/// ("syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON"); a line without a prefix continues
/// the message before it. The hint is left empty (see explain.h).
Diagnostics parseGlslangLog(std::string_view log, const std::string& file);

/// Mesa: lines like "0:10(2): error: `x' undeclared" (line 10, column 2) or "error: linking failed";
/// "preprocessor error:" counts as an error. Overload candidates Mesa lists on indented lines after "no
/// matching function" join that message ("...; candidates are: vec3 Lambert(vec3, vec3), ...").
Diagnostics parseMesaLog(std::string_view log, const std::string& file);

}  // namespace grader::glsl
