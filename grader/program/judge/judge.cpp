#include "grader/program/judge/judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace grader::program {
namespace {

using rubric::ProgramCheck;
using rubric::Role;

std::string vec(const glm::dvec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", std::round(v.x * 1000) / 1000, std::round(v.y * 1000) / 1000,
                std::round(v.z * 1000) / 1000);
  return text;
}

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::round(v * 1000) / 1000);
  return text;
}

/// Lines without blank lines, #version, Qt's #define/#line and CRs: how two shader texts are compared.
std::string shaderKey(const std::string& source) {
  std::string out, line;
  for (std::size_t i = 0; i <= source.size(); ++i) {
    if (i == source.size() || source[i] == '\n') {
      std::string trimmed = line;
      std::erase(trimmed, '\r');
      const std::size_t a = trimmed.find_first_not_of(" \t");
      trimmed = a == std::string::npos ? "" : trimmed.substr(a);
      if (!trimmed.empty() && trimmed.rfind("#version", 0) != 0 && trimmed.rfind("#line", 0) != 0 &&
          trimmed.rfind("#define lowp", 0) != 0 && trimmed.rfind("#define mediump", 0) != 0 &&
          trimmed.rfind("#define highp", 0) != 0)
        out += trimmed + "\n";
      line.clear();
    } else {
      line += source[i];
    }
  }
  return out;
}

std::optional<glm::dvec3> vec3Of(const UniformObservation* u) {
  if (u == nullptr || u->value.size() < 3) return std::nullopt;
  glm::dvec3 v(u->value[0], u->value[1], u->value[2]);
  if (u->value.size() == 4 && std::abs(u->value[3]) > 1e-12 && std::abs(u->value[3] - 1.0) > 1e-9) v /= u->value[3];
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return std::nullopt;
  return v;
}

std::optional<glm::dmat4> mat4Of(const UniformObservation* u) {
  if (u == nullptr || u->value.size() != 16) return std::nullopt;
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = u->value[static_cast<std::size_t>(4 * c + r)];
  return m;
}

/// One phase's state, from the last draw of the student's program in it.
struct State {
  bool present = false;
  const DrawObservation* draw = nullptr;
  std::optional<glm::dvec3> light;  ///< the light uniform as given
  std::optional<glm::dmat4> view;
};

State stateOf(const ProgramObservation& o, const std::string& mark, const std::vector<int>& programs, const rubric::Rubric& rubric) {
  State s;
  const Phase* phase = o.phase(mark);
  if (phase == nullptr) return s;
  for (const DrawObservation& d : phase->draws) {
    if (std::find(programs.begin(), programs.end(), d.program) == programs.end()) continue;
    s.present = true;
    s.draw = &d;
    s.light = vec3Of(d.uniform(rubric.spec(Role::LightPosition).names));
    s.view = mat4Of(d.uniform(rubric.spec(Role::View).names));
  }
  return s;
}

/// The light in SCA in `state` under `convention` (World or Eye).
std::optional<glm::dvec3> inWorld(const State& s, LightConvention convention) {
  if (!s.light) return std::nullopt;
  if (convention == LightConvention::World) return s.light;
  if (!s.view) return std::nullopt;
  const glm::dvec4 w = glm::inverse(*s.view) * glm::dvec4(*s.light, 1.0);
  return glm::dvec3(w) / w.w;
}

bool near(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance && std::abs(a.z - b.z) <= tolerance;
}

score::CriterionResult result(const rubric::ProgramCriterion& c, bool passed, std::string explanation) {
  score::CriterionResult r;
  r.id = c.id;
  r.title = c.title;
  r.check = rubric::CriterionCheck::Program;
  r.maxPoints = c.points;
  r.points = passed ? c.points : 0.0;
  r.passed = passed;
  r.explanation = std::move(explanation);
  return r;
}

/// True when `draw` draws one of the skeleton's models: most of its distinct positions are model vertices, or
/// it has more distinct positions than the spy keeps (a floor or wall has a handful).
bool isModelDraw(const DrawObservation& draw, const JudgeContext& context) {
  const AttributeObservation* position = draw.attribute(context.rubric.spec(Role::Position).names);
  if (position == nullptr || !position->array) return false;
  if (position->more) return true;
  std::size_t onModel = 0;
  for (const std::vector<double>& v : position->values) {
    if (v.size() < 3) continue;
    const glm::dvec3 p(v[0], v[1], v[2]);
    for (const glm::dvec3& m : context.modelVertices)
      if (near(p, m, 1e-3)) {
        ++onModel;
        break;
      }
  }
  return !position->values.empty() && onModel * 10 >= position->values.size() * 8;
}

struct Material {
  glm::dvec3 ambient{0}, diffuse{0}, specular{0};
  double shininess = 0;
  bool complete = false;
};

/// The distinct materials of a draw (per-vertex attributes, or uniforms: one material per object).
std::vector<Material> materialsOf(const DrawObservation& draw, const rubric::Rubric& rubric) {
  const Role roles[4] = {Role::MaterialAmbient, Role::MaterialDiffuse, Role::MaterialSpecular, Role::MaterialShininess};
  std::vector<std::vector<std::vector<double>>> values(4);
  for (int i = 0; i < 4; ++i) {
    const std::vector<std::string>& names = rubric.spec(roles[i]).names;
    if (const AttributeObservation* a = draw.attribute(names)) values[static_cast<std::size_t>(i)] = a->values;
    else if (const UniformObservation* u = draw.uniform(names); u != nullptr && !u->value.empty())
      values[static_cast<std::size_t>(i)] = {u->value};
  }
  std::vector<Material> out;
  // Per-vertex values come in the same vertex order only as sets: judge every combination seen (usually one).
  const std::size_t n = std::max({values[0].size(), values[1].size(), values[2].size(), values[3].size(), std::size_t{1}});
  for (std::size_t k = 0; k < n && k < 16; ++k) {
    Material m;
    m.complete = true;
    const auto at = [&](int i) -> const std::vector<double>* {
      const auto& list = values[static_cast<std::size_t>(i)];
      if (list.empty()) return nullptr;
      return &list[std::min(k, list.size() - 1)];
    };
    const auto v3 = [&](int i, glm::dvec3& target) {
      const std::vector<double>* v = at(i);
      if (v == nullptr || v->size() < 3) {
        m.complete = false;
        return;
      }
      target = glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
    };
    v3(0, m.ambient);
    v3(1, m.diffuse);
    v3(2, m.specular);
    if (const std::vector<double>* s = at(3); s != nullptr && !s->empty()) m.shininess = (*s)[0];
    else m.complete = false;
    out.push_back(m);
  }
  return out;
}

}  // namespace

std::string materialProblem(const rubric::MaterialSpec& spec, const glm::dvec3& ambient, const glm::dvec3& diffuse,
                            const glm::dvec3& specular, double shininess) {
  std::vector<std::string> problems;
  const double t = spec.tint;
  if (!(diffuse.b >= spec.diffuseBlueMin && diffuse.b >= diffuse.r + spec.diffuseBlueMargin &&
        diffuse.b >= diffuse.g + spec.diffuseBlueMargin))
    problems.push_back("the diffuse colour " + vec(diffuse) + " is not blue: it gives the object its colour");
  const double specMax = std::max({specular.r, specular.g, specular.b});
  const double specMin = std::min({specular.r, specular.g, specular.b});
  if (specMax <= 1e-6) {
    problems.push_back("specular is 0: plastic has a white specular highlight");
  } else if (specMax - specMin > t) {
    problems.push_back("specular " + vec(specular) + " is tinted: plastic's highlight is white (the light's colour), "
                       "not the object's");
  } else if (specMin < spec.specularMin) {
    problems.push_back("specular " + vec(specular) + " is too dark for a plastic's white highlight (at least " +
                       num(spec.specularMin) + " per channel)");
  }
  if (std::abs(ambient.r - ambient.g) > t || ambient.r > ambient.b + t || ambient.g > ambient.b + t)
    problems.push_back("the ambient colour " + vec(ambient) + " is not blue" +
                       (ambient.r > ambient.g + t && ambient.b > ambient.g + t ? " (it is purple, the skeleton's)" : "") +
                       ": a blue plastic's ambient is a darker blue (or a grey)");
  if (specMax > 1e-6 && shininess < spec.shininessMin)
    problems.push_back("shininess is " + num(shininess) + ": plastic has a small, sharp highlight (a shininess of tens)");
  std::string out;
  for (const std::string& p : problems) out += (out.empty() ? "" : "; ") + p;
  return out;
}

std::vector<std::pair<bool, std::string>> harnessScript(const rubric::ProgramSpec& spec) {
  std::vector<std::pair<bool, std::string>> steps = {{true, "initial"},
                                                     {false, spec.lightMinusXKey},
                                                     {true, "after-minus-x"},
                                                     {false, spec.lightPlusXKey},
                                                     {false, spec.lightPlusXKey},
                                                     {true, "after-plus-x"}};
  for (const std::string& key : spec.cameraKeys) steps.push_back({false, key});
  steps.push_back({true, "after-camera"});
  return steps;
}

std::vector<int> studentPrograms(const ProgramObservation& observation, const JudgeContext& context) {
  std::vector<int> out;
  for (const LoadedProgram& p : observation.programs) {
    const std::string key = shaderKey(p.vertexSource);
    for (const std::string& source : context.studentShaderSources)
      if (!key.empty() && shaderKey(source) == key) {
        out.push_back(p.id);
        break;
      }
  }
  if (!out.empty()) return out;
  for (const Phase& phase : observation.phases)
    for (const DrawObservation& d : phase.draws)
      if (d.uniform(context.rubric.spec(Role::View).names) != nullptr &&
          std::find(out.begin(), out.end(), d.program) == out.end())
        out.push_back(d.program);
  return out;
}

LightConvention lightConvention(const ProgramObservation& observation, const JudgeContext& context) {
  const std::vector<int> programs = studentPrograms(observation, context);
  const State before = stateOf(observation, "grab:after-plus-x", programs, context.rubric);
  const State after = stateOf(observation, "grab:after-camera", programs, context.rubric);
  if (before.light && after.light && before.view && after.view && !near(*before.light, *after.light, 1e-6) &&
      glm::length(glm::dvec4((*before.view)[3]) - glm::dvec4((*after.view)[3])) + glm::length((*before.view)[0] - (*after.view)[0]) > 1e-6)
    return LightConvention::Eye;  // recomputed when the camera moved: given in SCO
  return context.shaderSaysEye;
}

std::vector<score::CriterionResult> programNotRun(const rubric::ProgramSpec& spec, const std::string& reason, bool built) {
  std::vector<score::CriterionResult> out;
  for (const rubric::ProgramCriterion& c : spec.criteria) {
    if (c.check == ProgramCheck::Builds && built) out.push_back(result(c, true, "the project builds with the course files"));
    else out.push_back(result(c, false, reason));
  }
  return out;
}

std::vector<score::CriterionResult> judgeProgram(const ProgramObservation& observation, const JudgeContext& context,
                                                 LightConvention convention, Diagnostics& notes) {
  const rubric::Rubric& rubric = context.rubric;
  const rubric::ProgramSpec& spec = *rubric.program;
  const std::vector<int> programs = studentPrograms(observation, context);
  const State initial = stateOf(observation, "grab:initial", programs, rubric);
  const State minus = stateOf(observation, "grab:after-minus-x", programs, rubric);
  const State plus = stateOf(observation, "grab:after-plus-x", programs, rubric);
  const State camera = stateOf(observation, "grab:after-camera", programs, rubric);
  const std::string lightName = rubric.spec(Role::LightPosition).names.empty() ? "posFocus" : rubric.spec(Role::LightPosition).names.front();
  const std::vector<LightConvention> readings =
      convention == LightConvention::Unknown ? std::vector<LightConvention>{LightConvention::World, LightConvention::Eye}
                                             : std::vector<LightConvention>{convention};
  if (convention == LightConvention::Unknown && initial.light)
    notes.push_back({Severity::Note, {}, "the grader could not tell whether the program gives " + lightName +
                                         " in world space (SCA) or eye space (SCO): the light criteria accept either", ""});

  std::vector<score::CriterionResult> out;
  for (const rubric::ProgramCriterion& c : spec.criteria) {
    switch (c.check) {
      case ProgramCheck::Builds: out.push_back(result(c, true, "the project builds with the course files")); break;
      case ProgramCheck::Runs: {
        const bool ok = observation.events.done && initial.present;
        out.push_back(result(c, ok, ok ? "the program starts, draws its scene and takes every key of the script"
                                       : "the program drew nothing with your shader"));
        break;
      }
      case ProgramCheck::Material: {
        if (!initial.present) {
          out.push_back(result(c, false, "no draw of the program to look at"));
          break;
        }
        std::string problem;
        std::size_t objects = 0;
        for (const DrawObservation& d : observation.phase("grab:initial")->draws) {
          if (std::find(programs.begin(), programs.end(), d.program) == programs.end() || isModelDraw(d, context)) continue;
          ++objects;
          for (const Material& m : materialsOf(d, rubric)) {
            if (!m.complete) {
              problem = "the floor and wall's material is not among what the shader reads (matamb, matdiff, matspec, matshin)";
              continue;
            }
            const std::string p = materialProblem(spec.material, m.ambient, m.diffuse, m.specular, m.shininess);
            if (!p.empty() && problem.empty()) problem = p;
          }
        }
        if (objects == 0) problem = "the grader found no floor or wall among the program's draws (only the model)";
        out.push_back(result(c, problem.empty(), problem.empty() ? "the floor and wall are " + spec.material.name
                                                                 : "the floor and wall are not " + spec.material.name + ": " + problem));
        break;
      }
      case ProgramCheck::LightPosition: {
        std::optional<glm::dvec3> found;
        bool ok = false;
        if (initial.light) {
          for (LightConvention reading : readings) {
            const std::optional<glm::dvec3> w = inWorld(initial, reading);
            if (w && !found) found = w;
            if (w && near(*w, spec.lightPosition, spec.positionTolerance)) {
              ok = true;
              found = w;
            }
          }
        } else if (context.shaderLightConstant) {
          found = context.shaderLightConstant;
          ok = near(*found, spec.lightPosition, spec.positionTolerance);
        }
        if (!found) {
          out.push_back(result(c, false, "the grader did not find the light position (" + lightName + ") among what the program gives its shader"));
        } else {
          out.push_back(result(c, ok, ok ? "the light is at " + vec(*found) + " in world space (SCA)"
                                         : "the light is at " + vec(*found) + " in world space (SCA), not at " +
                                               vec(spec.lightPosition)));
        }
        break;
      }
      case ProgramCheck::LightUniforms: {
        std::string problem;
        for (Role role : {Role::LightPosition, Role::LightColour}) {
          const std::vector<std::string>& names = rubric.spec(role).names;
          const std::string name = names.empty() ? rubric::roleKey(role) : names.front();
          const UniformObservation* u = initial.draw != nullptr ? initial.draw->uniform(names) : nullptr;
          if (u == nullptr) {
            problem += (problem.empty() ? "" : "; ") + name + " is not a uniform of the shader the program loaded (a constant in the shader?)";
          } else if (!u->set) {
            problem += (problem.empty() ? "" : "; ") + std::string("the program never sets the uniform ") + u->name +
                       " (glUniform3fv after glGetUniformLocation)";
          }
        }
        out.push_back(result(c, problem.empty(), problem.empty() ? "the light position and colour are uniforms the program sets" : problem));
        break;
      }
      case ProgramCheck::LightKeys: {
        std::string problem;
        bool ok = false;
        for (LightConvention reading : readings) {
          const std::optional<glm::dvec3> a = inWorld(initial, reading), b = inWorld(minus, reading), d = inWorld(plus, reading);
          if (!a || !b || !d) {
            if (problem.empty()) problem = "the grader did not find the light position (" + lightName + ") in the draws after the keys";
            continue;
          }
          const glm::dvec3 minusMove = *b - *a, plusMove = (*d - *b) / 2.0;
          std::string p;
          const auto along = [&](const glm::dvec3& move) { return std::abs(move.y) <= spec.positionTolerance && std::abs(move.z) <= spec.positionTolerance; };
          if (minusMove.x > spec.positionTolerance && plusMove.x < -spec.positionTolerance) {
            p = spec.lightMinusXKey + " and " + spec.lightPlusXKey + " are swapped: " + spec.lightMinusXKey + " moved the light by " +
                vec(minusMove) + " (towards +X), " + spec.lightPlusXKey + " by " + vec(plusMove) + " (towards -X)";
          } else if (std::abs(minusMove.x) <= spec.positionTolerance * 0.1 && glm::length(minusMove) < 1e-9) {
            p = spec.lightMinusXKey + " does not move the light";
          } else if (std::abs(plusMove.x) <= spec.positionTolerance * 0.1 && glm::length(plusMove) < 1e-9) {
            p = spec.lightPlusXKey + " does not move the light";
          } else if (!(minusMove.x < -spec.positionTolerance) || !along(minusMove)) {
            p = spec.lightMinusXKey + " moved the light by " + vec(minusMove) + ": it must move it towards -X only";
          } else if (!(plusMove.x > spec.positionTolerance) || !along(plusMove)) {
            p = spec.lightPlusXKey + " moved the light by " + vec(plusMove) + ": it must move it towards +X only";
          } else if (spec.lightStep && (std::abs(-minusMove.x - *spec.lightStep) > spec.positionTolerance ||
                                        std::abs(plusMove.x - *spec.lightStep) > spec.positionTolerance)) {
            p = "the keys move the light by " + num(-minusMove.x) + " and " + num(plusMove.x) + ", not by " + num(*spec.lightStep);
          }
          if (p.empty()) {
            ok = true;
            problem = spec.lightMinusXKey + " moves the light by " + num(minusMove.x) + " along X, " + spec.lightPlusXKey + " by +" + num(plusMove.x);
            break;
          }
          if (problem.empty() || problem.rfind("the grader did not find", 0) == 0) problem = p;
        }
        for (const std::string& key : observation.events.keysWithoutRepaint)
          if (key == spec.lightMinusXKey || key == spec.lightPlusXKey)
            notes.push_back({Severity::Warning, {}, "after the key " + key + " the program asked for no repaint (call update() in keyPressEvent): the grader repainted it to look", ""});
        out.push_back(result(c, ok, problem));
        break;
      }
      case ProgramCheck::LightFollowsScene: {
        if (!plus.view || !camera.view || glm::length(glm::dvec4((*plus.view)[3]) - glm::dvec4((*camera.view)[3])) +
                                                  glm::length((*plus.view)[0] - (*camera.view)[0]) <= 1e-6) {
          out.push_back(result(c, true, "not checked: the camera keys did not move the camera (the view matrix stayed the same)"));
          notes.push_back({Severity::Note, {}, "the camera keys did not change the view matrix: the grader could not check that the light stays in the scene", ""});
          break;
        }
        bool ok = false;
        std::string problem = "the grader did not find the light position (" + lightName + ") after the camera moved";
        for (LightConvention reading : readings) {
          const std::optional<glm::dvec3> a = inWorld(plus, reading), b = inWorld(camera, reading);
          if (!a || !b) continue;
          if (near(*a, *b, spec.positionTolerance)) {
            ok = true;
            problem = "the light stays at " + vec(*a) + " in world space when the camera moves";
            break;
          }
          problem = "when the camera moved the light moved with it: it was at " + vec(*a) + " in world space (SCA), then at " + vec(*b) +
                    ". " + lightName + " is given in eye space (SCO) but computed once: compute view * position again "
                    "whenever the camera moves (in viewTransform), or give it in SCA and let the shader apply view";
        }
        out.push_back(result(c, ok, problem));
        break;
      }
    }
  }
  return out;
}

}  // namespace grader::program
