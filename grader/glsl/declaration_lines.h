#pragma once
/// Private to glsl/: where each global variable of a GLSL source is declared.
///
/// glslang's AST does not keep declaration places: the symbols of the linker-objects node (the one list of
/// every global, used or not) all have line 0, and an unused uniform appears nowhere else. So the lines come
/// from a light scan of the text instead of the AST.

#include <map>
#include <string>
#include <string_view>

namespace grader::glsl {

/// Line (1-based) of the first place each identifier appears as a declarator at global scope: outside
/// function bodies, struct and block bodies, parentheses, brackets and initialisers; comments and
/// preprocessor lines are skipped. For `uniform mat4 proj, view;` both names map to their own lines. Type
/// names and qualifiers also appear (they are identifiers there too); look up variable names only.
/// Macros are not expanded: a name declared through a macro is missing.
std::map<std::string, int, std::less<>> findGlobalDeclarationLines(std::string_view text);

}  // namespace grader::glsl
