#pragma once
/// The rubric's optional [program] section: the C++ tasks of a lab, graded by building and running the
/// student's Qt program (grader/program/). Documented for instructors in rubrics/README.md.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace grader::rubric {

/// What one program criterion checks (grader/program/judge).
enum class ProgramCheck {
  Builds,            ///< the project builds with the grader's harness main and the course files
  Runs,              ///< it shows its first frame and takes every key of the script without crashing
  Material,          ///< the floor and wall have the rubric's material (blue plastic)
  LightPosition,     ///< the light is at [program].light_position in world space (SCA) when the program starts
  LightUniforms,     ///< the light position and colour are uniforms the program sets (glUniform*)
  LightKeys,         ///< the light keys move the light along -X and +X (by light_step when given)
  LightFollowsScene, ///< after a camera move the light is where it was in world space (a scene light)
};
const char* programCheckName(ProgramCheck check);
std::optional<ProgramCheck> parseProgramCheck(const std::string& name);

struct ProgramCriterion {
  std::string id;
  std::string title;
  ProgramCheck check = ProgramCheck::Builds;
  double points = 0.0;
};

/// The material the floor and wall must have, by its properties: colours as RGB in [0,1].
struct MaterialSpec {
  std::string name = "blue plastic";
  /// Diffuse: the blue channel at least this, and this much above red and green.
  double diffuseBlueMin = 0.3;
  double diffuseBlueMargin = 0.15;
  /// Specular: white (every channel at least specularMin, channels within `tint` of each other).
  double specularMin = 0.5;
  /// Ambient: blue or grey (red and green within `tint` of each other and not above blue by more than it).
  double tint = 0.1;
  /// Shininess: at least this (a plastic has a highlight).
  double shininessMin = 1.0;
};

struct ProgramSpec {
  /// The course files (Model/, models/, a base class) laid over every student's project, never taken from the
  /// student. Absolute: resolved against the rubric file's folder.
  std::filesystem::path skeleton;
  double total = 0.0;  ///< the program criteria's points; the grade is out of assignment.total + this
  double buildTimeoutSeconds = 300.0;
  double runTimeoutSeconds = 60.0;
  double memoryMiB = 4096.0;  ///< address space of each process of the build and of the run
  std::string lightMinusXKey = "K";
  std::string lightPlusXKey = "L";
  std::vector<std::string> cameraKeys{"Left"};
  std::optional<double> lightStep;            ///< the distance one light key must move the light (SCA units)
  glm::dvec3 lightPosition{1.0, 0.0, 1.0};    ///< where the light must start, world space (SCA)
  double positionTolerance = 0.01;            ///< SCA units, per coordinate
  MaterialSpec material;
  std::vector<ProgramCriterion> criteria;
};

}  // namespace grader::rubric
