#pragma once
/// The bind stage: maps each role the harness needs (rubric::Role) to what the student's shader does with its
/// own variables. Names are hints, never requirements:
///   1. a variable under a name the rubric lists for a role (exactly, then ignoring case) is bound to it: the
///      name is the contract with the course's C++ skeleton, which binds attributes and uniforms by name;
///   2. what the names leave open (a live input or uniform under another name, a role no variable has) is
///      listed in Binding::open, for the probe stage to settle by experiment in the harness (probe/);
///   3. values the harness cannot set (literals, macros, consts, locals: ShaderInterface::codeConstants) are
///      candidates for the light roles, read from the AST; probe/ keeps the one that explains the outputs.
/// Only a role the task needs that nothing in the shader can play is an interface error: no vertex position
/// input, no normal read at all, no output colour written.
///   attribute roles  -> an `in` of the shader
///   matrix roles     -> a mat4 uniform (the normal matrix: mat3 or mat4)
///   light roles      -> a uniform (the harness drives it) or a value the shader holds (the reference uses it)
///   output colour    -> an `out` vec3/vec4

#include <string>
#include <vector>

#include "grader/core/result.h"
#include "grader/core/shader_interface.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/rubric.h"

namespace grader::bind {

enum class BindingKind { Attribute, Uniform, Output, Constant, Absent };
const char* bindingKindName(BindingKind kind);

/// How a binding was found, for the student's and the instructor's report (`grader check -v`).
enum class Evidence {
  None,        ///< Absent: nothing of the shader plays the role
  Name,        ///< the variable's name is one the rubric lists for the role
  Experiment,  ///< the harness tried what the code leaves open; this assignment explains the outputs
  Hint,        ///< nothing explained the outputs; the variable's name suggests the role (a guess, said so)
};
const char* evidenceName(Evidence evidence);

struct RoleBinding {
  rubric::Role role = rubric::Role::Position;
  BindingKind kind = BindingKind::Absent;
  /// The student's variable ("posFocus", "light.position"); for a Constant, the variable it is held in when
  /// it has one, else empty (a literal, a macro).
  std::string name;
  GlslType type = GlslType::Other;
  bool live = true;               ///< false: declared, never used by the shader
  std::vector<double> constant;   ///< the value, when kind == Constant
  int line = 0;                   ///< declaration line (a Constant: the first line that holds it)
  Evidence evidence = Evidence::None;
  std::string file;               ///< the file of `line` when not the vertex shader (InterfaceVariable::file)
};

/// A uniform the shader declares that is no role: the harness sets it to the rubric's value, or to zero.
struct ExtraUniform {
  std::string name;
  GlslType type = GlslType::Other;
  int line = 0;
  std::vector<double> value;  ///< the rubric's value; empty: zero
  bool live = true;
  std::string file;  ///< the file of `line` when not the vertex shader
};

/// A uniform the rubric says the program derives ([interface.derived]): the harness computes it with the
/// rubric's formula, per object and scenario.
struct DerivedBinding {
  std::string name;
  GlslType type = GlslType::Other;
  int line = 0;
  rubric::Formula formula;
};

/// What the names leave open: settled by probe/ with experiments in the harness.
struct OpenQuestions {
  std::vector<std::string> inputs;    ///< live `in`s no name binds
  std::vector<std::string> uniforms;  ///< live uniforms (bool/int toggles excepted) no name binds
  std::vector<rubric::Role> roles;    ///< roles no name binds (derived roles are not asked for)
  std::vector<std::string> outputs;   ///< the candidate output colours, when the name binds none
  bool empty() const { return inputs.empty() && uniforms.empty() && roles.empty() && outputs.empty(); }
};

/// Which normal matrix the harness sends a NormalMatrix uniform: the lab's, for lighting in eye space (the inverse
/// transpose of view * TG), or the one a program that lights in world space sends (that of TG alone). The names
/// cannot tell; probe/ settles it by experiment.
enum class NormalMatrixSpace { Eye, World };

struct Binding {
  std::vector<RoleBinding> roles;  ///< one per rubric::Role, in Role order
  NormalMatrixSpace normalMatrixSpace = NormalMatrixSpace::Eye;
  std::vector<ExtraUniform> extraUniforms;
  std::vector<DerivedBinding> derived;  ///< the rubric's derived uniforms the shader declares
  Diagnostics notes;  ///< warnings and notes for the student (unused inputs, extra uniforms, ...)
  OpenQuestions open;  ///< empty once probe/ has settled it (or when the names settle everything)
  /// The candidate constants (the shader's code constants and constant globals): what a light role not bound
  /// to a uniform may be held in.
  std::vector<CodeConstant> constants;
  /// Every `out` vec3/vec4 the shader writes: the harness captures them all, so that the experiment can tell
  /// which is the colour when the name does not.
  std::vector<InterfaceVariable> outputs;

  const RoleBinding& of(rubric::Role role) const { return roles[static_cast<std::size_t>(role)]; }
  RoleBinding& of(rubric::Role role) { return roles[static_cast<std::size_t>(role)]; }
  /// The light values the shader holds as constants, for the reference model.
  model::LightConstants lightConstants() const;
  /// Whether the light position and colour reach the shader as uniforms the program sets (not constants).
  bool lightFromUniforms() const;
};

/// Binds `shader` (declared in `file`) to the rubric's roles by name (step 1 above) and lists what is left open.
/// Fails with one error per role the task needs that nothing of the shader can play, each naming what was
/// looked for and what the shader has instead. `uniforms` gives extra uniforms their values; a value whose size
/// does not fit the declared type is an error naming the uniform.
/// `derived` are the rubric's derived uniforms: a uniform under one of their names is bound to its formula.
/// The interface of a vertex + fragment pair as the binding sees it: the vertex shader's inputs, the uniforms of
/// both stages (one per name: the GL links a uniform declared in both as one), the fragment shader's outputs,
/// and the constants of both.
ShaderInterface pairInterface(const ShaderInterface& vertex, const ShaderInterface& fragment,
                              const std::string& fragmentFile);

/// A varying the fragment shader reads and the vertex shader has no output of: an error at the fragment
/// shader's declaration (the GL would not link the pair), in the student's terms. None when every live input of
/// `fragment` is an output of `vertex`.
std::optional<Diagnostic> unwrittenVarying(const ShaderInterface& vertex, const ShaderInterface& fragment,
                                           const std::string& fragmentFile);

Result<Binding> bindInterface(const ShaderInterface& shader, const std::vector<rubric::RoleSpec>& roles,
                              const std::string& file, const std::vector<rubric::UniformSetting>& uniforms = {},
                              const std::vector<rubric::DerivedUniform>& derived = {});

/// The types the harness can drive for `role`.
const std::vector<GlslType>& typesFor(rubric::Role role);
/// Whether `role` is fed by an attribute (`in`), may be a uniform, or is the output.
bool isAttributeRole(rubric::Role role);
bool mayBeUniform(rubric::Role role);
/// Whether a role may be a value the shader holds (the light position, its colour, the ambient light).
bool mayBeConstant(rubric::Role role);

/// How much a variable's name suggests `role` (0: not at all, 1: strongly), from the words students of this
/// course and of others use (Catalan, Spanish, English). Orders the experiment's candidates; never binds.
double nameHint(rubric::Role role, const std::string& name);

/// Binds `name` (an open input or uniform of `shader`) to `role` as found by experiment (or, `evidence` Hint,
/// by its name alone), removing it from what is open.
void bindVariable(Binding& binding, const ShaderInterface& shader, rubric::Role role, const std::string& name,
                  Evidence evidence);
/// Binds `role` to a value the shader holds.
void bindConstant(Binding& binding, rubric::Role role, const CodeConstant& constant, Evidence evidence);

/// vec3(0.2) or vec3(1, 0, 1): a value as GLSL writes it.
std::string constantText(GlslType type, const std::vector<double>& value);

/// What the notes need of the rubric: the light's space, and which light values the exercise fixes (the
/// reference then uses the rubric's value, not the shader's).
struct NoteSettings {
  LightSpace lightSpace = LightSpace::World;
  bool fixedPosition = false, fixedColour = false, fixedAmbient = false;
};

/// The notes a settled binding gives the student: which roles are values the shader holds (and what that means
/// for the grade), which were guessed from a name, a light sent in eye space, which uniforms the harness sets to
/// 0. Called once, at the end; leaves nothing open.
void addBindingNotes(Binding& binding, const std::string& file, const NoteSettings& settings);

}  // namespace grader::bind
