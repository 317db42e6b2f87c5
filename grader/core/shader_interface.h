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
};

/// A global (non-uniform, non-input) variable whose initialiser is a compile-time constant, or a
/// `const` global: `vec3 llumAmbient = vec3(0.2);`. value holds componentCount(type) numbers.
struct ConstantGlobal {
  std::string name;
  GlslType type = GlslType::Other;
  std::vector<double> value;
  int line = 0;
  bool isConst = false;  ///< declared with the `const` qualifier
};

struct ShaderInterface {
  std::vector<InterfaceVariable> inputs;    ///< vertex attributes (`in`)
  std::vector<InterfaceVariable> uniforms;  ///< default-block uniforms
  std::vector<InterfaceVariable> outputs;   ///< user outputs (`out`), built-ins excluded
  std::vector<ConstantGlobal> constants;
};

}  // namespace grader
