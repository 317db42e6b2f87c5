#include "grader/core/glsl_type.h"

#include <array>
#include <utility>

namespace grader {
namespace {
constexpr std::array<std::pair<GlslType, const char*>, 8> kNames{{{GlslType::Float, "float"},
                                                                   {GlslType::Vec2, "vec2"},
                                                                   {GlslType::Vec3, "vec3"},
                                                                   {GlslType::Vec4, "vec4"},
                                                                   {GlslType::Int, "int"},
                                                                   {GlslType::Bool, "bool"},
                                                                   {GlslType::Mat3, "mat3"},
                                                                   {GlslType::Mat4, "mat4"}}};
}  // namespace

const char* glslTypeName(GlslType type) {
  for (const auto& [t, name] : kNames)
    if (t == type) return name;
  return "other";
}

std::optional<GlslType> parseGlslType(std::string_view name) {
  for (const auto& [t, n] : kNames)
    if (name == n) return t;
  return std::nullopt;
}

int componentCount(GlslType type) {
  switch (type) {
    case GlslType::Float:
    case GlslType::Int:
    case GlslType::Bool: return 1;
    case GlslType::Vec2: return 2;
    case GlslType::Vec3: return 3;
    case GlslType::Vec4: return 4;
    case GlslType::Mat3: return 9;
    case GlslType::Mat4: return 16;
    case GlslType::Other: return 0;
  }
  return 0;
}

}  // namespace grader
