#include "grader/diagnose/constant_material.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace grader::diagnose {
namespace {

/// Scenarios and points the fit looks at: enough to pin 10 numbers down, few enough to stay cheap (the fit
/// runs only for shaders nothing else explains).
constexpr std::size_t kScenarios = 6;
constexpr std::size_t kPointsPerScenario = 1500;
constexpr double kLargestRms = 0.05;
constexpr double kNegligible = 0.02;    ///< a fitted material below -this is no material
constexpr double kLeastDiffuse = 0.02;  ///< a lit material has some diffuse colour

/// One point's term factors (the terms under a white material) and the student's colour there. The specular
/// factor for an exponent n is specular * base^(n - 1): the model's highlight pow(base, n) times the light,
/// shaded once at n = 1 and n = 2 (the ratio is the base), so the search over n shades nothing again.
struct Row {
  glm::dvec3 ambient, diffuse, specular, colour;
  double base = 0.0;
};

struct Fit {
  Material material;
  double squaredError = 0.0;
  std::size_t values = 0;
};

/// Least squares of colour = ka * ambient + kd * diffuse + ks * specular, per channel.
Fit fitMaterials(const std::vector<Row>& rows, double shininess) {
  Fit fit;
  fit.material.shininess = shininess;
  std::vector<double> highlight(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) highlight[i] = rows[i].base > 0.0 ? std::pow(rows[i].base, shininess - 1.0) : 0.0;
  for (int c = 0; c < 3; ++c) {
    glm::dmat3 ata(0.0);
    glm::dvec3 atb(0.0);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      const glm::dvec3 a(r.ambient[c], r.diffuse[c], r.specular[c] * highlight[i]);
      ata += glm::outerProduct(a, a);
      atb += a * r.colour[c];
    }
    // A term no point shows (no specular anywhere) has no material to find: a little ridge keeps it at 0.
    const double ridge = 1e-9 * (ata[0][0] + ata[1][1] + ata[2][2] + 1.0);
    for (int i = 0; i < 3; ++i) ata[i][i] += ridge;
    const glm::dvec3 k = glm::inverse(ata) * atb;
    fit.material.ambient[c] = k.x;
    fit.material.diffuse[c] = k.y;
    fit.material.specular[c] = k.z;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      const double e = k.x * r.ambient[c] + k.y * r.diffuse[c] + k.z * r.specular[c] * highlight[i] - r.colour[c];
      fit.squaredError += e * e;
    }
  }
  fit.values = rows.size() * 3;
  return fit;
}

}  // namespace

std::optional<Material> estimateConstantMaterial(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                                 const std::vector<VertexOutputs>& student,
                                                 const model::ReferenceSettings& correct) {
  if (scenarios.empty() || student.size() != scenarios.size()) return std::nullopt;
  const std::size_t points = scene.vertexCount();
  const std::size_t stride = std::max<std::size_t>(1, points / kPointsPerScenario);
  std::vector<std::size_t> chosen;
  const std::size_t step = std::max<std::size_t>(1, scenarios.size() / kScenarios);
  for (std::size_t s = 0; s < scenarios.size() && chosen.size() < kScenarios; s += step) chosen.push_back(s);
  for (const std::size_t s : chosen)
    for (const glm::dvec3& c : student[s].colour)
      if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return std::nullopt;

  std::vector<Row> rows;
  for (const std::size_t s : chosen) {
    Scenario one = scenarios[s], two = scenarios[s];
    for (ObjectPose& o : one.objects) o.material = {glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0), 1.0};
    for (ObjectPose& o : two.objects) o.material = {glm::dvec3(1.0), glm::dvec3(1.0), glm::dvec3(1.0), 2.0};
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const model::ObjectShader atOne(one.objects[o], one, correct), atTwo(two.objects[o], two, correct);
      const scene::Mesh& mesh = scene.objects[o].mesh;
      const std::size_t first = scene.firstVertex(o);
      for (std::size_t v = 0; v < mesh.positions.size(); v += stride) {
        const model::ShadedVertex t = atOne.shade(mesh, v), squared = atTwo.shade(mesh, v);
        const double largest = std::max({t.specular.x, t.specular.y, t.specular.z});
        const int c = largest == t.specular.x ? 0 : largest == t.specular.y ? 1 : 2;
        const double base = largest > 0.0 ? squared.specular[c] / t.specular[c] : 0.0;
        rows.push_back({t.ambient, t.diffuse, t.specular, student[s].colour[first + v], base});
      }
    }
  }
  const auto fitAt = [&](double shininess) { return fitMaterials(rows, shininess); };

  // The lab's exponents span 1 to 128 and beyond: a coarse search in log space, then a golden-section search
  // between the best one's neighbours.
  static constexpr std::array<double, 17> kGrid{1, 2, 3, 5, 8, 12, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128, 200};
  std::size_t best = 0;
  Fit bestFit = fitAt(kGrid[0]);
  for (std::size_t i = 1; i < kGrid.size(); ++i) {
    Fit f = fitAt(kGrid[i]);
    if (f.squaredError < bestFit.squaredError) bestFit = std::move(f), best = i;
  }
  double lo = std::log(kGrid[best == 0 ? 0 : best - 1]), hi = std::log(kGrid[std::min(best + 1, kGrid.size() - 1)]);
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
  Fit fa = fitAt(std::exp(a)), fb = fitAt(std::exp(b));
  for (int i = 0; i < 14; ++i) {
    if (fa.squaredError < fb.squaredError) {
      hi = b, b = a, fb = std::move(fa);
      a = hi - ratio * (hi - lo);
      fa = fitAt(std::exp(a));
    } else {
      lo = a, a = b, fa = std::move(fb);
      b = lo + ratio * (hi - lo);
      fb = fitAt(std::exp(b));
    }
  }
  for (Fit* f : {&fa, &fb})
    if (f->squaredError < bestFit.squaredError) bestFit = std::move(*f);
  const double rms = bestFit.values == 0 ? NAN : std::sqrt(bestFit.squaredError / static_cast<double>(bestFit.values));
  if (!(rms <= kLargestRms)) return std::nullopt;
  // A material, not any colour: no negative part, and a diffuse term (a black or flat colour is one too, and is
  // no lit material: another mistake, which the localisation describes better).
  const Material& m = bestFit.material;
  for (const glm::dvec3& k : {m.ambient, m.diffuse, m.specular})
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(k[c]) || k[c] < -kNegligible) return std::nullopt;
  if (std::max({m.diffuse.x, m.diffuse.y, m.diffuse.z}) < kLeastDiffuse) return std::nullopt;
  return m;
}

}  // namespace grader::diagnose
