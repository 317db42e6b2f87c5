#pragma once
/// The binding fuzzer's input, decoded from the fuzz bytes with FuzzedDataProvider: a shader interface
/// (inputs, uniforms, outputs, constants with values), the roles to bind (a built-in rubric's, or roles
/// made up from the bytes) and uniform settings. Shared by binding_fuzzer.cpp and the seed writer
/// (make_seeds.cpp), which encodes real interfaces in this layout.
///
/// Layout, in FuzzedDataProvider's terms (integers and booleans from the end, strings from the front):
///   u8 flags: bit 0 roles made up from the bytes, bit 1 then the rubric's roles after them too,
///             bit 2 the second built-in rubric (lab-3.1-lambert) instead of the default
///   for inputs, uniforms, outputs: count 0..kMaxVariables, then per variable: name, type 0..8 (GlslType),
///             line (int16), live (bool)
///   constants: count 0..kMaxVariables, then per constant: name, type, line, isConst (bool),
///             count 0..kMaxValues and that many values (int16 / 64)
///   made-up roles (flags bit 0): count 0..kMaxRoles, then per role: role 0..13, count 0..kMaxNames and
///             that many names, required (bool)
///   uniform settings: count 0..kMaxSettings, then per setting: name, count 0..kMaxValues and the values
/// A name is a bool (true: one of namePool, by index 0..size-1; false: a string of at most kMaxNameLength).

#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grader/core/glsl_type.h"
#include "grader/core/shader_interface.h"
#include "grader/rubric/rubric.h"

namespace grader::fuzz {

inline constexpr std::size_t kMaxVariables = 12;
inline constexpr std::size_t kMaxValues = 17;  ///< one past a mat4's 16
inline constexpr std::size_t kMaxRoles = 20;
inline constexpr std::size_t kMaxNames = 4;
inline constexpr std::size_t kMaxSettings = 6;
inline constexpr std::size_t kMaxNameLength = 40;
inline constexpr int kLastGlslType = static_cast<int>(GlslType::Other);

struct BindingInput {
  std::uint8_t flags = 0;
  ShaderInterface shader;
  std::vector<rubric::RoleSpec> madeUpRoles;  ///< flags bit 0
  std::vector<rubric::UniformSetting> uniforms;

  bool useMadeUpRoles() const { return (flags & 1) != 0; }
  bool appendRubricRoles() const { return (flags & 2) != 0; }
  bool secondRubric() const { return (flags & 4) != 0; }
};

inline std::string decodeName(FuzzedDataProvider& in, const std::vector<std::string>& namePool) {
  if (in.ConsumeBool() && !namePool.empty())
    return namePool[in.ConsumeIntegralInRange<std::size_t>(0, namePool.size() - 1)];
  return in.ConsumeRandomLengthString(kMaxNameLength);
}

inline std::vector<double> decodeValues(FuzzedDataProvider& in) {
  std::vector<double> values(in.ConsumeIntegralInRange<std::size_t>(0, kMaxValues));
  for (double& v : values) v = in.ConsumeIntegral<std::int16_t>() / 64.0;
  return values;
}

inline GlslType decodeType(FuzzedDataProvider& in) {
  return static_cast<GlslType>(in.ConsumeIntegralInRange<int>(0, kLastGlslType));
}

inline std::vector<InterfaceVariable> decodeVariables(FuzzedDataProvider& in,
                                                      const std::vector<std::string>& namePool) {
  std::vector<InterfaceVariable> variables(in.ConsumeIntegralInRange<std::size_t>(0, kMaxVariables));
  for (InterfaceVariable& v : variables) {
    v.name = decodeName(in, namePool);
    v.type = decodeType(in);
    v.typeName = glslTypeName(v.type);
    v.line = in.ConsumeIntegral<std::int16_t>();
    v.live = in.ConsumeBool();
  }
  return variables;
}

inline BindingInput decodeBindingInput(FuzzedDataProvider& in, const std::vector<std::string>& namePool) {
  BindingInput input;
  input.flags = in.ConsumeIntegral<std::uint8_t>();
  input.shader.inputs = decodeVariables(in, namePool);
  input.shader.uniforms = decodeVariables(in, namePool);
  input.shader.outputs = decodeVariables(in, namePool);
  input.shader.constants.resize(in.ConsumeIntegralInRange<std::size_t>(0, kMaxVariables));
  for (ConstantGlobal& c : input.shader.constants) {
    c.name = decodeName(in, namePool);
    c.type = decodeType(in);
    c.line = in.ConsumeIntegral<std::int16_t>();
    c.isConst = in.ConsumeBool();
    c.value = decodeValues(in);
  }
  if (input.useMadeUpRoles()) {
    input.madeUpRoles.resize(in.ConsumeIntegralInRange<std::size_t>(0, kMaxRoles));
    for (rubric::RoleSpec& spec : input.madeUpRoles) {
      spec.role = static_cast<rubric::Role>(in.ConsumeIntegralInRange<std::size_t>(0, rubric::kRoleCount - 1));
      spec.names.resize(in.ConsumeIntegralInRange<std::size_t>(0, kMaxNames));
      for (std::string& name : spec.names) name = decodeName(in, namePool);
      spec.required = in.ConsumeBool();
    }
  }
  input.uniforms.resize(in.ConsumeIntegralInRange<std::size_t>(0, kMaxSettings));
  for (rubric::UniformSetting& setting : input.uniforms) {
    setting.name = decodeName(in, namePool);
    setting.value = decodeValues(in);
  }
  return input;
}

}  // namespace grader::fuzz
