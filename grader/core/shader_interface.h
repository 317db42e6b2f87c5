#pragma once
/// What a shader declares: its inputs, uniforms and outputs, and the global variables it initialises
/// with constants. Produced by the validate stage (glsl/), read by bind/.

#include <string>
#include <vector>

#include "grader/core/glsl_type.h"

namespace grader {

struct InterfaceVariable {
  std::string name;
  GlslType type = GlslType::Other;
  std::string typeName;  ///< as glslang spells it, for messages ("vec3", "float[4]", "sampler2D")
  int line = 0;          ///< declaration line in the student's file (1-based; 0 unknown)
  bool live = true;      ///< false when declared but never used (the linker drops it)
  /// The file it is declared in when not the graded (vertex) shader: on the fragment path, the fragment shader's
  /// (bind::pairInterface). Empty: the vertex shader.
  std::string file;
};

/// A global (non-uniform, non-input) variable whose initialiser is a compile-time constant, or a
/// `const` global: `vec3 llumAmbient = vec3(0.2);`. value holds componentCount(type) numbers.
struct ConstantGlobal {
  std::string name;
  GlslType type = GlslType::Other;
  std::vector<double> value;
  int line = 0;
  bool isConst = false;  ///< declared with the `const` qualifier
  std::string file;      ///< as InterfaceVariable::file
};

/// A constant the code that runs holds, after glslang's folding: a literal (`vec3(0.2)`), a `#define`, a
/// `const`, a constant expression, or what a local or a global is set to (`float amb = 0.2;`). Only float,
/// vec3 and vec4 values: the types a light value can have. Where the harness finds no uniform for a light
/// role, these are what the shader may hold instead.
struct CodeConstant {
  GlslType type = GlslType::Other;  ///< Float, Vec3 or Vec4
  std::vector<double> value;        ///< componentCount(type) numbers
  int line = 0;                     ///< the first line that holds it
  std::string file;                 ///< as InterfaceVariable::file
};

struct ShaderInterface {
  std::vector<InterfaceVariable> inputs;    ///< vertex attributes (`in`)
  /// Default-block uniforms; a uniform struct is listed member by member ("light.position"), as the GL
  /// names them for glGetUniformLocation.
  std::vector<InterfaceVariable> uniforms;
  std::vector<InterfaceVariable> outputs;   ///< user outputs (`out`), built-ins excluded
  std::vector<ConstantGlobal> constants;
  std::vector<CodeConstant> codeConstants;  ///< distinct values, in the order the code first holds them
};

}  // namespace grader
