#pragma once
/// Facts about a shader's code, read from glslang's AST with their source lines: which variables are read
/// where, which functions are called where, which variables are assigned where. The diagnose stage uses
/// them to point at the line behind a diagnosed fault. Only code that runs (main and what it calls) counts.

#include <string>
#include <vector>

namespace grader {

struct SourceFact {
  enum class Kind {
    Use,     ///< a variable read (or written) at `line`
    Call,    ///< a call: a built-in ("normalize", "inverse", "transpose", "reflect", "pow", "dot", "max", "abs")
             ///< or one of the shader's functions ("Phong"); "return-zero" marks `return vec3(0.0);`,
             ///< "negate" a unary minus, "vector-times-matrix" a `v * M` product
    Assign,  ///< an assignment or initialisation of `name` ("L", "gl_Position", "fcolor")
  };
  Kind kind = Kind::Use;
  std::string name;
  int line = 0;
  std::string function;  ///< the enclosing function ("main", "Phong"); "" at global scope
};

using SourceFacts = std::vector<SourceFact>;

}  // namespace grader
