#pragma once
/// The GLSL types the grader knows how to drive from the harness.

#include <optional>
#include <string>
#include <string_view>

namespace grader {

enum class GlslType { Float, Vec2, Vec3, Vec4, Int, Bool, Mat3, Mat4, Other };

/// "vec3", "mat4", ...; "other" for types the harness cannot drive.
const char* glslTypeName(GlslType type);
/// Inverse of glslTypeName; nullopt for names the grader does not drive.
std::optional<GlslType> parseGlslType(std::string_view name);
/// Number of scalar components (vec3: 3, mat4: 16); 0 for Other.
int componentCount(GlslType type);

}  // namespace grader
