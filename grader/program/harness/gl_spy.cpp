// The GL spy: an LD_PRELOAD library loaded into the student's program (inside the sandbox) that logs, for
// every draw call, what the program handed to GL: the program's active uniforms with their current values
// (read back from GL, so every way of setting them counts) and whether the program set them, and each
// active attribute's values over the vertices drawn (per-vertex arrays read back from their buffers, or the
// constant generic value). Shader sources are logged when a program links. It wraps the entry points Qt
// resolves through glXGetProcAddress(ARB) / eglGetProcAddress and the same names linked directly.
//
// Output: JSON lines to $GRADER_SPY_LOG, flushed at every mark and at exit. Trusted code, untrusted caller:
// every count is bounded (draws logged, values kept per attribute, bytes written).
//
// Plain C++17 with the system's GL headers; no Qt, no grader code (it is built into a shared object that
// the student's process loads).

#define GL_GLEXT_PROTOTYPES 0
#include <GL/glcorearb.h>
#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr std::size_t kMaxDrawsLogged = 4000;
constexpr std::size_t kMaxDistinctValues = 16;
constexpr std::size_t kMaxLogBytes = 64u << 20;
constexpr std::size_t kMaxSourceBytes = 1u << 20;

using ProcLoader = void (*(*)(const GLubyte*))();

struct Real {
  ProcLoader glxGetProcAddressARB = nullptr;
  ProcLoader glxGetProcAddress = nullptr;
  ProcLoader eglGetProcAddress = nullptr;
};

Real& real() {
  static Real r = [] {
    Real out;
    out.glxGetProcAddressARB = reinterpret_cast<ProcLoader>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
    out.glxGetProcAddress = reinterpret_cast<ProcLoader>(dlsym(RTLD_NEXT, "glXGetProcAddress"));
    out.eglGetProcAddress = reinterpret_cast<ProcLoader>(dlsym(RTLD_NEXT, "eglGetProcAddress"));
    return out;
  }();
  return r;
}

/// A real GL entry point, by name (the driver's, never ours).
void* realProc(const char* name) {
  Real& r = real();
  void* p = nullptr;
  if (r.glxGetProcAddressARB != nullptr) p = reinterpret_cast<void*>(r.glxGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
  if (p == nullptr && r.eglGetProcAddress != nullptr) p = reinterpret_cast<void*>(r.eglGetProcAddress(reinterpret_cast<const GLubyte*>(name)));
  if (p == nullptr) p = dlsym(RTLD_NEXT, name);
  return p;
}

template <class F>
F proc(const char* name) {
  return reinterpret_cast<F>(realProc(name));
}

#define REAL(name) static const auto real_##name = proc<PFN##name##PROC_T>(#name)

// Function pointer types (glcorearb.h names them PFNGL...PROC in upper case; these follow the names).
using PFNglShaderSourcePROC_T = void (*)(GLuint, GLsizei, const GLchar* const*, const GLint*);
using PFNglCreateShaderPROC_T = GLuint (*)(GLenum);
using PFNglAttachShaderPROC_T = void (*)(GLuint, GLuint);
using PFNglLinkProgramPROC_T = void (*)(GLuint);
using PFNglUseProgramPROC_T = void (*)(GLuint);
using PFNglDrawArraysPROC_T = void (*)(GLenum, GLint, GLsizei);
using PFNglDrawElementsPROC_T = void (*)(GLenum, GLsizei, GLenum, const void*);
using PFNglDrawArraysInstancedPROC_T = void (*)(GLenum, GLint, GLsizei, GLsizei);
using PFNglDrawElementsInstancedPROC_T = void (*)(GLenum, GLsizei, GLenum, const void*, GLsizei);
using PFNglDrawRangeElementsPROC_T = void (*)(GLenum, GLuint, GLuint, GLsizei, GLenum, const void*);
using PFNglUniform1fPROC_T = void (*)(GLint, GLfloat);
using PFNglUniform3fPROC_T = void (*)(GLint, GLfloat, GLfloat, GLfloat);
using PFNglUniform4fPROC_T = void (*)(GLint, GLfloat, GLfloat, GLfloat, GLfloat);
using PFNglUniform1fvPROC_T = void (*)(GLint, GLsizei, const GLfloat*);
using PFNglUniform3fvPROC_T = void (*)(GLint, GLsizei, const GLfloat*);
using PFNglUniform4fvPROC_T = void (*)(GLint, GLsizei, const GLfloat*);
using PFNglUniform1iPROC_T = void (*)(GLint, GLint);
using PFNglUniformMatrix3fvPROC_T = void (*)(GLint, GLsizei, GLboolean, const GLfloat*);
using PFNglUniformMatrix4fvPROC_T = void (*)(GLint, GLsizei, GLboolean, const GLfloat*);

using GetIntegerv = void (*)(GLenum, GLint*);
using GetProgramiv = void (*)(GLuint, GLenum, GLint*);
using GetActiveUniform = void (*)(GLuint, GLuint, GLsizei, GLsizei*, GLint*, GLenum*, GLchar*);
using GetActiveAttrib = void (*)(GLuint, GLuint, GLsizei, GLsizei*, GLint*, GLenum*, GLchar*);
using GetUniformLocation = GLint (*)(GLuint, const GLchar*);
using GetAttribLocation = GLint (*)(GLuint, const GLchar*);
using GetUniformfv = void (*)(GLuint, GLint, GLfloat*);
using GetVertexAttribiv = void (*)(GLuint, GLenum, GLint*);
using GetVertexAttribfv = void (*)(GLuint, GLenum, GLfloat*);
using GetVertexAttribPointerv = void (*)(GLuint, GLenum, void**);
using BindBuffer = void (*)(GLenum, GLuint);
using GetBufferSubData = void (*)(GLenum, GLintptr, GLsizeiptr, void*);
using GetBufferParameteriv = void (*)(GLenum, GLenum, GLint*);

struct Queries {
  GetIntegerv getIntegerv = proc<GetIntegerv>("glGetIntegerv");
  GetProgramiv getProgramiv = proc<GetProgramiv>("glGetProgramiv");
  GetActiveUniform getActiveUniform = proc<GetActiveUniform>("glGetActiveUniform");
  GetActiveAttrib getActiveAttrib = proc<GetActiveAttrib>("glGetActiveAttrib");
  GetUniformLocation getUniformLocation = proc<GetUniformLocation>("glGetUniformLocation");
  GetAttribLocation getAttribLocation = proc<GetAttribLocation>("glGetAttribLocation");
  GetUniformfv getUniformfv = proc<GetUniformfv>("glGetUniformfv");
  GetVertexAttribiv getVertexAttribiv = proc<GetVertexAttribiv>("glGetVertexAttribiv");
  GetVertexAttribfv getVertexAttribfv = proc<GetVertexAttribfv>("glGetVertexAttribfv");
  GetVertexAttribPointerv getVertexAttribPointerv = proc<GetVertexAttribPointerv>("glGetVertexAttribPointerv");
  BindBuffer bindBuffer = proc<BindBuffer>("glBindBuffer");
  GetBufferSubData getBufferSubData = proc<GetBufferSubData>("glGetBufferSubData");
  GetBufferParameteriv getBufferParameteriv = proc<GetBufferParameteriv>("glGetBufferParameteriv");
};

const Queries& queries() {
  static const Queries q;
  return q;
}

/// The log and what is known of the program's GL objects. One mutex: GL calls of one context come from one
/// thread, but a program may make a second context.
struct Spy {
  std::mutex mutex;
  std::FILE* out = nullptr;
  std::size_t bytes = 0;
  std::size_t draws = 0;
  std::size_t drawsDropped = 0;
  std::map<GLuint, GLenum> shaderTypes;
  std::map<GLuint, std::string> shaderSources;
  std::map<GLuint, std::vector<GLuint>> programShaders;
  GLuint currentProgram = 0;
  std::set<std::pair<GLuint, GLint>> uniformsSet;  ///< (program, location) set by a glUniform* call

  Spy() {
    if (const char* path = std::getenv("GRADER_SPY_LOG")) out = std::fopen(path, "w");
  }
  ~Spy() {
    if (out != nullptr) {
      write("{\"ev\":\"end\",\"draws\":" + std::to_string(draws) + ",\"dropped\":" + std::to_string(drawsDropped) + "}\n");
      std::fclose(out);
    }
  }
  void write(const std::string& line) {
    if (out == nullptr || bytes + line.size() > kMaxLogBytes) return;
    bytes += line.size();
    std::fwrite(line.data(), 1, line.size(), out);
  }
};

Spy& spy() {
  static Spy s;
  return s;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.7g", v);
  return buffer;
}

std::string numbers(const float* v, int n) {
  std::string out = "[";
  for (int i = 0; i < n; ++i) out += (i ? "," : "") + number(v[i]);
  return out + "]";
}

int componentsOf(GLenum type) {
  switch (type) {
    case GL_FLOAT: case GL_INT: case GL_BOOL: case GL_UNSIGNED_INT: return 1;
    case GL_FLOAT_VEC2: case GL_INT_VEC2: return 2;
    case GL_FLOAT_VEC3: case GL_INT_VEC3: return 3;
    case GL_FLOAT_VEC4: case GL_INT_VEC4: return 4;
    case GL_FLOAT_MAT3: return 9;
    case GL_FLOAT_MAT4: return 16;
    default: return 0;  // samplers and others: not read
  }
}

const char* typeName(GLenum type) {
  switch (type) {
    case GL_FLOAT: return "float";
    case GL_FLOAT_VEC2: return "vec2";
    case GL_FLOAT_VEC3: return "vec3";
    case GL_FLOAT_VEC4: return "vec4";
    case GL_FLOAT_MAT3: return "mat3";
    case GL_FLOAT_MAT4: return "mat4";
    case GL_INT: return "int";
    case GL_BOOL: return "bool";
    default: return "other";
  }
}

/// The uniforms of `program` as JSON: [{"name","type","set","value"}].
std::string uniformsJson(GLuint program) {
  const Queries& q = queries();
  GLint count = 0;
  q.getProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  std::string out = "[";
  for (GLint i = 0; i < count && i < 256; ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    q.getActiveUniform(program, static_cast<GLuint>(i), sizeof name, &length, &size, &type, name);
    const std::string uniformName(name, static_cast<std::size_t>(length));
    const GLint location = q.getUniformLocation(program, name);
    const int n = componentsOf(type);
    std::string value = "null";
    if (n > 0 && location >= 0 && size == 1) {
      float v[16] = {};
      q.getUniformfv(program, location, v);
      value = numbers(v, n);
    }
    const bool set = spy().uniformsSet.count({program, location}) != 0;
    out += std::string(i ? "," : "") + "{\"name\":" + jsonString(uniformName) + ",\"type\":\"" + typeName(type) +
           "\",\"set\":" + (set ? "true" : "false") + ",\"value\":" + value + "}";
  }
  return out + "]";
}

/// The indices a draw reads: `first..first+count`, or those of the bound element buffer.
std::vector<GLuint> drawnVertices(GLint first, GLsizei count, GLenum indexType, const void* indices) {
  std::vector<GLuint> out;
  if (count <= 0) return out;
  const std::size_t n = static_cast<std::size_t>(count) > (1u << 22) ? (1u << 22) : static_cast<std::size_t>(count);
  if (indexType == 0) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<GLuint>(first) + static_cast<GLuint>(i));
    return out;
  }
  const Queries& q = queries();
  GLint elementBuffer = 0;
  q.getIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elementBuffer);
  const std::size_t size = indexType == GL_UNSIGNED_INT ? 4 : indexType == GL_UNSIGNED_SHORT ? 2 : 1;
  std::vector<unsigned char> bytes(n * size);
  if (elementBuffer != 0) {
    GLint bufferSize = 0;
    q.getBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &bufferSize);
    const std::uintptr_t offset = reinterpret_cast<std::uintptr_t>(indices);
    if (offset + bytes.size() > static_cast<std::uintptr_t>(bufferSize)) return out;
    q.getBufferSubData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes.size()), bytes.data());
  } else {
    return out;  // client-side indices are not allowed in a core profile
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (size == 4) { GLuint v; std::memcpy(&v, &bytes[4 * i], 4); out.push_back(v); }
    else if (size == 2) { GLushort v; std::memcpy(&v, &bytes[2 * i], 2); out.push_back(v); }
    else out.push_back(bytes[i]);
  }
  return out;
}

/// The attributes of `program` over the drawn vertices, as JSON:
/// [{"name","location","array":bool,"values":[[...],...] distinct, "counts":[...], "more":bool}].
std::string attributesJson(GLuint program, const std::vector<GLuint>& vertices) {
  const Queries& q = queries();
  GLint count = 0;
  q.getProgramiv(program, GL_ACTIVE_ATTRIBUTES, &count);
  GLint savedArrayBuffer = 0;
  q.getIntegerv(GL_ARRAY_BUFFER_BINDING, &savedArrayBuffer);
  std::string out = "[";
  for (GLint i = 0; i < count && i < 64; ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    q.getActiveAttrib(program, static_cast<GLuint>(i), sizeof name, &length, &size, &type, name);
    const std::string attributeName(name, static_cast<std::size_t>(length));
    const GLint location = q.getAttribLocation(program, name);
    if (location < 0) continue;  // gl_VertexID and other built-ins
    const GLuint loc = static_cast<GLuint>(location);
    GLint enabled = 0, buffer = 0, components = 4, componentType = GL_FLOAT, stride = 0, normalised = 0;
    q.getVertexAttribiv(loc, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
    std::vector<std::vector<float>> distinct;
    std::vector<std::size_t> counts;
    bool more = false;
    bool readable = true;
    const auto add = [&](const std::vector<float>& v) {
      for (std::size_t k = 0; k < distinct.size(); ++k)
        if (distinct[k] == v) { ++counts[k]; return; }
      if (distinct.size() >= kMaxDistinctValues) { more = true; return; }
      distinct.push_back(v);
      counts.push_back(1);
    };
    if (enabled) {
      q.getVertexAttribiv(loc, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING, &buffer);
      q.getVertexAttribiv(loc, GL_VERTEX_ATTRIB_ARRAY_SIZE, &components);
      q.getVertexAttribiv(loc, GL_VERTEX_ATTRIB_ARRAY_TYPE, &componentType);
      q.getVertexAttribiv(loc, GL_VERTEX_ATTRIB_ARRAY_STRIDE, &stride);
      q.getVertexAttribiv(loc, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED, &normalised);
      void* pointer = nullptr;
      q.getVertexAttribPointerv(loc, GL_VERTEX_ATTRIB_ARRAY_POINTER, &pointer);
      if (buffer == 0 || componentType != GL_FLOAT || components < 1 || components > 4) {
        readable = false;
      } else {
        q.bindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(buffer));
        GLint bufferSize = 0;
        q.getBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &bufferSize);
        std::vector<unsigned char> data(static_cast<std::size_t>(bufferSize > 0 ? bufferSize : 0));
        if (!data.empty()) q.getBufferSubData(GL_ARRAY_BUFFER, 0, bufferSize, data.data());
        const std::size_t elementSize = sizeof(float) * static_cast<std::size_t>(components);
        const std::size_t step = stride != 0 ? static_cast<std::size_t>(stride) : elementSize;
        const std::size_t offset = reinterpret_cast<std::uintptr_t>(pointer);
        for (GLuint v : vertices) {
          const std::size_t at = offset + step * v;
          if (at + elementSize > data.size()) { readable = false; break; }
          std::vector<float> value(static_cast<std::size_t>(components));
          std::memcpy(value.data(), &data[at], elementSize);
          add(value);
        }
      }
    } else {
      float v[4] = {0, 0, 0, 1};
      q.getVertexAttribfv(loc, GL_CURRENT_VERTEX_ATTRIB, v);
      add(std::vector<float>(v, v + 4));
    }
    out += std::string(out.size() > 1 ? "," : "") + "{\"name\":" + jsonString(attributeName) +
           ",\"location\":" + std::to_string(location) + ",\"array\":" + (enabled ? "true" : "false") +
           ",\"readable\":" + (readable ? "true" : "false") + ",\"more\":" + (more ? "true" : "false") + ",\"values\":[";
    for (std::size_t k = 0; k < distinct.size(); ++k)
      out += (k ? "," : "") + numbers(distinct[k].data(), static_cast<int>(distinct[k].size()));
    out += "],\"counts\":[";
    for (std::size_t k = 0; k < counts.size(); ++k) out += (k ? "," : "") + std::to_string(counts[k]);
    out += "]}";
  }
  q.bindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(savedArrayBuffer));
  return out + "]";
}

void logDraw(const char* call, GLenum mode, GLint first, GLsizei count, GLenum indexType, const void* indices) {
  Spy& s = spy();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (s.out == nullptr) return;
  GLint program = 0;
  queries().getIntegerv(GL_CURRENT_PROGRAM, &program);
  if (program == 0) return;
  if (s.draws >= kMaxDrawsLogged) {
    ++s.drawsDropped;
    return;
  }
  ++s.draws;
  const std::vector<GLuint> vertices = drawnVertices(first, count, indexType, indices);
  s.write("{\"ev\":\"draw\",\"call\":\"" + std::string(call) + "\",\"mode\":" + std::to_string(mode) +
          ",\"count\":" + std::to_string(count) + ",\"program\":" + std::to_string(program) +
          ",\"uniforms\":" + uniformsJson(static_cast<GLuint>(program)) +
          ",\"attributes\":" + attributesJson(static_cast<GLuint>(program), vertices) + "}\n");
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) void grader_spy_mark(const char* name) {
  Spy& s = spy();
  const std::lock_guard<std::mutex> lock(s.mutex);
  s.write("{\"ev\":\"mark\",\"name\":" + jsonString(name != nullptr ? name : "") + "}\n");
  if (s.out != nullptr) std::fflush(s.out);
}

__attribute__((visibility("default"))) GLuint glCreateShader(GLenum type) {
  REAL(glCreateShader);
  const GLuint shader = real_glCreateShader(type);
  const std::lock_guard<std::mutex> lock(spy().mutex);
  spy().shaderTypes[shader] = type;
  return shader;
}

__attribute__((visibility("default"))) void glShaderSource(GLuint shader, GLsizei count, const GLchar* const* strings,
                                                           const GLint* lengths) {
  REAL(glShaderSource);
  real_glShaderSource(shader, count, strings, lengths);
  std::string source;
  for (GLsizei i = 0; i < count && strings != nullptr; ++i) {
    if (strings[i] == nullptr) continue;
    const std::size_t n = lengths != nullptr && lengths[i] >= 0 ? static_cast<std::size_t>(lengths[i]) : std::strlen(strings[i]);
    source.append(strings[i], n > kMaxSourceBytes ? kMaxSourceBytes : n);
    if (source.size() > kMaxSourceBytes) break;
  }
  const std::lock_guard<std::mutex> lock(spy().mutex);
  spy().shaderSources[shader] = std::move(source);
}

__attribute__((visibility("default"))) void glAttachShader(GLuint program, GLuint shader) {
  REAL(glAttachShader);
  real_glAttachShader(program, shader);
  const std::lock_guard<std::mutex> lock(spy().mutex);
  spy().programShaders[program].push_back(shader);
}

__attribute__((visibility("default"))) void glLinkProgram(GLuint program) {
  REAL(glLinkProgram);
  real_glLinkProgram(program);
  Spy& s = spy();
  const std::lock_guard<std::mutex> lock(s.mutex);
  GLint linked = 0;
  queries().getProgramiv(program, GL_LINK_STATUS, &linked);
  std::string line = "{\"ev\":\"program\",\"program\":" + std::to_string(program) +
                     ",\"linked\":" + (linked ? "true" : "false") + ",\"shaders\":[";
  bool firstShader = true;
  for (GLuint shader : s.programShaders[program]) {
    const GLenum type = s.shaderTypes.count(shader) ? s.shaderTypes[shader] : 0;
    const char* kind = type == GL_VERTEX_SHADER ? "vertex" : type == GL_FRAGMENT_SHADER ? "fragment" : "other";
    line += std::string(firstShader ? "" : ",") + "{\"type\":\"" + kind + "\",\"source\":" + jsonString(s.shaderSources[shader]) + "}";
    firstShader = false;
  }
  s.write(line + "]}\n");
}

#define SPY_UNIFORM(name, params, args)                                   \
  __attribute__((visibility("default"))) void name params {              \
    REAL(name);                                                          \
    real_##name args;                                                    \
    GLint program = 0;                                                   \
    queries().getIntegerv(GL_CURRENT_PROGRAM, &program);                 \
    const std::lock_guard<std::mutex> lock(spy().mutex);                 \
    spy().uniformsSet.insert({static_cast<GLuint>(program), location});  \
  }

SPY_UNIFORM(glUniform1f, (GLint location, GLfloat x), (location, x))
SPY_UNIFORM(glUniform3f, (GLint location, GLfloat x, GLfloat y, GLfloat z), (location, x, y, z))
SPY_UNIFORM(glUniform4f, (GLint location, GLfloat x, GLfloat y, GLfloat z, GLfloat w), (location, x, y, z, w))
SPY_UNIFORM(glUniform1fv, (GLint location, GLsizei count, const GLfloat* v), (location, count, v))
SPY_UNIFORM(glUniform3fv, (GLint location, GLsizei count, const GLfloat* v), (location, count, v))
SPY_UNIFORM(glUniform4fv, (GLint location, GLsizei count, const GLfloat* v), (location, count, v))
SPY_UNIFORM(glUniform1i, (GLint location, GLint x), (location, x))
SPY_UNIFORM(glUniformMatrix3fv, (GLint location, GLsizei count, GLboolean t, const GLfloat* v), (location, count, t, v))
SPY_UNIFORM(glUniformMatrix4fv, (GLint location, GLsizei count, GLboolean t, const GLfloat* v), (location, count, t, v))

__attribute__((visibility("default"))) void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  REAL(glDrawArrays);
  logDraw("glDrawArrays", mode, first, count, 0, nullptr);
  real_glDrawArrays(mode, first, count);
}

__attribute__((visibility("default"))) void glDrawArraysInstanced(GLenum mode, GLint first, GLsizei count, GLsizei n) {
  REAL(glDrawArraysInstanced);
  logDraw("glDrawArraysInstanced", mode, first, count, 0, nullptr);
  real_glDrawArraysInstanced(mode, first, count, n);
}

__attribute__((visibility("default"))) void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  REAL(glDrawElements);
  logDraw("glDrawElements", mode, 0, count, type, indices);
  real_glDrawElements(mode, count, type, indices);
}

__attribute__((visibility("default"))) void glDrawElementsInstanced(GLenum mode, GLsizei count, GLenum type,
                                                                    const void* indices, GLsizei n) {
  REAL(glDrawElementsInstanced);
  logDraw("glDrawElementsInstanced", mode, 0, count, type, indices);
  real_glDrawElementsInstanced(mode, count, type, indices, n);
}

__attribute__((visibility("default"))) void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                                                GLenum type, const void* indices) {
  REAL(glDrawRangeElements);
  logDraw("glDrawRangeElements", mode, 0, count, type, indices);
  real_glDrawRangeElements(mode, start, end, count, type, indices);
}

}  // extern "C"

namespace {

/// Our wrapper for `name` when we have one.
void* ours(const GLubyte* name) {
  static const std::map<std::string, void*> table = {
      {"glCreateShader", reinterpret_cast<void*>(&glCreateShader)},
      {"glShaderSource", reinterpret_cast<void*>(&glShaderSource)},
      {"glAttachShader", reinterpret_cast<void*>(&glAttachShader)},
      {"glLinkProgram", reinterpret_cast<void*>(&glLinkProgram)},
      {"glUniform1f", reinterpret_cast<void*>(&glUniform1f)},
      {"glUniform3f", reinterpret_cast<void*>(&glUniform3f)},
      {"glUniform4f", reinterpret_cast<void*>(&glUniform4f)},
      {"glUniform1fv", reinterpret_cast<void*>(&glUniform1fv)},
      {"glUniform3fv", reinterpret_cast<void*>(&glUniform3fv)},
      {"glUniform4fv", reinterpret_cast<void*>(&glUniform4fv)},
      {"glUniform1i", reinterpret_cast<void*>(&glUniform1i)},
      {"glUniformMatrix3fv", reinterpret_cast<void*>(&glUniformMatrix3fv)},
      {"glUniformMatrix4fv", reinterpret_cast<void*>(&glUniformMatrix4fv)},
      {"glDrawArrays", reinterpret_cast<void*>(&glDrawArrays)},
      {"glDrawArraysInstanced", reinterpret_cast<void*>(&glDrawArraysInstanced)},
      {"glDrawElements", reinterpret_cast<void*>(&glDrawElements)},
      {"glDrawElementsInstanced", reinterpret_cast<void*>(&glDrawElementsInstanced)},
      {"glDrawRangeElements", reinterpret_cast<void*>(&glDrawRangeElements)},
  };
  if (name == nullptr) return nullptr;
  const auto it = table.find(reinterpret_cast<const char*>(name));
  return it == table.end() ? nullptr : it->second;
}

}  // namespace

extern "C" {

using Proc = void (*)();

__attribute__((visibility("default"))) Proc glXGetProcAddressARB(const GLubyte* name) {
  if (void* p = ours(name)) return reinterpret_cast<Proc>(p);
  return real().glxGetProcAddressARB != nullptr ? real().glxGetProcAddressARB(name) : nullptr;
}

__attribute__((visibility("default"))) Proc glXGetProcAddress(const GLubyte* name) {
  if (void* p = ours(name)) return reinterpret_cast<Proc>(p);
  if (real().glxGetProcAddress != nullptr) return real().glxGetProcAddress(name);
  return real().glxGetProcAddressARB != nullptr ? real().glxGetProcAddressARB(name) : nullptr;
}

__attribute__((visibility("default"))) Proc eglGetProcAddress(const char* name) {
  if (void* p = ours(reinterpret_cast<const GLubyte*>(name))) return reinterpret_cast<Proc>(p);
  return real().eglGetProcAddress != nullptr ? real().eglGetProcAddress(reinterpret_cast<const GLubyte*>(name)) : nullptr;
}

}  // extern "C"
