#pragma once
/// A rubric: what an assignment asks for and how it is graded. Loaded from TOML (load.h); the fields
/// are documented for instructors in rubrics/README.md.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/tolerances.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/formula.h"
#include "grader/rubric/program_section.h"
#include "grader/scene/harness_scene.h"
#include "grader/scene/scenarios.h"

namespace grader::rubric {

/// Each thing the harness must find in a shader to drive it.
enum class Role {
  Position,           ///< in: object-space vertex position (the lab's `vertex`)
  Normal,             ///< in: object-space normal
  MaterialAmbient,    ///< in: matamb (or a uniform: one material per object, as courses in the LearnOpenGL way)
  MaterialDiffuse,    ///< in: matdiff
  MaterialSpecular,   ///< in: matspec
  MaterialShininess,  ///< in: matshin
  Projection,         ///< uniform mat4: proj
  View,               ///< uniform mat4: view
  Model,              ///< uniform mat4: TG
  LightPosition,      ///< uniform vec3/vec4, or a constant: posFocus
  LightColour,        ///< uniform vec3, or a constant: colFocus
  AmbientLight,       ///< uniform vec3, or a constant: llumAmbient
  OutputColour,       ///< out vec3/vec4: fcolor
  CameraPosition,     ///< uniform vec3: the camera in world space, for shaders that light in world space
  // Uniforms the student's C++ program derives from the others and sends (the harness computes them per
  // object and scenario when the shader has them):
  NormalMatrix,         ///< uniform mat3 inverse(transpose(mat3(view * TG))), or the mat4 inverse(transpose(view * TG))
  ModelView,            ///< uniform mat4 view * TG
  ModelViewProjection,  ///< uniform mat4 proj * view * TG
  /// uniform vec3/vec4: the light position sent already in eye space (view * posFocus for a scene light), which
  /// the lab allows once the light is a uniform; for a camera light the rubric's own eye-space position
  LightPositionEye,
};
inline constexpr std::size_t kRoleCount = 18;

/// Whether the harness computes `role`'s value from the others (NormalMatrix, ModelView, ...): the student's
/// program would.
bool isDerivedRole(Role role);

/// The rubric key of a role ("light_position") and a phrase for students ("the light position").
const char* roleKey(Role role);
const char* roleDescription(Role role);
std::optional<Role> parseRoleKey(std::string_view key);
std::array<Role, kRoleCount> allRoles();

struct RoleSpec {
  Role role = Role::Position;
  /// Names that bind a variable to the role at once, preferred first. Names are hints, never requirements:
  /// a variable under another name is bound by what it does (bind/ and probe/).
  std::vector<std::string> names;
  /// A required role the shader truly lacks (the position and normal inputs, the output colour: nothing of
  /// the shader plays it) is an interface error; every other missing role is graded, as the mistake it is.
  bool required = true;
};

/// The value the harness gives a uniform that is no role (exam variants add a toggle, a stripe count...).
/// Numbers as written: one for float/int/bool (true = 1), three or four for vec3/vec4.
struct UniformSetting {
  std::string name;
  std::vector<double> value;
};

enum class CriterionCheck {
  Compiles,          ///< the shader compiles and links (glslang and the GL)
  Interface,         ///< it has every input, uniform and output the harness needs (it binds)
  Position,          ///< gl_Position = proj*view*TG*vertex in the selected scenarios
  Colour,            ///< the output colour matches the reference in the selected scenarios
  CameraInvariance,  ///< ambient+diffuse unchanged when only the camera moves (a scene light)
  Term,              ///< one lighting term (ambient, diffuse or specular) is right, on its own
  FaultAbsent,       ///< a named catalogue fault is not diagnosed
  LightUniforms,     ///< the light position and colour are uniforms the program sets, not constants
  Program,           ///< a [program] criterion (rubric.program): judged by the program path, never by score
};
const char* criterionCheckName(CriterionCheck check);

/// How a criterion's points are earned from its scenarios.
enum class Credit {
  AllOrNothing,  ///< every selected scenario must match
  Proportional,  ///< points * matched / selected, rounded down to a quarter point
};

struct Criterion {
  std::string id;     ///< stable, kebab-case: "ambient-diffuse"
  std::string title;  ///< for reports: "Ambient and diffuse (Lambert) terms"
  CriterionCheck check = CriterionCheck::Compiles;
  double points = 0.0;
  Credit credit = Credit::AllOrNothing;
  /// Scenario selection: scenarios with any of these tags ("*" = every scenario), less those with any tag
  /// in excludeTags. Ignored by Compiles; CameraInvariance uses the scenarios with cameraInvariantTo.
  std::vector<std::string> scenarioTags{"*"};
  std::vector<std::string> excludeTags;
  std::string term;                          ///< Term: "ambient", "diffuse" or "specular"
  std::optional<model::FaultId> fault;       ///< FaultAbsent: the fault
  /// Explicit partial credit: when the criterion fails and the diagnosis names only faults listed here,
  /// the criterion earns its points less these deductions (never below 0) instead of its scenario share.
  std::vector<std::pair<model::FaultId, double>> deductions;
};

struct Limits {
  double timeoutSeconds = 20.0;  ///< processor time one submission's worker job may use (a wall-clock guard is kept far above)
  double memoryMiB = 2048.0;     ///< address-space limit of the worker
};

/// The lowest address-space limit a rubric or --memory-mib may give a worker. The worker itself needs part
/// of it whatever the student wrote (libLLVM, Mesa, glslang, the scenes): measured on 2026-12-25, a worker
/// grading the lab's skeleton peaks at 233 MiB of address space on the vertex path and 292 MiB on the
/// fragment path, and under 256 MiB every correct fragment shader "crashed" (the GL's allocations fail): a
/// limit that low would turn the grader's own needs into students' zeros.
inline constexpr double kMinWorkerMemoryMiB = 512.0;

/// What Gradescope shows students of the results (its autograder specification's "visibility").
struct GradescopeSettings {
  /// "visible" (always), "hidden" (never), "after_due_date", "after_published": the results as a whole and
  /// every test.
  std::string visibility = "visible";
  /// Criteria (ids) whose tests are always visible whatever `visibility` says ("compiles": a student sees
  /// before the due date that the shader was taken in).
  std::vector<std::string> visibleCriteria;
};

struct Rubric {
  std::string origin;  ///< file path, or "built-in:lab-3.1-phong"
  std::string text;    ///< the TOML it was read from (hashed into batch journal keys)
  std::string id;
  std::string title;
  std::string language = "en";  ///< default feedback language: "en", "ca" or "es"
  model::LightingModel lightingModel = model::LightingModel::Phong;
  /// Other models graded as correct too (a Phong lab that accepts Blinn-Phong): a shader that the
  /// diagnosis finds to use one of them is graded against it, with a note.
  std::vector<model::LightingModel> acceptedModels;
  /// Where the lighting is computed: "vertex" (the vertex path) or "fragment" (the fragment path: the student's
  /// vertex + fragment pair, graded at sample points inside every triangle).
  std::string lighting = "vertex";
  bool perFragment() const { return lighting == "fragment"; }
  double totalPoints = 0.0;
  std::vector<std::string> vertexShaderGlobs;  ///< in order of preference, relative to the submission
  std::vector<std::string> fragmentShaderGlobs;  ///< the fragment path's: in the same way
  std::vector<RoleSpec> roles;                 ///< one per Role, in Role order
  std::vector<UniformSetting> uniforms;        ///< values for extra uniforms; others are set to 0
  /// Uniforms the student's program derives, named by the instructor with their formula ([interface.derived]):
  /// the harness computes them per object and scenario.
  std::vector<DerivedUniform> derived;
  LightSpace lightSpace = LightSpace::World;
  Light light;                                 ///< the base scenario's light
  /// Whether the program may send the light position already in eye space (view * posFocus), as the lab allows
  /// once the light is a uniform ("podríem passar el uniform de posició directament ja en SCO"): a light
  /// uniform under a name the rubric gives for light_position_eye, or under a name it does not know that the
  /// shader uses as an eye-space position, is then driven with the eye-space value. A uniform under a
  /// light_position name (the skeleton's `posFocus`) is always driven in the rubric's light space, as the
  /// skeleton's program sends it. For a world-space light only.
  bool lightMayBeSentInEyeSpace = true;
  /// Which light values the exercise fixes at `light`'s (light.fixed; light.from = "rubric" fixes all three). The
  /// harness then keeps that value in every scenario (the scenarios that change it are left out) and the
  /// reference uses it whatever the shader holds: an exercise that asks for a given light (at (1, 0, 1) in world
  /// space as constants; a camera light at the eye), so that a constant placed elsewhere is the mistake it is.
  /// The values not fixed come from the harness: the scenarios move and colour the light through the shader's
  /// uniforms, and a value the shader holds as a constant is graded with the shader's own value.
  struct FixedLight {
    bool position = false;
    bool colour = false;
    bool ambient = false;
    bool any() const { return position || colour || ambient; }
  } fixedLight;
  std::string scenarioSet = "default";
  std::vector<std::string> scenariosOnly;     ///< keep only scenarios with one of these ids or tags (empty: all)
  std::vector<std::string> scenariosExclude;  ///< drop scenarios with one of these ids or tags
  std::vector<scene::ScenarioChange> extraScenarios;  ///< [[scenarios.extra]]: appended after the set
  std::vector<Criterion> criteria;
  Tolerances tolerances;
  Limits limits;
  GradescopeSettings gradescope;
  /// [program]: the lab's C++ tasks, graded by building and running the student's Qt program (optional).
  std::optional<ProgramSpec> program;

  const RoleSpec& spec(Role role) const { return roles[static_cast<std::size_t>(role)]; }
};

/// The points a shader is graded at under `rubric`: the harness scene's vertices, or on the fragment path the
/// sample points inside its triangles (scene::fragmentSampleScene).
scene::HarnessScene gradingScene(const Rubric& rubric, const scene::HarnessScene& harness);

/// The rubric's scenarios: the named set, less what [scenarios] and [light] leave out.
std::vector<Scenario> rubricScenarios(const Rubric& rubric, const scene::HarnessScene& scene);

/// The correct reference for this rubric, for a shader holding `constants` (no fault switched on).
model::ReferenceSettings referenceSettings(const Rubric& rubric, const model::LightConstants& constants);

}  // namespace grader::rubric
