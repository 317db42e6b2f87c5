#include "grader/gl/backend.h"

// The only file that sees GL. glcorearb.h declares the core-profile API (GL_GLEXT_PROTOTYPES comes from
// CMake: libOSMesa exports every entry point, no loader needed); osmesa.h the context functions.
#include <GL/glcorearb.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace grader::gl {
namespace {

/// Side of the OSMesa colour buffer the context is made current on. Nothing is drawn into it: render()
/// uses its own RGBA8 framebuffer object, so the buffer only has to exist.
constexpr int kOsMesaBufferSide = 16;

constexpr std::string_view kContextFailure = "could not create an OSMesa 3.3 core context: ";

struct OsMesaContextDeleter {
  void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
};
using OsMesaContextHandle = std::unique_ptr<osmesa_context, OsMesaContextDeleter>;

std::string hex(unsigned value) {
  char digits[16] = {};
  const auto end = std::to_chars(std::begin(digits), std::end(digits), value, 16).ptr;
  std::string text(std::begin(digits), end);
  return "0x" + std::string(text.size() < 4 ? 4 - text.size() : 0, '0') + text;
}

// ---- GL types ---------------------------------------------------------------------------------------

struct GlTypeInfo {
  GLenum type;
  const char* glslName;
  int floatComponents;  ///< floats per element for float-based types; 0 for int, bool, sampler, ...
};

constexpr GlTypeInfo kGlTypes[] = {
    {GL_FLOAT, "float", 1},
    {GL_FLOAT_VEC2, "vec2", 2},
    {GL_FLOAT_VEC3, "vec3", 3},
    {GL_FLOAT_VEC4, "vec4", 4},
    {GL_FLOAT_MAT2, "mat2", 4},
    {GL_FLOAT_MAT3, "mat3", 9},
    {GL_FLOAT_MAT4, "mat4", 16},
    {GL_FLOAT_MAT2x3, "mat2x3", 6},
    {GL_FLOAT_MAT2x4, "mat2x4", 8},
    {GL_FLOAT_MAT3x2, "mat3x2", 6},
    {GL_FLOAT_MAT3x4, "mat3x4", 12},
    {GL_FLOAT_MAT4x2, "mat4x2", 8},
    {GL_FLOAT_MAT4x3, "mat4x3", 12},
    {GL_INT, "int", 0},
    {GL_INT_VEC2, "ivec2", 0},
    {GL_INT_VEC3, "ivec3", 0},
    {GL_INT_VEC4, "ivec4", 0},
    {GL_UNSIGNED_INT, "uint", 0},
    {GL_UNSIGNED_INT_VEC2, "uvec2", 0},
    {GL_UNSIGNED_INT_VEC3, "uvec3", 0},
    {GL_UNSIGNED_INT_VEC4, "uvec4", 0},
    {GL_BOOL, "bool", 0},
    {GL_BOOL_VEC2, "bvec2", 0},
    {GL_BOOL_VEC3, "bvec3", 0},
    {GL_BOOL_VEC4, "bvec4", 0},
    {GL_DOUBLE, "double", 0},
    {GL_SAMPLER_1D, "sampler1D", 0},
    {GL_SAMPLER_2D, "sampler2D", 0},
    {GL_SAMPLER_3D, "sampler3D", 0},
    {GL_SAMPLER_CUBE, "samplerCube", 0},
    {GL_SAMPLER_2D_SHADOW, "sampler2DShadow", 0},
};

const GlTypeInfo* findGlType(GLenum type) {
  const auto* found = std::find_if(std::begin(kGlTypes), std::end(kGlTypes),
                                   [type](const GlTypeInfo& info) { return info.type == type; });
  return found == std::end(kGlTypes) ? nullptr : found;
}

std::string glslTypeName(GLenum type) {
  const GlTypeInfo* info = findGlType(type);
  return info ? info->glslName : "GL type " + hex(type);
}

std::string glErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error " + hex(error);
  }
}

/// Forgets errors left over from earlier calls so that a check after a draw blames only that draw.
void discardPendingGlErrors() {
  for (int guard = 0; guard < 16 && glGetError() != GL_NO_ERROR; ++guard) {
  }
}

// ---- uniforms ---------------------------------------------------------------------------------------

/// For each UniformValue alternative: its GLSL name, the shader types it may set, and how to set it.
template <class T>
struct UniformKind;

template <>
struct UniformKind<float> {
  static constexpr const char* kName = "float";
  static bool accepts(GLenum type) { return type == GL_FLOAT || type == GL_BOOL; }
  static void set(GLint location, float value) { glUniform1f(location, value); }
};
template <>
struct UniformKind<int> {
  static constexpr const char* kName = "int";
  static bool accepts(GLenum type) { return type == GL_INT || type == GL_BOOL; }
  static void set(GLint location, int value) { glUniform1i(location, value); }
};
template <>
struct UniformKind<glm::vec3> {
  static constexpr const char* kName = "vec3";
  static bool accepts(GLenum type) { return type == GL_FLOAT_VEC3; }
  static void set(GLint location, const glm::vec3& value) {
    glUniform3fv(location, 1, glm::value_ptr(value));
  }
};
template <>
struct UniformKind<glm::vec4> {
  static constexpr const char* kName = "vec4";
  static bool accepts(GLenum type) { return type == GL_FLOAT_VEC4; }
  static void set(GLint location, const glm::vec4& value) {
    glUniform4fv(location, 1, glm::value_ptr(value));
  }
};
template <>
struct UniformKind<glm::mat3> {
  static constexpr const char* kName = "mat3";
  static bool accepts(GLenum type) { return type == GL_FLOAT_MAT3; }
  static void set(GLint location, const glm::mat3& value) {
    glUniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(value));  // glm is column-major, as GL
  }
};
template <>
struct UniformKind<glm::mat4> {
  static constexpr const char* kName = "mat4";
  static bool accepts(GLenum type) { return type == GL_FLOAT_MAT4; }
  static void set(GLint location, const glm::mat4& value) {
    glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(value));
  }
};

std::string withArticle(std::string_view noun) {
  const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + std::string(noun);
}

// ---- programs ---------------------------------------------------------------------------------------

struct ActiveUniform {
  GLint location = -1;
  GLenum type = 0;
};

struct CapturedLayout {
  std::string name;
  GLenum type = 0;
  int components = 0;  ///< floats per vertex; 0 when the type is not float-based (cannot be captured)
};

/// What capture() and render() need to know about a linked program, read once after linking.
struct ProgramInterface {
  /// Active default-block uniforms by name; an array is listed under its bare name ("lights", not
  /// "lights[0]") and sets its first element (asked for by either name).
  std::unordered_map<std::string, ActiveUniform> uniforms;
  std::vector<CapturedLayout> captured;  ///< transform-feedback varyings in capture order
  int capturedFloatsPerVertex = 0;
};

ProgramInterface reflectProgram(GLuint program) {
  ProgramInterface interface;
  GLint count = 0;
  GLint maxLength = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::vector<GLchar> name(static_cast<std::size_t>(std::max(maxLength, 1)));
  for (GLint index = 0; index < count; ++index) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, static_cast<GLuint>(index), static_cast<GLsizei>(name.size()), &length, &size,
                       &type, name.data());
    std::string uniformName(name.data(), static_cast<std::size_t>(length));
    const GLint location = glGetUniformLocation(program, uniformName.c_str());
    if (location < 0) continue;  // in a uniform block: the harness only drives plain uniforms
    if (uniformName.ends_with("[0]")) uniformName.resize(uniformName.size() - 3);
    interface.uniforms[uniformName] = ActiveUniform{location, type};
  }

  glGetProgramiv(program, GL_TRANSFORM_FEEDBACK_VARYINGS, &count);
  glGetProgramiv(program, GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH, &maxLength);
  name.assign(static_cast<std::size_t>(std::max(maxLength, 1)), '\0');
  for (GLint index = 0; index < count; ++index) {
    GLsizei length = 0;
    GLsizei size = 0;
    GLenum type = 0;
    glGetTransformFeedbackVarying(program, static_cast<GLuint>(index), static_cast<GLsizei>(name.size()),
                                  &length, &size, &type, name.data());
    const GlTypeInfo* info = findGlType(type);
    const int components = info ? info->floatComponents * size : 0;
    interface.captured.push_back(
        CapturedLayout{std::string(name.data(), static_cast<std::size_t>(length)), type, components});
    interface.capturedFloatsPerVertex += components;
  }
  return interface;
}

std::string shaderInfoLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  if (length <= 0) return {};
  std::string log(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  glGetShaderInfoLog(shader, length, &written, log.data());
  log.resize(static_cast<std::size_t>(written));
  return log;
}

std::string programInfoLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  if (length <= 0) return {};
  std::string log(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  glGetProgramInfoLog(program, length, &written, log.data());
  log.resize(static_cast<std::size_t>(written));
  return log;
}

struct CompiledShader {
  GLuint shader = 0;  ///< 0 when glCreateShader failed
  bool compiled = false;
  std::string log;
};

CompiledShader compileShader(GLenum stage, const std::string& source) {
  CompiledShader result;
  result.shader = glCreateShader(stage);
  if (result.shader == 0) {
    result.log = "glCreateShader returned 0 (the GL context is not usable)";
    return result;
  }
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(result.shader, 1, &text, &length);
  glCompileShader(result.shader);
  GLint status = GL_FALSE;
  glGetShaderiv(result.shader, GL_COMPILE_STATUS, &status);
  result.compiled = status == GL_TRUE;
  result.log = shaderInfoLog(result.shader);
  return result;
}

// ---- scoped state -----------------------------------------------------------------------------------

/// Binds the backend's vertex array for one call and, on leaving, puts back what binding a batch changed:
/// attribute arrays disabled, no array buffer, no program, no vertex array.
class BatchBindingScope {
 public:
  explicit BatchBindingScope(GLuint vertexArray) { glBindVertexArray(vertexArray); }
  ~BatchBindingScope() {
    disableAttributes();
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUseProgram(0);
    glBindVertexArray(0);
  }
  BatchBindingScope(const BatchBindingScope&) = delete;
  BatchBindingScope& operator=(const BatchBindingScope&) = delete;

  void enableAttribute(GLuint location) {
    glEnableVertexAttribArray(location);
    enabled_.push_back(location);
  }
  /// Between batches too: a batch must never read an attribute array left behind by the previous one.
  void disableAttributes() {
    for (GLuint location : enabled_) glDisableVertexAttribArray(location);
    enabled_.clear();
  }

 private:
  std::vector<GLuint> enabled_;
};

/// An RGBA8 (or RGBA32F) + DEPTH24 framebuffer object, bound with depth testing on while the object lives.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height, GLenum colourFormat) {
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(2, renderbuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, colourFormat, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    status_ = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
  }
  ~OffscreenTarget() {
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(2, renderbuffers_);
    glDeleteFramebuffers(1, &framebuffer_);
  }
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  bool complete() const { return status_ == GL_FRAMEBUFFER_COMPLETE; }
  GLenum status() const { return status_; }

 private:
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[2] = {0, 0};  // colour, depth
  GLenum status_ = 0;
};

// ---- the backend ------------------------------------------------------------------------------------

class OsMesaBackend final : public GlBackend {
 public:
  OsMesaBackend(OsMesaContextHandle context, std::vector<unsigned char> colourBuffer, BackendOptions options)
      : colourBuffer_(std::move(colourBuffer)), context_(std::move(context)), options_(options) {
    glGenVertexArrays(1, &vertexArray_);
    glGenBuffers(1, &indexBuffer_);
    glGenBuffers(1, &feedbackBuffer_);
    glGenQueries(1, &primitivesWritten_);
    GLint maxRenderbufferSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbufferSize);
    maxImageSize_ = std::min(options_.maxImageSize, maxRenderbufferSize);
  }

  ~OsMesaBackend() override {
    makeCurrent();
    for (const auto& [program, interface] : programs_) glDeleteProgram(program);
    glDeleteQueries(1, &primitivesWritten_);
    glDeleteBuffers(static_cast<GLsizei>(attributeBuffers_.size()), attributeBuffers_.data());
    glDeleteBuffers(1, &indexBuffer_);
    glDeleteBuffers(1, &feedbackBuffer_);
    glDeleteVertexArrays(1, &vertexArray_);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }

  OsMesaBackend(const OsMesaBackend&) = delete;
  OsMesaBackend& operator=(const OsMesaBackend&) = delete;

  std::string description() const override {
    makeCurrent();
    const auto text = [](GLenum name) {
      const GLubyte* value = glGetString(name);
      return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
    };
    return text(GL_VERSION) + " / " + text(GL_RENDERER);
  }

  ProgramBuild buildProgram(const ProgramSource& source) override;
  Result<Capture> capture(ProgramId program, const DrawBatch& batch) override;
  Result<Image> render(ProgramId program, std::span<const DrawBatch> batches,
                       const RenderTarget& target) override;

  void releaseProgram(ProgramId program) override {
    makeCurrent();
    if (programs_.erase(program) > 0) glDeleteProgram(program);
  }

 private:
  /// Another backend on this thread may have made its own context current since our last call.
  void makeCurrent() const {
    if (OSMesaGetCurrentContext() != context_.get()) {
      OSMesaMakeCurrent(context_.get(), const_cast<unsigned char*>(colourBuffer_.data()), GL_UNSIGNED_BYTE,
                        kOsMesaBufferSide, kOsMesaBufferSide);
    }
  }

  Result<const ProgramInterface*> findProgram(ProgramId program) const {
    const auto found = programs_.find(program);
    if (found == programs_.end()) {
      return fail("program " + std::to_string(program) +
                  " was not built by this GL backend (or was released)");
    }
    return &found->second;
  }

  /// The one array buffer used for the slot-th attribute of a batch, created on first use.
  GLuint attributeBuffer(std::size_t slot) {
    while (attributeBuffers_.size() <= slot) {
      GLuint buffer = 0;
      glGenBuffers(1, &buffer);
      attributeBuffers_.push_back(buffer);
    }
    return attributeBuffers_[slot];
  }

  /// Makes program current and feeds it the batch's attributes and uniforms (shared by capture and render).
  Status bindBatch(GLuint program, const ProgramInterface& interface, const DrawBatch& batch,
                   BatchBindingScope& scope);

  std::vector<unsigned char> colourBuffer_;  ///< RGBA8, kOsMesaBufferSide squared; outlives context_
  OsMesaContextHandle context_;
  BackendOptions options_;
  int maxImageSize_ = 0;
  std::unordered_map<ProgramId, ProgramInterface> programs_;  ///< every live program this backend built
  GLuint vertexArray_ = 0;
  std::vector<GLuint> attributeBuffers_;
  GLuint indexBuffer_ = 0;
  GLuint feedbackBuffer_ = 0;
  GLuint primitivesWritten_ = 0;  ///< GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN query
};

ProgramBuild OsMesaBackend::buildProgram(const ProgramSource& source) {
  makeCurrent();
  ProgramBuild build;
  const CompiledShader vertex = compileShader(GL_VERTEX_SHADER, source.vertex);
  const CompiledShader fragment = compileShader(GL_FRAGMENT_SHADER, source.fragment);
  build.vertexLog = vertex.log;
  build.fragmentLog = fragment.log;
  const auto deleteShaders = [&] {
    glDeleteShader(vertex.shader);  // 0 is ignored
    glDeleteShader(fragment.shader);
  };
  if (!vertex.compiled || !fragment.compiled) {
    deleteShaders();
    return build;
  }

  const GLuint program = glCreateProgram();
  if (program == 0) {
    deleteShaders();
    build.linkLog = "glCreateProgram returned 0 (the GL context is not usable)";
    return build;
  }
  glAttachShader(program, vertex.shader);
  glAttachShader(program, fragment.shader);
  std::vector<const GLchar*> varyings;
  varyings.reserve(source.capturedVaryings.size());
  for (const std::string& name : source.capturedVaryings) varyings.push_back(name.c_str());
  glTransformFeedbackVaryings(program, static_cast<GLsizei>(varyings.size()), varyings.data(),
                              GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(program);
  GLint status = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &status);
  build.linkLog = programInfoLog(program);
  glDetachShader(program, vertex.shader);
  glDetachShader(program, fragment.shader);
  deleteShaders();
  if (status != GL_TRUE) {
    glDeleteProgram(program);
    return build;
  }
  programs_[program] = reflectProgram(program);
  build.program = program;
  return build;
}

Status OsMesaBackend::bindBatch(GLuint program, const ProgramInterface& interface, const DrawBatch& batch,
                                BatchBindingScope& scope) {
  if (batch.vertexCount < 0) {
    return fail("a draw batch has a negative vertex count (" + std::to_string(batch.vertexCount) + ")");
  }
  scope.disableAttributes();
  glUseProgram(program);

  for (std::size_t slot = 0; slot < batch.attributes.size(); ++slot) {
    const VertexAttribute& attribute = batch.attributes[slot];
    if (attribute.components < 1 || attribute.components > 4) {
      return fail("attribute " + attribute.name + " has " + std::to_string(attribute.components) +
                  " components per vertex; 1 to 4 are possible");
    }
    const std::size_t expected =
        static_cast<std::size_t>(attribute.components) * static_cast<std::size_t>(batch.vertexCount);
    if (attribute.data.size() != expected) {
      return fail("attribute " + attribute.name + " has " + std::to_string(attribute.data.size()) +
                  " floats, but " + std::to_string(batch.vertexCount) + " vertices of " +
                  std::to_string(attribute.components) + " components need " + std::to_string(expected));
    }
    const GLint location = glGetAttribLocation(program, attribute.name.c_str());
    if (location < 0) continue;  // not an active input of this program
    glBindBuffer(GL_ARRAY_BUFFER, attributeBuffer(slot));
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(expected * sizeof(float)), attribute.data.data(),
                 GL_STREAM_DRAW);
    const auto unit = static_cast<GLuint>(location);
    glVertexAttribPointer(unit, attribute.components, GL_FLOAT, GL_FALSE, 0, nullptr);
    scope.enableAttribute(unit);
  }

  for (const NamedUniform& uniform : batch.uniforms) {
    // An array's first element may be asked for by the GL's name for it ("posFocus[0]") or by the bare name.
    const std::string_view bare = std::string_view(uniform.name).ends_with("[0]")
                                      ? std::string_view(uniform.name).substr(0, uniform.name.size() - 3)
                                      : std::string_view(uniform.name);
    const auto found = interface.uniforms.find(std::string(bare));
    if (found == interface.uniforms.end()) continue;  // undeclared or inactive
    const ActiveUniform& active = found->second;
    const Status set = std::visit(
        [&](const auto& value) -> Status {
          using Kind = UniformKind<std::decay_t<decltype(value)>>;
          if (!Kind::accepts(active.type)) {
            return fail("uniform " + uniform.name + " is " + glslTypeName(active.type) +
                        " in the shader but the harness sets " + withArticle(Kind::kName));
          }
          Kind::set(active.location, value);
          return success();
        },
        uniform.value);
    if (!set) return set;
  }
  return success();
}

Result<Capture> OsMesaBackend::capture(ProgramId program, const DrawBatch& batch) {
  makeCurrent();
  const Result<const ProgramInterface*> found = findProgram(program);
  if (!found) return found.failure();
  const ProgramInterface& interface = **found;
  for (const CapturedLayout& varying : interface.captured) {
    if (varying.components == 0) {
      return fail("captured varying " + varying.name + " is " + glslTypeName(varying.type) +
                  "; only float types (float, vecN, matN) can be captured");
    }
  }

  discardPendingGlErrors();
  BatchBindingScope scope(vertexArray_);
  if (const Status bound = bindBatch(program, interface, batch, scope); !bound) return bound.failure();

  Capture capture;
  capture.vertexCount = batch.vertexCount;
  const auto vertexCount = static_cast<std::size_t>(batch.vertexCount);
  const auto stride = static_cast<std::size_t>(interface.capturedFloatsPerVertex);
  std::vector<float> interleaved(stride * vertexCount);
  GLuint written = 0;
  if (!interleaved.empty()) {  // a draw with nothing to capture is a GL error; there is nothing to learn
    const auto bytes = static_cast<GLsizeiptr>(interleaved.size() * sizeof(float));
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedbackBuffer_);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedbackBuffer_);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, primitivesWritten_);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, batch.vertexCount);
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glDisable(GL_RASTERIZER_DISCARD);
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) {
      glGetQueryObjectuiv(primitivesWritten_, GL_QUERY_RESULT, &written);
      glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, interleaved.data());
    }
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
    if (error != GL_NO_ERROR) {
      return fail("the GL reported " + glErrorName(error) + " during the transform-feedback draw of " +
                  std::to_string(batch.vertexCount) + " vertices");
    }
    if (written != vertexCount) {
      return fail("transform feedback captured " + std::to_string(written) + " of " +
                  std::to_string(batch.vertexCount) + " vertices");
    }
  }

  std::size_t offset = 0;
  for (const CapturedLayout& layout : interface.captured) {
    CapturedVarying varying{layout.name, layout.components, {}};
    const auto components = static_cast<std::size_t>(layout.components);
    varying.values.resize(components * vertexCount);
    for (std::size_t vertex = 0; vertex < vertexCount; ++vertex) {
      const float* from = interleaved.data() + vertex * stride + offset;
      std::copy(from, from + components,
                varying.values.begin() + static_cast<std::ptrdiff_t>(vertex * components));
    }
    offset += components;
    capture.varyings.push_back(std::move(varying));
  }
  return capture;
}

Result<Image> OsMesaBackend::render(ProgramId program, std::span<const DrawBatch> batches,
                                    const RenderTarget& target) {
  makeCurrent();
  if (target.width <= 0 || target.height <= 0 || target.width > maxImageSize_ ||
      target.height > maxImageSize_) {
    return fail("cannot render a " + std::to_string(target.width) + "x" + std::to_string(target.height) +
                " image: width and height must be 1 to " + std::to_string(maxImageSize_));
  }
  const Result<const ProgramInterface*> found = findProgram(program);
  if (!found) return found.failure();
  for (std::size_t index = 0; index < batches.size(); ++index) {
    const DrawBatch& batch = batches[index];
    if (batch.triangles.size() % 3 != 0) {
      return fail("draw batch " + std::to_string(index) + " has " + std::to_string(batch.triangles.size()) +
                  " triangle indices, not a multiple of 3");
    }
    const auto largest = std::max_element(batch.triangles.begin(), batch.triangles.end());
    if (largest != batch.triangles.end() && static_cast<std::int64_t>(*largest) >= batch.vertexCount) {
      return fail("draw batch " + std::to_string(index) + " uses vertex " + std::to_string(*largest) +
                  " but has only " + std::to_string(batch.vertexCount) + " vertices");
    }
  }

  discardPendingGlErrors();
  const OffscreenTarget offscreen(target.width, target.height, target.floatColour ? GL_RGBA32F : GL_RGBA8);
  if (!offscreen.complete()) {
    return fail("the " + std::to_string(target.width) + "x" + std::to_string(target.height) +
                " framebuffer object is incomplete (status " + hex(offscreen.status()) + ")");
  }
  glViewport(0, 0, target.width, target.height);
  glClearColor(target.clearColour.r, target.clearColour.g, target.clearColour.b, target.clearColour.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  {
    BatchBindingScope scope(vertexArray_);
    for (const DrawBatch& batch : batches) {
      if (const Status bound = bindBatch(program, **found, batch, scope); !bound) return bound.failure();
      if (batch.triangles.empty()) {
        glDrawArrays(GL_TRIANGLES, 0, batch.vertexCount);
      } else {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);  // vertex-array state: bound while scope lives
        glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(batch.triangles.size() * sizeof(std::uint32_t)),
                     batch.triangles.data(), GL_STREAM_DRAW);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(batch.triangles.size()), GL_UNSIGNED_INT, nullptr);
      }
    }
  }
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    return fail("the GL reported " + glErrorName(error) + " while rendering " +
                std::to_string(batches.size()) + " draw batches");
  }
  glFinish();

  const auto width = static_cast<std::size_t>(target.width);
  const auto height = static_cast<std::size_t>(target.height);
  const std::size_t rowFloats = 4 * width;
  std::vector<float> bottomUp(rowFloats * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, target.width, target.height, GL_RGBA, GL_FLOAT, bottomUp.data());
  Image image{target.width, target.height, std::vector<float>(bottomUp.size())};
  for (std::size_t row = 0; row < height; ++row) {  // GL rows come bottom-up; Image rows go top-down
    const auto from = bottomUp.begin() + static_cast<std::ptrdiff_t>((height - 1 - row) * rowFloats);
    std::copy(from, from + static_cast<std::ptrdiff_t>(rowFloats),
              image.rgba.begin() + static_cast<std::ptrdiff_t>(row * rowFloats));
  }
  return image;
}

}  // namespace

Result<std::unique_ptr<GlBackend>> createOsMesaBackend(const BackendOptions& options) {
  if (options.maxImageSize <= 0) {
    return fail("BackendOptions::maxImageSize must be positive, not " + std::to_string(options.maxImageSize));
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  std::vector<unsigned char> colourBuffer(4 * kOsMesaBufferSide * kOsMesaBufferSide);  // outlives context
  OsMesaContextHandle context(OSMesaCreateContextAttribs(attributes, nullptr));
  if (!context) return fail(std::string(kContextFailure) + "OSMesaCreateContextAttribs returned no context");
  if (!OSMesaMakeCurrent(context.get(), colourBuffer.data(), GL_UNSIGNED_BYTE, kOsMesaBufferSide,
                         kOsMesaBufferSide)) {
    return fail(std::string(kContextFailure) + "OSMesaMakeCurrent failed");
  }
  // Both fail silently when libGL is linked beside libOSMesa: the gl* calls then go to the wrong library.
  if (glGetString(GL_VERSION) == nullptr) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    return fail(std::string(kContextFailure) + "glGetString(GL_VERSION) returned NULL", {},
                "is libGL linked beside libOSMesa?");
  }
  const GLuint probe = glCreateShader(GL_VERTEX_SHADER);
  if (probe == 0) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    return fail(std::string(kContextFailure) + "glCreateShader returned 0", {},
                "is libGL linked beside libOSMesa?");
  }
  glDeleteShader(probe);
  return std::unique_ptr<GlBackend>(
      std::make_unique<OsMesaBackend>(std::move(context), std::move(colourBuffer), options));
}

}  // namespace grader::gl
