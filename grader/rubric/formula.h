#pragma once
/// Formulas for the uniforms an instructor says the student's program derives and sends ([interface.derived]
/// in a rubric: `NM = "inverse(transpose(mat3(view * TG)))"`), which the harness computes per object and
/// scenario. A small expression language, the GLSL the course writes:
///   values     proj, view, TG (the model matrix), light_world, light_eye (the light position in world and in
///              eye space, vec3), light_colour, ambient (vec3), camera_world (the camera's world position, vec3),
///              ka, kd, ks (the object's materials, vec3), shininess (float), numbers
///   operators  * (GLSL's: matrix * matrix, matrix * vector, scalar * anything, vector * vector per component),
///              + and - (same types, or a scalar and a vector), unary -, parentheses
///   functions  inverse, transpose (mat3, mat4), mat3 (of a mat4: its upper-left 3x3), mat4 (of a mat3),
///              vec3 (of a vec4: xyz; of one or three numbers), vec4 (of a vec3 and a number), normalize, length
/// A formula is checked when the rubric is loaded: an unknown name, a wrong number of arguments or operands
/// of types that do not multiply is an error naming the column.

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "grader/core/result.h"
#include "grader/core/scenario.h"

namespace grader::rubric {

using FormulaValue = std::variant<double, glm::dvec3, glm::dvec4, glm::dmat3, glm::dmat4>;

/// What a formula may use, for one object in one scenario.
struct FormulaInputs {
  glm::dmat4 proj{1.0}, view{1.0}, model{1.0};
  glm::dvec3 lightWorld{0.0}, lightEye{0.0}, lightColour{0.0}, ambient{0.0}, cameraWorld{0.0};
  Material material;
};

/// The inputs of one object (index `object`) in `scenario`, whose light position is given in `lightSpace`.
FormulaInputs formulaInputs(const Scenario& scenario, std::size_t object, LightSpace lightSpace);

class Formula {
 public:
  struct Node;
  Formula();
  ~Formula();
  Formula(const Formula& other);
  Formula& operator=(const Formula& other);
  Formula(Formula&&) noexcept;
  Formula& operator=(Formula&&) noexcept;

  /// Parses `text`; errors name the column ("unknown name 'veiw' at column 14").
  static Result<Formula> parse(const std::string& text);
  /// The formula's value for `inputs`.
  FormulaValue evaluate(const FormulaInputs& inputs) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::shared_ptr<const Node> root_;
};

/// "mat3", "vec4", "float": a value's type as GLSL names it.
const char* formulaTypeName(const FormulaValue& value);

/// A uniform the program derives, by the student's name, with the rubric's formula for it.
struct DerivedUniform {
  std::string name;
  Formula formula;
};

}  // namespace grader::rubric
