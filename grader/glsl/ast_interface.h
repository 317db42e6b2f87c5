#pragma once
/// Private to glsl/: what a linked shader's glslang AST says about its interface.
///
/// Measured on glslang 12 (tests/glsl/validate_test.cpp keeps these true):
/// - The root of the AST is a sequence whose LAST child is the EOpLinkerObjects aggregate. It holds one
///   symbol per global the shader declares, used or not, in declaration order: `in`, `uniform`, `out`,
///   plain globals, `const` globals, and the built-ins (the gl_PerVertex block "anon@0", gl_VertexID,
///   gl_InstanceID). All its symbols have line 0, so declaration lines come from declaration_lines.h.
/// - A `const` global is folded away from the code, but its linker-objects symbol keeps the folded value in
///   getConstArray() (`const vec3 colFocus = vec3(0.8)` -> {0.8, 0.8, 0.8}), even when unused. No second
///   parse with a probe line is needed.
/// - A plain global with an initialiser (`vec3 llumAmbient = vec3(0.2);`) is a global (EvqGlobal) symbol
///   whose value is an EOpAssign in an EOpSequence child of the root, before the functions; constant
///   initialisers arrive folded into one TIntermConstantUnion, used or not. Matrices are column-major.
/// - Reflection (TProgram::buildReflection) lists only LIVE uniforms, inputs and outputs (an `out` never
///   written is missing). With EShMsgKeepUncalled it counts uses inside uncalled functions as live, so the
///   shader is compiled without it, as a GL linker would see it.

#include <string_view>

#include "grader/core/shader_interface.h"

namespace glslang {
class TIntermediate;
class TProgram;
}  // namespace glslang

namespace grader::glsl {

/// Inputs, default-block uniforms, user outputs (built-ins left out) and constant globals of a shader that
/// glslang parsed and `program` linked alone (with its reflection built). `sourceText` is the text that was
/// parsed, for declaration lines. Must be called while `program` is alive: glslang allocates from its pool.
ShaderInterface readShaderInterface(const glslang::TIntermediate& ast, const glslang::TProgram& program,
                                    std::string_view sourceText);

struct GlPositionUse {
  bool used =
      false;  ///< the code that remains after linking (main and what it calls) reads or writes gl_Position
  int mainLine = 0;  ///< line of `void main()`, 0 if there is none
};

GlPositionUse findGlPositionUse(const glslang::TIntermediate& ast);

}  // namespace grader::glsl
