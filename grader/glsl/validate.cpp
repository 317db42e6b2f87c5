#include "grader/glsl/validate.h"

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/build_info.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <memory>
#include <optional>
#include <string>

#include "grader/glsl/ast_facts.h"
#include "grader/glsl/ast_interface.h"
#include "grader/glsl/explain.h"
#include "grader/glsl/info_log.h"

namespace grader::glsl {
namespace {

/// Desktop OpenGL GLSL, as the lab's `#version 330 core`, for files without a #version line.
constexpr int kDefaultGlslVersion = 330;

/// No EShMsgKeepUncalled: with it, reflection counts a uniform used only in an uncalled function as live,
/// which is not what the GL linker does (measured on glslang 12). Errors inside uncalled functions are still
/// reported: they come from the parse, before uncalled functions are dropped.
constexpr auto kMessages = static_cast<EShMessages>(EShMsgDefault | EShMsgCascadingErrors);

/// Reflection of inputs and outputs as well as uniforms, for a stage linked alone.
constexpr int kReflectionOptions = EShReflectionIntermediateIO;

EShLanguage glslangStage(ShaderStage stage) {
  return stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;
}

void append(Diagnostics& to, Diagnostics more) {
  for (Diagnostic& diagnostic : more) to.push_back(std::move(diagnostic));
}

/// glslang accepts a fragment shader that only uses `in`/`out` as a vertex shader without a word; a vertex
/// shader that never touches gl_Position is what that mistake looks like, and a blank picture for the lab.
std::optional<Diagnostic> checkVertexShaderSetsPosition(const glslang::TIntermediate& ast,
                                                        const std::string& path) {
  const GlPositionUse use = findGlPositionUse(ast);
  if (use.used) return std::nullopt;
  return Diagnostic{
      Severity::Error,
      {path, use.mainLine, 0},
      path + " never sets gl_Position: a vertex shader must write it in main()",
      "if this is the fragment shader, hand it in as the .frag file; otherwise set gl_Position, "
      "e.g. gl_Position = proj * view * TG * vec4(vertex, 1.0);"};
}

}  // namespace

GlslangProcess::GlslangProcess() {
  glslang::InitializeProcess();
}

GlslangProcess::~GlslangProcess() {
  glslang::FinalizeProcess();
}

Validation validateShader(const GlslangProcess& /*glslang: proof of initialisation*/,
                          const ShaderSource& source, ShaderStage stage) {
  Validation validation;
  const EShLanguage language = glslangStage(stage);

  // Declared before the program: the program must be destroyed first (it refers to the shader's AST).
  auto shader = std::make_unique<glslang::TShader>(language);
  const char* text = source.text.c_str();
  const int length = static_cast<int>(source.text.size());
  const char* name = source.path.c_str();
  shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
  // Not setEnvInput/setEnvClient: EShClientOpenGL would apply GL-SPIR-V rules and reject plain uniforms.
  const bool parsed =
      shader->parse(GetDefaultResources(), kDefaultGlslVersion, ECoreProfile,
                    /*forceDefaultVersionAndProfile=*/false, /*forwardCompatible=*/false, kMessages);
  append(validation.diagnostics, parseGlslangLog(shader->getInfoLog(), source.path));

  bool linked = false;
  if (parsed) {
    // After a failed parse, linking only adds a misleading "Missing entry point": do not link then.
    auto program = std::make_unique<glslang::TProgram>();
    program->addShader(shader.get());
    linked = program->link(kMessages);
    append(validation.diagnostics, parseGlslangLog(program->getInfoLog(), source.path));
    if (linked && program->buildReflection(kReflectionOptions)) {
      const glslang::TIntermediate& ast = *shader->getIntermediate();
      validation.interface = readShaderInterface(ast, *program, source.text);
      validation.facts = readSourceFacts(ast);
      validation.operations = readOperations(ast);
      if (stage == ShaderStage::Vertex) {
        if (std::optional<Diagnostic> missing = checkVertexShaderSetsPosition(ast, source.path)) {
          validation.diagnostics.push_back(std::move(*missing));
        }
      }
    }
    program.reset();
  }

  if ((!parsed || !linked) && !hasErrors(validation.diagnostics)) {
    validation.diagnostics.push_back(
        Diagnostic{Severity::Error,
                   {source.path, 0, 0},
                   "glslang could not compile " + source.path + " and gave no reason",
                   ""});
  }
  for (Diagnostic& diagnostic : validation.diagnostics) {
    if (diagnostic.hint.empty()) diagnostic.hint = hintFor(diagnostic);
  }
  validation.compiled = parsed && linked && !hasErrors(validation.diagnostics);
  return validation;
}

std::string glslangVersion() {
  return std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH);
}

}  // namespace grader::glsl
