#pragma once
/// The bind stage: maps each role the harness needs (rubric::Role) to the student's own name, from the
/// shader's declared interface and the rubric's accepted names.
///   attribute roles  -> an `in` of the shader
///   matrix roles     -> a mat4 uniform
///   light roles      -> a uniform (the harness drives it) or a constant global (the reference uses its value)
///   output colour    -> an `out` vec3/vec4
/// Names match exactly first, then ignoring case (exam skeletons write Proj, View).

#include <string>
#include <vector>

#include "grader/core/result.h"
#include "grader/core/shader_interface.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/rubric.h"

namespace grader::bind {

enum class BindingKind { Attribute, Uniform, Output, Constant, Absent };
const char* bindingKindName(BindingKind kind);

struct RoleBinding {
  rubric::Role role = rubric::Role::Position;
  BindingKind kind = BindingKind::Absent;
  std::string name;  ///< the student's name; empty when Absent
  GlslType type = GlslType::Other;
  bool live = true;               ///< false: declared, never used by the shader
  std::vector<double> constant;   ///< the value, when kind == Constant
  int line = 0;                   ///< declaration line
};

/// A uniform the shader declares that is no role: the harness sets it to the rubric's value, or to zero.
struct ExtraUniform {
  std::string name;
  GlslType type = GlslType::Other;
  int line = 0;
  std::vector<double> value;  ///< the rubric's value; empty: zero
};

struct Binding {
  std::vector<RoleBinding> roles;  ///< one per rubric::Role, in Role order
  std::vector<ExtraUniform> extraUniforms;
  Diagnostics notes;  ///< warnings and notes for the student (unused inputs, extra uniforms, ...)

  const RoleBinding& of(rubric::Role role) const { return roles[static_cast<std::size_t>(role)]; }
  /// The light values the shader holds as constants, for the reference model.
  model::LightConstants lightConstants() const;
};

/// Binds `shader` (declared in `file`) to the rubric's roles. Fails with one error per required role that
/// is missing or has a type the harness cannot drive, each naming the role and the accepted names.
/// `uniforms` gives extra uniforms their values; a value whose size does not fit the declared type is an
/// error naming the uniform.
Result<Binding> bindInterface(const ShaderInterface& shader, const std::vector<rubric::RoleSpec>& roles,
                              const std::string& file, const std::vector<rubric::UniformSetting>& uniforms = {});

}  // namespace grader::bind
