#pragma once
/// The validate stage: compile a student's shader with glslang as desktop OpenGL GLSL (the file's own
/// #version, 330 when it has none), turn errors into diagnostics, and reflect its interface.
/// Runs only inside the worker process: student code can hang or crash glslang.

#include <string>
#include <vector>

#include "grader/core/diagnostic.h"
#include "grader/core/shader_interface.h"
#include "grader/core/source_facts.h"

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
  /// Parsed and linked (alone) without errors. A vertex shader must also use gl_Position: glslang accepts a
  /// fragment shader written with `in`/`out` as a vertex shader, so without it that mistake goes unnoticed.
  bool compiled = false;
  /// Errors and warnings, with file/line, each with a hint where we have one. Never empty when !compiled.
  Diagnostics diagnostics;
  /// Filled whenever glslang linked the shader (so also beside the gl_Position error): declared inputs,
  /// uniforms and outputs, live or not, in declaration order, and constant globals.
  ShaderInterface interface;
  /// Filled with the interface: the uses, calls and assignments of the code that runs, with their lines.
  SourceFacts facts;
  /// Filled with the interface: every operation of the code (glsl/fast_gl.h), for the choice of GL settings.
  std::vector<int> operations;
};

/// Never throws. Files without #version are compiled as `#version 330 core`. Uses in functions main() never
/// calls do not make a variable live (as with the GL linker); errors inside them are still reported.
Validation validateShader(const GlslangProcess& glslang, const ShaderSource& source, ShaderStage stage);

/// The glslang release this was built with: "12.0.0".
std::string glslangVersion();

}  // namespace grader::glsl
