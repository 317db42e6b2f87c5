#pragma once
/// The validate stage: compile a student's shader with glslang as desktop OpenGL GLSL (the file's own
/// #version, 330 when it has none), turn errors into diagnostics, and reflect its interface.
/// Runs only inside the worker process: student code can hang or crash glslang.

#include <string>

#include "grader/core/diagnostic.h"
#include "grader/core/shader_interface.h"

namespace grader::glsl {

/// Owns glslang's process-wide initialisation. Create exactly one, in the worker's main, and pass it to
/// validateShader; destroying it finalises glslang.
class GlslangProcess {
 public:
  GlslangProcess();
  ~GlslangProcess();
  GlslangProcess(const GlslangProcess&) = delete;
  GlslangProcess& operator=(const GlslangProcess&) = delete;
};

enum class ShaderStage { Vertex, Fragment };

struct ShaderSource {
  std::string path;  ///< as the student knows it, used in every diagnostic ("shaders/basicLlumShader.vert")
  std::string text;  ///< already through prepareSource()
};

struct Validation {
  bool compiled = false;     ///< parsed and linked (alone) without errors
  Diagnostics diagnostics;   ///< errors and warnings, with file/line, each with a hint where we have one
  ShaderInterface interface; ///< filled when compiled: declared inputs/uniforms/outputs (live or not), constants
};

Validation validateShader(const GlslangProcess& glslang, const ShaderSource& source, ShaderStage stage);

}  // namespace grader::glsl
