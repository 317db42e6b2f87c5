#pragma once
/// The GL backend: the only code that calls OpenGL. Narrow on purpose: build a program, capture per-vertex
/// outputs with transform feedback, render a picture. Call order: create a backend (one GL context), then
/// any number of buildProgram / capture / render / releaseProgram calls on the thread that created it.
/// Runs only in the worker process.

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "grader/core/result.h"

namespace grader::gl {

using UniformValue = std::variant<float, int, glm::vec3, glm::vec4, glm::mat3, glm::mat4>;

struct NamedUniform {
  std::string name;
  UniformValue value;
};

/// One vertex attribute for every vertex of a draw: data.size() == components * vertexCount.
struct VertexAttribute {
  std::string name;
  int components = 3;  ///< 1..4
  std::vector<float> data;
};

/// One object drawn with one program. Attributes and uniforms the program does not have (inactive or
/// undeclared) are skipped silently; a uniform whose type does not match the value is an error. A uniform the
/// batch does not set keeps the value an earlier call gave it in the same program (GL program state).
struct DrawBatch {
  int vertexCount = 0;
  std::vector<VertexAttribute> attributes;
  std::vector<NamedUniform> uniforms;
  std::vector<std::uint32_t> triangles;  ///< index triples, used by render() only
};

struct ProgramSource {
  std::string vertex;
  std::string fragment;
  /// Varyings captured by capture(), in this order, e.g. {"fcolor", "gl_Position"}. May be empty.
  std::vector<std::string> capturedVaryings;
};

using ProgramId = std::uint32_t;

/// The outcome of compiling and linking: a program, or the GL's own logs saying why not.
struct ProgramBuild {
  std::optional<ProgramId> program;
  std::string vertexLog;    ///< GL info log of the vertex shader (may hold warnings on success)
  std::string fragmentLog;
  std::string linkLog;
};

struct CapturedVarying {
  std::string name;
  int components = 0;         ///< floats per vertex (vec3: 3, vec4: 4)
  std::vector<float> values;  ///< components * vertexCount
};

/// Transform-feedback capture of one draw: every vertex once, in vertex order.
struct Capture {
  int vertexCount = 0;
  std::vector<CapturedVarying> varyings;  ///< in ProgramSource::capturedVaryings order
};

/// An RGBA picture, rows top to bottom, each channel in [0,1].
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  ///< 4 * width * height
};

struct RenderTarget {
  int width = 256;
  int height = 256;
  glm::vec4 clearColour{0.0f, 0.0f, 0.0f, 1.0f};
  /// An RGBA32F target: the colours as the fragment shader wrote them (not clamped, NaN and inf kept), for
  /// grading; else RGBA8, as a screen shows them, for pictures.
  bool floatColour = false;
};

class GlBackend {
 public:
  virtual ~GlBackend() = default;

  /// "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string description() const = 0;

  /// Compiles and links a vertex + fragment shader pair, with the varyings to capture.
  virtual ProgramBuild buildProgram(const ProgramSource& source) = 0;

  /// Draws batch as GL_POINTS with the rasterizer discarded and captures the program's captured varyings.
  virtual Result<Capture> capture(ProgramId program, const DrawBatch& batch) = 0;

  /// Draws every batch as triangles with depth testing into an offscreen target (RGBA8, or RGBA32F when
  /// target.floatColour) and reads it back.
  virtual Result<Image> render(ProgramId program, std::span<const DrawBatch> batches,
                               const RenderTarget& target) = 0;

  virtual void releaseProgram(ProgramId program) = 0;
};

struct BackendOptions {
  int maxImageSize = 2048;  ///< largest width/height render() accepts
};

/// The OSMesa (llvmpipe) backend: a core-profile 3.3+ context with no window.
Result<std::unique_ptr<GlBackend>> createOsMesaBackend(const BackendOptions& options = {});

}  // namespace grader::gl
