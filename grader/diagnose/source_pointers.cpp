#include "grader/diagnose/source_pointers.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace grader::diagnose {
namespace {

using model::FaultId;
using rubric::Role;
using Kind = SourceFact::Kind;

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

/// Short names students give direction vectors: L, Lsco, LSCO, l, lightDir (for "l") or V, v, Vsco (for "v").
bool directionName(const std::string& lowerName, char initial) {
  if (lowerName.empty() || lowerName[0] != initial) return false;
  return lowerName.size() <= 5 || lowerName.find("dir") != std::string::npos;
}

/// Looks facts up; every finder returns the first matching fact's line, in tree order.
class Facts {
 public:
  Facts(const SourceFacts& facts, const bind::Binding& binding) : facts_(facts), binding_(binding) {}

  std::optional<int> first(const std::function<bool(const SourceFact&)>& match) const {
    for (const SourceFact& f : facts_)
      if (match(f)) return f.line;
    return std::nullopt;
  }
  std::optional<int> use(const std::string& name) const {
    if (name.empty()) return std::nullopt;
    return first([&](const SourceFact& f) { return f.kind == Kind::Use && f.name == name; });
  }
  std::optional<int> useOf(Role role) const {
    const bind::RoleBinding& b = binding_.of(role);
    return b.kind == bind::BindingKind::Absent ? std::nullopt : use(b.name);
  }
  std::optional<int> call(const char* name) const {
    return first([&](const SourceFact& f) { return f.kind == Kind::Call && f.name == name; });
  }
  std::optional<int> assign(const std::function<bool(const std::string& lowerName)>& match) const {
    return first([&](const SourceFact& f) { return f.kind == Kind::Assign && match(lower(f.name)); });
  }
  std::optional<int> assignTo(Role role) const {
    const std::string name = lower(binding_.of(role).name);
    if (name.empty()) return std::nullopt;
    // The last assignment: `fcolor = Lambert(...) + Phong(...)` comes after any partial ones.
    std::optional<int> line;
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Assign && lower(f.name) == name) line = f.line;
    return line;
  }
  /// The use of the position attribute for lighting: not on the line that sets gl_Position.
  std::optional<int> vertexForLighting() const {
    const std::optional<int> position = assign([](const std::string& n) { return n == "gl_position"; });
    const std::string name = binding_.of(Role::Position).name;
    return first([&](const SourceFact& f) { return f.kind == Kind::Use && f.name == name && f.line != position; });
  }
  /// The first assignment in the helper function that computes the diffuse term (where Lambert() starts
  /// its colour): where a missing term belongs. nullopt when the lighting is inlined in main.
  std::optional<int> colourStartInLightingFunction() const {
    const std::string diffuse = binding_.of(Role::MaterialDiffuse).name;
    const auto use = std::find_if(facts_.begin(), facts_.end(), [&](const SourceFact& f) {
      return f.kind == Kind::Use && f.name == diffuse;
    });
    if (use == facts_.end() || use->function == "main" || use->function.empty()) return std::nullopt;
    const std::string function = use->function;
    return first([&](const SourceFact& f) { return f.kind == Kind::Assign && f.function == function; });
  }

  /// What one line reads and calls.
  struct Line {
    int line = 0;
    std::set<std::string> uses;
    std::set<std::string> calls;
    std::set<std::string> assigns;
    bool callsShaderFunction = false;  ///< Lambert(), Especular(): a line that puts terms together
    bool usesDotHolder = false;        ///< reads a variable that holds a dot product (`NdotL`)
    bool uses_(const std::string& name) const { return !name.empty() && uses.count(name) > 0; }
    bool calls_(const char* name) const { return calls.count(name) > 0; }
  };
  std::vector<Line> lines() const {
    // The shader's own functions: those its facts were read in.
    std::set<std::string> shaderFunctions;
    for (const SourceFact& f : facts_) shaderFunctions.insert(f.function);
    std::map<int, Line> byLine;
    for (const SourceFact& f : facts_) {
      Line& l = byLine[f.line];
      l.line = f.line;
      if (f.kind == Kind::Use) l.uses.insert(f.name);
      if (f.kind == Kind::Assign) l.assigns.insert(f.name);
      if (f.kind == Kind::Call) {
        l.calls.insert(f.name);
        l.callsShaderFunction = l.callsShaderFunction || shaderFunctions.count(f.name) > 0;
      }
    }
    // Variables that hold a bare dot product (`float NdotL = dot(N, L)`, not `shine = pow(dot(R, V), n)`).
    std::set<std::string> dotHolders;
    for (const auto& [line, l] : byLine)
      if (l.calls.count("dot") > 0 && l.calls.count("pow") == 0) dotHolders.insert(l.assigns.begin(), l.assigns.end());
    std::vector<Line> out;
    for (auto& [line, l] : byLine) {
      for (const std::string& name : l.uses)
        l.usesDotHolder = l.usesDotHolder || (dotHolders.count(name) > 0 && l.assigns.count(name) == 0);
      out.push_back(std::move(l));
    }
    return out;
  }
  /// The first line that reads `role`'s variable and has `call` on it.
  std::optional<int> lineWith(Role role, const char* call) const {
    const std::string n = name(role);
    return lineWhere([&](const Line& l) { return l.uses_(n) && l.calls_(call); });
  }
  /// `line` when it assigns the colour being accumulated: the output colour, or a variable the ambient term was
  /// assigned to in the same function (`colRes = llumAmbient * matamb; ... colRes = ...`). A helper that returns
  /// its own term (Especular()) is right to assign with `=`: no pointer then.
  std::optional<int> accumulating(std::optional<int> line) const {
    if (!line) return std::nullopt;
    const std::string output = lower(name(Role::OutputColour));
    const std::string ambient = name(Role::AmbientLight);
    std::set<std::pair<std::string, std::string>> accumulators;  // (function, variable)
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Assign)
        for (const SourceFact& g : facts_)
          if (g.kind == Kind::Use && g.line == f.line && g.name == ambient && !ambient.empty())
            accumulators.insert({f.function, f.name});
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Assign && f.line == *line &&
          (lower(f.name) == output || accumulators.count({f.function, f.name}) > 0))
        return line;
    return std::nullopt;
  }
  /// `return vec3(0.0)` in a function that holds the ambient term (reads the ambient light, or calls a function
  /// that does): an early return of black. A helper that returns its own term alone may return zero rightly.
  std::optional<int> blackReturn() const {
    const std::string ambient = name(Role::AmbientLight);
    std::set<std::string> holders;
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Use && f.name == ambient && !ambient.empty()) holders.insert(f.function);
    const std::set<std::string> direct = holders;
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Call && direct.count(f.name) > 0) holders.insert(f.function);
    return first([&](const SourceFact& f) {
      return f.kind == Kind::Call && f.name == "return-zero" && holders.count(f.function) > 0;
    });
  }
  /// The assignment of V: a short name starting with v, on a line that reads neither the position attribute nor
  /// a matrix (`vec4 vSCO = view * TG * vec4(vertex, 1.0)` is the vertex, not V).
  std::optional<int> viewDirection() const {
    std::set<int> notV;
    for (Role r : {Role::Position, Role::View, Role::Model, Role::Projection})
      for (const SourceFact& f : facts_)
        if (f.kind == Kind::Use && f.name == name(r) && !name(r).empty()) notV.insert(f.line);
    return first([&](const SourceFact& f) {
      return f.kind == Kind::Assign && notV.count(f.line) == 0 && directionName(lower(f.name), 'v') &&
             lower(f.name) != "vertex";
    });
  }
  /// The function that reads `role` first ("Lambert", "main"); empty when nothing reads it.
  std::string functionOf(Role role) const {
    const std::string n = name(role);
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Use && f.name == n && !n.empty()) return f.function.empty() ? "?" : f.function;
    return "?";
  }
  /// The first line of `function` that tests a dot product and assigns nothing and reads no material: an
  /// `if (dot(N, L) > 0)` or `if (NdotL > 0.0)`.
  std::optional<int> conditionIn(const std::string& function) const {
    std::set<int> inFunction;
    for (const SourceFact& f : facts_)
      if (f.function == function) inFunction.insert(f.line);
    const std::vector<std::string> materials{name(Role::MaterialAmbient), name(Role::MaterialDiffuse),
                                             name(Role::MaterialSpecular)};
    return lineWhere([&](const Line& l) {
      if (inFunction.count(l.line) == 0 || !l.assigns.empty() || !(l.calls_("dot") || l.usesDotHolder)) return false;
      if (l.calls_("pow") || l.calls_("reflect") || l.callsShaderFunction) return false;
      return std::none_of(materials.begin(), materials.end(), [&](const std::string& m) { return l.uses_(m); });
    });
  }
  /// The second line that reads `name`: where a term is added again.
  std::optional<int> secondUse(const std::string& name) const {
    std::optional<int> firstLine;
    for (const SourceFact& f : facts_)
      if (f.kind == Kind::Use && f.name == name && !name.empty()) {
        if (firstLine && *firstLine != f.line) return f.line;
        firstLine = f.line;
      }
    return std::nullopt;
  }
  std::optional<int> lineWhere(const std::function<bool(const Line&)>& match) const {
    for (const Line& l : lines())
      if (match(l)) return l.line;
    return std::nullopt;
  }
  std::string name(Role role) const {
    const bind::RoleBinding& b = binding_.of(role);
    return b.kind == bind::BindingKind::Absent ? std::string() : b.name;
  }
  /// The first line that holds `term`'s expression and reads `holding` (or, when `holding` is empty, any
  /// line of the term). A term's line is told by what only it reads: the ambient light for the ambient term;
  /// dot() and the light colour without pow() for the diffuse term; pow() (or the light colour without dot()
  /// and without the ambient light) for the specular term. nullopt rather than a guess.
  std::optional<int> termLine(const std::string& term, const std::string& holding) const {
    const std::string ambientLight = name(Role::AmbientLight);
    const std::string lightColour = name(Role::LightColour);
    const auto holds = [&](const Line& l) { return holding.empty() || l.uses_(holding); };
    const auto ambient = [&](const Line& l) {
      return l.uses_(ambientLight) && !l.calls_("pow") && !l.calls_("dot");
    };
    const auto diffuse = [&](const Line& l) {
      return (l.calls_("dot") || l.usesDotHolder) && !l.calls_("pow") && !l.calls_("reflect") && !l.uses_(ambientLight) &&
             (l.uses_(lightColour) || l.uses_(name(Role::MaterialDiffuse)) || !holding.empty());
    };
    const auto specular = [&](const Line& l) { return l.calls_("pow"); };
    const std::vector<Line> all = lines();
    const auto firstWhere = [&](const std::function<bool(const Line&)>& match) -> std::optional<int> {
      for (const Line& l : all)
        if (holds(l) && match(l)) return l.line;
      return std::nullopt;
    };
    if (term == "ambient") return firstWhere(ambient);
    if (term == "diffuse") return firstWhere(diffuse);
    if (term == "specular") {
      // pow() on the line that also takes the specular colour (`matspec * colFocus * pow(...)`) ...
      const std::string specularMaterial = name(Role::MaterialSpecular);
      const auto colourOfSpecular = [&](const Line& l) {
        // A line that reads only the ambient light among the colours is the ambient term's, even when the
        // ambient light is what the specular term is asked to hold.
        const bool specularColour = l.uses_(specularMaterial) || l.uses_(lightColour) ||
                                    (!holding.empty() && holding != ambientLight);
        return specularColour && !l.calls_("dot") &&
               (!l.uses_(ambientLight) || holding == ambientLight) && !l.uses_(name(Role::MaterialDiffuse)) &&
               !l.callsShaderFunction;
      };
      if (std::optional<int> line = firstWhere([&](const Line& l) { return specular(l) && colourOfSpecular(l); }))
        return line;
      // ... or the colour on a line of its own (`return colRes + matspec * colFocus * shine`), when only one
      // line fits, else the pow() line.
      std::optional<int> only;
      for (const Line& l : all)
        if (holds(l) && !specular(l) && colourOfSpecular(l)) {
          if (only) return std::nullopt;
          only = l.line;
        }
      return only ? only : firstWhere(specular);
    }
    return std::nullopt;
  }

 private:
  const SourceFacts& facts_;
  const bind::Binding& binding_;
};

std::optional<int> orElse(std::optional<int> a, std::optional<int> b) { return a ? a : b; }


}  // namespace

Stage faultStage(FaultId fault) {
  switch (model::faultInfo(fault).family) {
    case model::FaultFamily::Position:
    case model::FaultFamily::Vertex:
    case model::FaultFamily::NormalMatrix: return Stage::Vertex;
    case model::FaultFamily::Stage: return fault == FaultId::NormalNotRenormalised ? Stage::Fragment : Stage::Vertex;
    default: return Stage::Fragment;
  }
}

std::optional<int> faultLine(FaultId fault, const SourceFacts& sourceFacts, const bind::Binding& binding) {
  const Facts facts(sourceFacts, binding);
  const auto normalMatrix = [&] {
    return orElse(orElse(facts.assign([](const std::string& n) {
                           return n.find("normalmatrix") != std::string::npos || n == "nm";
                         }),
                         orElse(facts.call("inverse"), facts.call("transpose"))),
                  facts.useOf(Role::Normal));
  };
  const auto lightDirection = [&] {
    const std::string light = lower(binding.of(Role::LightPosition).name);
    return orElse(facts.assign([&](const std::string& n) { return n != light && directionName(n, 'l'); }),
                  facts.useOf(Role::LightPosition));
  };
  const auto specular = [&] { return orElse(facts.call("pow"), facts.useOf(Role::MaterialSpecular)); };
  const auto output = [&] { return facts.assignTo(Role::OutputColour); };

  switch (fault) {
    // What the vertex stage hands the fragment stage (faultStage() says whose facts these are): where the
    // fragment shader takes the interpolated normal, where the vertex shader computes L or V for it, where the
    // vertex shader lights.
    case FaultId::NormalNotRenormalised: {
      // main() taking the interpolated normal on a line with no normalize().
      std::set<int> normalising;
      for (const Facts::Line& l : facts.lines())
        if (l.calls_("normalize")) normalising.insert(l.line);
      const auto normalName = [](const std::string& name) {
        const std::string n = lower(name);
        return n.find("norm") != std::string::npos || n == "n";
      };
      return orElse(facts.first([&](const SourceFact& f) {
                      return f.kind == Kind::Use && f.function == "main" && normalName(f.name) &&
                             normalising.count(f.line) == 0;
                    }),
                    facts.first([&](const SourceFact& f) { return f.kind == Kind::Use && normalName(f.name); }));
    }
    case FaultId::LInterpolated:
    case FaultId::LInterpolatedNotRenormalised:
      return facts.assign([](const std::string& n) { return directionName(n, 'l'); });
    case FaultId::VInterpolated: return facts.assign([](const std::string& n) { return directionName(n, 'v'); });
    case FaultId::LightingPerVertex: return facts.call("dot");
    // Where a material belongs: the diffuse term (which then reads a constant).
    case FaultId::MaterialsConstant: return orElse(facts.termLine("diffuse", ""), facts.call("dot"));
    case FaultId::NormalNotTransformed:
    case FaultId::NormalNotNormalised: return facts.useOf(Role::Normal);
    case FaultId::NormalMatrixNoInverseTranspose:
    case FaultId::NormalMatrixFromModelOnly:
    case FaultId::NormalMatrixWrongOrder: return normalMatrix();
    case FaultId::LightNotInEyeSpace:
    case FaultId::LightTransformedTwice:
    case FaultId::LightTimesModel:
    case FaultId::LightAsDirection: return facts.useOf(Role::LightPosition);
    case FaultId::LightPositionAsL:
    case FaultId::LReversed:
    case FaultId::LNotNormalised: return lightDirection();
    case FaultId::VertexInObjectSpace:
    case FaultId::VertexInWorldSpace:
    case FaultId::VertexWithProjection:
    case FaultId::VertexAsDirection: return facts.vertexForLighting();
    case FaultId::NoAmbient:
    case FaultId::AmbientLightIgnored:
      return orElse(facts.useOf(Role::AmbientLight), orElse(facts.colourStartInLightingFunction(), output()));
    case FaultId::LambertAndPhongSummed:
    case FaultId::NoSpecular: return output();
    case FaultId::NegativeDiffuse: return orElse(facts.useOf(Role::MaterialDiffuse), facts.call("dot"));
    case FaultId::NoShininessZeroCheck:
    case FaultId::NoRDotVCheck:
    case FaultId::SpecularUsesDiffuseColour:
    case FaultId::BlinnPhong: return specular();
    // reflect(L, N): a reflect() line with no minus on it (reflect(-L, N) is right; its twin V reversed may be).
    case FaultId::ReflectWrongSign:
      return facts.lineWhere([](const Facts::Line& l) { return l.calls_("reflect") && !l.calls_("negate"); });
    case FaultId::VNotNormalised:
    case FaultId::VConstant:
      return orElse(facts.assign([](const std::string& n) { return directionName(n, 'v') && n != "vertex"; }),
                    specular());
    case FaultId::LightColourIgnored:
    case FaultId::LightColourAndAmbientSwapped: return orElse(facts.useOf(Role::LightColour), output());
    case FaultId::PositionWithoutProjection:
    case FaultId::PositionWithoutView:
    case FaultId::PositionWithoutModel:
    case FaultId::PositionWrongOrder:
    case FaultId::PositionViewModelSwapped:
      return facts.assign([](const std::string& n) { return n == "gl_position"; });
    case FaultId::PositionRowVector: {
      const std::optional<int> line = facts.assign([](const std::string& n) { return n == "gl_position"; });
      const bool rowVector = line && facts.lineWhere([&](const Facts::Line& l) {
                                       return l.line == *line && l.calls_("vector-times-matrix");
                                     });
      return rowVector ? line : std::nullopt;
    }

    // The error model's generated faults: the line whose expression holds the changed node.
    // An inverse without a transpose, or the other way round: only a line that shows it.
    case FaultId::NormalMatrixInverseOnly:
      return facts.lineWhere([](const Facts::Line& l) { return l.calls_("inverse") && !l.calls_("transpose"); });
    case FaultId::NormalMatrixTransposeOnly:
      return facts.lineWhere([](const Facts::Line& l) { return l.calls_("transpose") && !l.calls_("inverse"); });
    case FaultId::NormalMatrixFromViewOnly:
    case FaultId::NormalMatrixFromModelNoInverseTranspose: return normalMatrix();
    // A row-vector product or a minus only where the line has one.
    case FaultId::NormalRowVector: return facts.lineWith(Role::Normal, "vector-times-matrix");
    case FaultId::NormalReversed: return facts.lineWith(Role::Normal, "negate");
    case FaultId::LightRowVector: return facts.lineWith(Role::LightPosition, "vector-times-matrix");
    case FaultId::VertexRowVector: return facts.lineWith(Role::Position, "vector-times-matrix");
    case FaultId::LightTimesInverseView:
    case FaultId::LightTimesProjection: return facts.useOf(Role::LightPosition);
    case FaultId::VertexWrongOrder: return facts.vertexForLighting();
    case FaultId::AmbientUsesDiffuseMaterial: return facts.termLine("ambient", facts.name(Role::MaterialDiffuse));
    case FaultId::AmbientUsesSpecularMaterial: return facts.termLine("ambient", facts.name(Role::MaterialSpecular));
    case FaultId::AmbientWithoutMaterial:
    case FaultId::AmbientTimesLightColour: return facts.termLine("ambient", "");
    case FaultId::AmbientUsesLightColour:
      // No ambient light in sight: the line that multiplies matamb by the light colour with no dot() or pow().
      return facts.lineWhere([&](const Facts::Line& l) {
        return l.uses_(facts.name(Role::MaterialAmbient)) && l.uses_(facts.name(Role::LightColour)) &&
               !l.calls_("dot") && !l.calls_("pow");
      });
    case FaultId::DiffuseUsesAmbientMaterial: return facts.termLine("diffuse", facts.name(Role::MaterialAmbient));
    case FaultId::DiffuseUsesSpecularMaterial: return facts.termLine("diffuse", facts.name(Role::MaterialSpecular));
    case FaultId::DiffuseWithoutMaterial:
    case FaultId::DiffuseWithoutLightColour: return facts.termLine("diffuse", "");
    case FaultId::DiffuseReplacesAmbient: return facts.accumulating(facts.termLine("diffuse", ""));
    case FaultId::DiffuseUsesAmbientLight:
      return facts.lineWhere([&](const Facts::Line& l) {
        return l.uses_(facts.name(Role::AmbientLight)) && l.calls_("dot") && !l.calls_("pow");
      });
    case FaultId::SpecularUsesAmbientMaterial: return facts.termLine("specular", facts.name(Role::MaterialAmbient));
    case FaultId::SpecularWithoutMaterial:
    case FaultId::SpecularWithoutLightColour: return facts.termLine("specular", "");
    case FaultId::SpecularReplacesColour:
    case FaultId::SpecularReplacesLitColour:
    case FaultId::OnlySpecularTerm: return facts.accumulating(facts.termLine("specular", ""));
    case FaultId::SpecularTimesNDotL: return facts.termLine("specular", "");
    case FaultId::SpecularWithoutNDotLCheck: return std::nullopt;  // a condition left out has no line
    case FaultId::SpecularUsesAmbientLight: return facts.termLine("specular", facts.name(Role::AmbientLight));
    case FaultId::AmbientTwice: return facts.secondUse(facts.name(Role::AmbientLight));
    // abs() around a dot product: without pow() for the diffuse term, on the pow() line or not for the specular.
    case FaultId::DiffuseAbs:
      return facts.lineWhere([](const Facts::Line& l) { return l.calls_("abs") && l.calls_("dot") && !l.calls_("pow"); });
    case FaultId::SpecularAbs:
      return orElse(facts.lineWhere([](const Facts::Line& l) { return l.calls_("abs") && l.calls_("pow"); }),
                    facts.lineWhere([](const Facts::Line& l) { return l.calls_("abs") && l.calls_("dot"); }));
    case FaultId::DiffuseConditionInverted: return facts.conditionIn(facts.functionOf(Role::MaterialDiffuse));
    case FaultId::BackFacesBlack: return facts.blackReturn();
    case FaultId::PowArgumentsSwapped:
    case FaultId::PowArgumentsSwappedClamped:
    case FaultId::ExponentDoubled:
    case FaultId::ExponentHalved: return facts.call("pow");
    case FaultId::ExponentIgnored: return std::nullopt;  // the missing pow() has no line of its own
    // V = normalize(vertexSCO.xyz): V's line with no minus on it (its twin reflect(L, N) may be the mistake).
    case FaultId::VReversed: {
      const std::optional<int> line = facts.viewDirection();
      const bool negated = line && facts.lineWhere([&](const Facts::Line& l) { return l.line == *line && l.calls_("negate"); });
      return negated ? std::nullopt : line;
    }
  }
  return std::nullopt;
}

}  // namespace grader::diagnose
