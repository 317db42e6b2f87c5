#include "grader/diagnose/localise.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "grader/diagnose/terms.h"

namespace grader::diagnose {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Least-squares scale k of `actual` ≈ k · `expected` over the listed vertices, and the share of the term left
/// unexplained by it.
std::pair<double, double> fitScale(const IsolatedTerms::Term& t, const std::vector<std::size_t>& vertices) {
  double ae = 0.0, ee = 0.0;
  for (std::size_t v : vertices) {
    ae += glm::dot(t.student[v], t.reference[v]);
    ee += glm::dot(t.reference[v], t.reference[v]);
  }
  if (ee <= 0.0) return {1.0, 1.0};
  const double k = ae / ee;
  double left = 0.0, size = 0.0;
  for (std::size_t v : vertices) {
    const glm::dvec3 r = t.student[v] - k * t.reference[v];
    left += glm::dot(r, r);
    size += glm::dot(k * t.reference[v], k * t.reference[v]);
  }
  return {k, size > 0.0 ? std::sqrt(left / size) : 1.0};
}

/// Vertices where both values are finite and the reference's term is lit (over 1 % of the largest).
std::vector<std::size_t> litVertices(const IsolatedTerms::Term& t) {
  double peak = 0.0;
  for (std::size_t v = 0; v < t.reference.size(); ++v)
    if (finite(t.reference[v])) peak = std::max(peak, glm::length(t.reference[v]));
  std::vector<std::size_t> out;
  for (std::size_t v = 0; v < t.reference.size(); ++v)
    if (finite(t.student[v]) && finite(t.reference[v]) && glm::length(t.reference[v]) > 0.01 * peak && peak > 0.0)
      out.push_back(v);
  return out;
}

/// Vertices above a twentieth of the peak, the student's count over the reference's.
double widthRatio(const IsolatedTerms::Term& t) {
  const auto count = [](const std::vector<glm::dvec3>& values) {
    double peak = 0.0;
    for (const glm::dvec3& c : values)
      if (finite(c)) peak = std::max(peak, glm::length(c));
    std::size_t n = 0;
    for (const glm::dvec3& c : values) n += finite(c) && peak > 0.0 && glm::length(c) > peak / 20.0 ? 1 : 0;
    return n;
  };
  const std::size_t reference = count(t.reference);
  return reference == 0 ? 0.0 : static_cast<double>(count(t.student)) / static_cast<double>(reference);
}

/// The scale fitted on the weaker half of the lit vertices over the scale on the stronger half.
double falloffRatio(const IsolatedTerms::Term& t, std::vector<std::size_t> lit) {
  if (lit.size() < 8) return 1.0;
  std::sort(lit.begin(), lit.end(),
            [&](std::size_t a, std::size_t b) { return glm::length(t.reference[a]) < glm::length(t.reference[b]); });
  const std::vector<std::size_t> weak(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(lit.size() / 2));
  const std::vector<std::size_t> strong(lit.begin() + static_cast<std::ptrdiff_t>(lit.size() / 2), lit.end());
  const double kStrong = fitScale(t, strong).first;
  return kStrong == 0.0 ? 1.0 : fitScale(t, weak).first / kStrong;
}

struct Words {
  std::array<const char*, 3> term;  ///< ambient, diffuse, specular
  const char* stronger;             ///< {term} {factor}
  const char* weaker;               ///< {term} {percent}
  const char* twice;
  const char* times;                ///< {factor}
  const char* wider;                ///< {factor}
  const char* narrower;             ///< {factor}
  const char* fadesFaster;          ///< {term}
  const char* fadesSlower;          ///< {term}
  const char* other;                ///< {term} {percent}
  const char* scenarios;            ///< {list}
  const char* many;                 ///< {count} {of} {first names}
};

const Words& words(Language language) {
  static constexpr std::array<Words, kLanguageCount> kWords{{
      {{"ambient", "diffuse", "specular"},
       "Your {} term is {} as strong as expected.",
       "Your {} term is only about {}% of what is expected.",
       "about twice",
       "about {:.1f} times",
       "Your specular highlight is about {:.1f} times as wide as expected.",
       "Your specular highlight is about {:.1f} times narrower than expected.",
       "Your {} term fades towards the edge of the lit side faster than expected.",
       "Your {} term fades towards the edge of the lit side more slowly than expected.",
       "Your {} term does not match the expected one (it agrees on {}% of the vertices).",
       "It shows in the scenarios {}.",
       "It shows in {} of the {} scenarios ({}, ...)."},
      {{"ambient", "difús", "especular"},
       "El teu terme {} és {} més fort del que s'espera.",
       "El teu terme {} és només un {}% del que s'espera.",
       "unes dues vegades",
       "unes {:.1f} vegades",
       "El teu reflex especular és unes {:.1f} vegades més ample del que s'espera.",
       "El teu reflex especular és unes {:.1f} vegades més estret del que s'espera.",
       "El teu terme {} s'apaga cap a la vora de la part il·luminada més de pressa del que s'espera.",
       "El teu terme {} s'apaga cap a la vora de la part il·luminada més a poc a poc del que s'espera.",
       "El teu terme {} no coincideix amb l'esperat (coincideix en un {}% dels vèrtexs).",
       "Es veu als escenaris {}.",
       "Es veu a {} dels {} escenaris ({}, ...)."},
      {{"ambiental", "difuso", "especular"},
       "Tu término {} es {} más fuerte de lo esperado.",
       "Tu término {} es solo un {}% de lo esperado.",
       "unas dos veces",
       "unas {:.1f} veces",
       "Tu brillo especular es unas {:.1f} veces más ancho de lo esperado.",
       "Tu brillo especular es unas {:.1f} veces más estrecho de lo esperado.",
       "Tu término {} se apaga hacia el borde de la parte iluminada más deprisa de lo esperado.",
       "Tu término {} se apaga hacia el borde de la parte iluminada más despacio de lo esperado.",
       "Tu término {} no coincide con el esperado (coincide en un {}% de los vértices).",
       "Se ve en los escenarios {}.",
       "Se ve en {} de los {} escenarios ({}, ...)."},
  }};
  return kWords[static_cast<std::size_t>(language)];
}

std::size_t termIndex(const std::string& term) { return term == "ambient" ? 0 : term == "diffuse" ? 1 : 2; }

}  // namespace

std::optional<Localisation> localise(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                     const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                                     const std::vector<TermCheck>& terms,
                                     std::vector<std::string> mismatchingScenarios) {
  const std::optional<IsolatedTerms> isolated = isolateTerms(scene, scenarios, student, correct);
  if (!isolated) return std::nullopt;
  Localisation out;
  out.scenarios = std::move(mismatchingScenarios);
  out.scenariosChecked = scenarios.size();
  for (const TermCheck& check : terms) {
    if (check.verdict != TermVerdict::Wrong) continue;
    const IsolatedTerms::Term& t = check.term == "ambient"   ? isolated->ambient
                                   : check.term == "diffuse" ? isolated->diffuse
                                                             : isolated->specular;
    if (t.reference.empty()) continue;
    TermMismatch m;
    m.term = check.term;
    m.shareWithin = check.shareWithin;
    const std::vector<std::size_t> lit = litVertices(t);
    const auto [k, left] = fitScale(t, lit);
    m.strength = k;
    m.isScale = left < 0.1;
    if (check.term == "specular") m.width = widthRatio(t);
    if (check.term == "diffuse") m.falloff = falloffRatio(t, lit);
    out.terms.push_back(std::move(m));
  }
  if (out.terms.empty()) return std::nullopt;
  return out;
}

std::string describe(const Localisation& localisation, Language language) {
  const Words& w = words(language);
  std::string out;
  const auto add = [&](const std::string& sentence) { out += (out.empty() ? "" : " ") + sentence; };
  for (const TermMismatch& m : localisation.terms) {
    const char* term = w.term[termIndex(m.term)];
    if (m.isScale && m.strength > 1.15) {
      const std::string factor = std::abs(m.strength - 2.0) < 0.15 ? std::string(w.twice)
                                                                   : fmt::format(fmt::runtime(w.times), m.strength);
      add(fmt::format(fmt::runtime(w.stronger), term, factor));
    } else if (m.isScale && m.strength < 0.87 && m.strength > 0.0) {
      add(fmt::format(fmt::runtime(w.weaker), term, static_cast<int>(std::lround(m.strength * 100.0))));
    } else if (m.term == "specular" && m.width > 1.25) {
      add(fmt::format(fmt::runtime(w.wider), m.width));
    } else if (m.term == "specular" && m.width > 0.0 && m.width < 0.8) {
      add(fmt::format(fmt::runtime(w.narrower), 1.0 / m.width));
    } else if (m.term == "diffuse" && m.falloff < 0.85) {
      add(fmt::format(fmt::runtime(w.fadesFaster), term));
    } else if (m.term == "diffuse" && m.falloff > 1.15) {
      add(fmt::format(fmt::runtime(w.fadesSlower), term));
    } else {
      add(fmt::format(fmt::runtime(w.other), term, static_cast<int>(std::lround(m.shareWithin * 100.0))));
    }
  }
  if (!localisation.scenarios.empty()) {
    // A few scenarios by name; many as a count with the first few.
    constexpr std::size_t kNamed = 4;
    std::string list;
    for (std::size_t i = 0; i < localisation.scenarios.size() && i < kNamed; ++i)
      list += (list.empty() ? "" : ", ") + localisation.scenarios[i];
    if (localisation.scenarios.size() > kNamed)
      add(fmt::format(fmt::runtime(w.many), localisation.scenarios.size(), localisation.scenariosChecked, list));
    else
      add(fmt::format(fmt::runtime(w.scenarios), list));
  }
  return out;
}

}  // namespace grader::diagnose
