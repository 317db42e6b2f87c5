#pragma once
/// The program path's judge: the rubric's [program] criteria over what the program handed to GL
/// (observe), in the score stage's CriterionResult, with the reason a student reads.
///
/// Where the light is in world space (SCA) depends on what the shader does with the uniform: a shader that
/// brings it to eye space itself (view * posFocus) is given it in SCA; one that uses it as it comes is given
/// it in SCO, and then SCA = inverse(view) * posFocus. The judge is told which (LightConvention) from the
/// run: a uniform that changes when only the camera moves is SCO; one that does not is SCO only when the
/// vertex path found the shader using it without view. When it cannot tell, a position criterion passes
/// if either reading passes (never against the student), and says so.

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "grader/program/observe/observation.h"
#include "grader/rubric/rubric.h"
#include "grader/score/score.h"

namespace grader::program {

enum class LightConvention { World, Eye, Unknown };

/// What the judge needs besides the observation.
struct JudgeContext {
  const rubric::Rubric& rubric;        ///< roles (names) and rubric.program
  std::vector<std::string> studentShaderSources;  ///< the text of every shader file of the submission
  std::vector<glm::dvec3> modelVertices;          ///< positions of the skeleton's models (OBJ), object space
  /// A light held as a constant in the shader (from the vertex path), world space.
  std::optional<glm::dvec3> shaderLightConstant;
  LightConvention shaderSaysEye = LightConvention::Unknown;  ///< the vertex path's reading, when it has one
};

/// The script the harness follows for this rubric: grabs and keys, in order.
std::vector<std::pair<bool, std::string>> harnessScript(const rubric::ProgramSpec& spec);

/// How the light uniform is given, from the run and the vertex path (see above).
LightConvention lightConvention(const ProgramObservation& observation, const JudgeContext& context);

/// The ids of the student's programs: those whose vertex shader is one of the submission's files, else those
/// with the rubric's view uniform.
std::vector<int> studentPrograms(const ProgramObservation& observation, const JudgeContext& context);

/// Every [program] criterion judged on a program that built and ran its script (`observation`).
std::vector<score::CriterionResult> judgeProgram(const ProgramObservation& observation, const JudgeContext& context,
                                                 LightConvention convention, Diagnostics& notes);

/// Every [program] criterion at 0 with `reason` (the program did not build or run), `builds` passed when
/// it built.
std::vector<score::CriterionResult> programNotRun(const rubric::ProgramSpec& spec, const std::string& reason, bool built);

/// The material verdict of one (ambient, diffuse, specular, shininess): "" when it is the rubric's material,
/// else the reason ("specular is 0: plastic has a white specular highlight"). Public for its tests.
std::string materialProblem(const rubric::MaterialSpec& spec, const glm::dvec3& ambient, const glm::dvec3& diffuse,
                            const glm::dvec3& specular, double shininess);

}  // namespace grader::program
