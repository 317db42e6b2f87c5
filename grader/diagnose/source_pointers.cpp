#include "grader/diagnose/source_pointers.h"

#include <algorithm>
#include <cctype>
#include <functional>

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

 private:
  const SourceFacts& facts_;
  const bind::Binding& binding_;
};

std::optional<int> orElse(std::optional<int> a, std::optional<int> b) { return a ? a : b; }

/// Short names students give direction vectors: L, Lsco, LSCO, l, lightDir (for "l") or V, v, Vsco (for "v").
bool directionName(const std::string& lowerName, char initial) {
  if (lowerName.empty() || lowerName[0] != initial) return false;
  return lowerName.size() <= 5 || lowerName.find("dir") != std::string::npos;
}

}  // namespace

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
    case FaultId::ReflectWrongSign: return orElse(facts.call("reflect"), specular());
    case FaultId::VNotNormalised:
    case FaultId::VConstant:
      return orElse(facts.assign([](const std::string& n) { return directionName(n, 'v') && n != "vertex"; }),
                    specular());
    case FaultId::LightColourIgnored:
    case FaultId::LightColourAndAmbientSwapped: return orElse(facts.useOf(Role::LightColour), output());
    case FaultId::PositionWithoutProjection:
    case FaultId::PositionWithoutView:
    case FaultId::PositionWithoutModel:
      return facts.assign([](const std::string& n) { return n == "gl_position"; });
  }
  return std::nullopt;
}

}  // namespace grader::diagnose
