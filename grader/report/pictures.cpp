#include "grader/report/pictures.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <cmath>
#include <limits>

#include "grader/model/lighting_model.h"
#include "grader/scene/fragment_samples.h"

namespace grader::report {
namespace {

bool finite(const glm::dvec3& c) { return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z); }
bool finite(const glm::dvec4& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w); }

/// One vertex on the screen: pixel coordinates, depth in [0,1] when inside the view volume, 1/w for
/// perspective-correct interpolation.
struct ScreenVertex {
  double x = 0.0, y = 0.0, depth = 0.0, inverseW = 0.0;
  glm::dvec3 colour{0.0};
  bool colourFinite = true;
};

}  // namespace

Picture drawOutputs(const scene::HarnessScene& scene, const VertexOutputs& outputs, int width, int height) {
  Picture picture{width, height, {}};
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  picture.rgb.resize(pixels * 3);
  for (std::size_t p = 0; p < pixels; ++p) std::copy(kPictureBackground, kPictureBackground + 3, picture.rgb.begin() + static_cast<std::ptrdiff_t>(3 * p));
  std::vector<double> depthBuffer(pixels, std::numeric_limits<double>::infinity());

  const auto toScreen = [&](std::size_t v, ScreenVertex& out) {
    const glm::dvec4& clip = outputs.clipPosition[v];
    if (!finite(clip) || clip.w <= 1e-9) return false;
    out.inverseW = 1.0 / clip.w;
    out.x = (clip.x * out.inverseW * 0.5 + 0.5) * width;
    out.y = (0.5 - clip.y * out.inverseW * 0.5) * height;  // rows top to bottom
    out.depth = clip.z * out.inverseW * 0.5 + 0.5;
    out.colour = outputs.colour[v];
    out.colourFinite = finite(out.colour);
    return true;
  };

  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const std::size_t first = scene.firstVertex(o);
    const std::vector<std::uint32_t>& triangles = scene.objects[o].mesh.triangles;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
      ScreenVertex v[3];
      bool visible = true;
      for (int k = 0; k < 3; ++k) visible = visible && toScreen(first + triangles[t + static_cast<std::size_t>(k)], v[k]);
      if (!visible) continue;
      const double area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
      if (std::abs(area) < 1e-12) continue;
      const bool anyNonFinite = !v[0].colourFinite || !v[1].colourFinite || !v[2].colourFinite;
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({v[0].x, v[1].x, v[2].x}))));
      const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({v[0].x, v[1].x, v[2].x}))));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({v[0].y, v[1].y, v[2].y}))));
      const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({v[0].y, v[1].y, v[2].y}))));
      // Barycentric weights of pixel centres (both windings: the harness draws without culling), stepped
      // along each row.
      const double dw0 = (v[1].y - v[2].y) / area, dw1 = (v[2].y - v[0].y) / area;
      for (int y = y0; y <= y1; ++y) {
        const double px0 = x0 + 0.5, py = y + 0.5;
        double w0 = ((v[1].x - px0) * (v[2].y - py) - (v[2].x - px0) * (v[1].y - py)) / area;
        double w1 = ((v[2].x - px0) * (v[0].y - py) - (v[0].x - px0) * (v[2].y - py)) / area;
        for (int x = x0; x <= x1; ++x, w0 += dw0, w1 += dw1) {
          const double w2 = 1.0 - w0 - w1;
          if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
          const double depth = w0 * v[0].depth + w1 * v[1].depth + w2 * v[2].depth;
          if (depth < 0.0 || depth > 1.0) continue;  // outside the near and far planes
          const std::size_t index = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
          if (depth >= depthBuffer[index]) continue;
          depthBuffer[index] = depth;
          float* pixel = &picture.rgb[3 * index];
          if (anyNonFinite) {
            std::copy(kNonFiniteColour, kNonFiniteColour + 3, pixel);
            continue;
          }
          const double p0 = w0 * v[0].inverseW, p1 = w1 * v[1].inverseW, p2 = w2 * v[2].inverseW;
          const glm::dvec3 colour = (p0 * v[0].colour + p1 * v[1].colour + p2 * v[2].colour) / (p0 + p1 + p2);
          for (int c = 0; c < 3; ++c) pixel[c] = static_cast<float>(std::clamp(colour[c], 0.0, 1.0));
        }
      }
    }
  }
  return picture;
}

PictureComparison comparePictures(const Picture& student, const Picture& reference) {
  PictureComparison c;
  c.pixels = static_cast<std::size_t>(student.width) * static_cast<std::size_t>(student.height);
  if (student.width != reference.width || student.height != reference.height || student.rgb.size() != reference.rgb.size()) {
    c.meanError = c.rmsError = c.maxError = 1.0;
    c.pixelsOff = c.pixels;
    return c;
  }
  constexpr float kOneLevel = 1.0f / 255.0f;
  double sum = 0.0, squares = 0.0;
  for (std::size_t p = 0; p + 2 < student.rgb.size(); p += 3) {
    bool off = false;
    for (std::size_t k = 0; k < 3; ++k) {
      const float d = std::abs(student.rgb[p + k] - reference.rgb[p + k]);
      sum += d;
      squares += static_cast<double>(d) * d;
      c.maxError = std::max(c.maxError, static_cast<double>(d));
      off = off || d > kOneLevel;
    }
    c.pixelsOff += off ? 1 : 0;
  }
  const double channels = static_cast<double>(std::max<std::size_t>(1, student.rgb.size()));
  c.meanError = sum / channels;
  c.rmsError = std::sqrt(squares / channels);
  c.psnr = c.rmsError > 0.0 ? 20.0 * std::log10(1.0 / c.rmsError) : std::numeric_limits<double>::infinity();
  return c;
}

Picture heatMap(const Picture& student, const Picture& reference) {
  // The "inferno" colour map (perceptually uniform, readable in grey and by colour-blind people), as knots
  // every eighth of the way from 0 to 1, interpolated linearly.
  static constexpr float kInferno[9][3] = {{0.001f, 0.000f, 0.014f}, {0.133f, 0.047f, 0.316f}, {0.341f, 0.062f, 0.429f},
                                           {0.533f, 0.134f, 0.416f}, {0.735f, 0.216f, 0.330f}, {0.902f, 0.354f, 0.204f},
                                           {0.978f, 0.557f, 0.035f}, {0.962f, 0.788f, 0.175f}, {0.988f, 0.998f, 0.645f}};
  Picture out{student.width, student.height, std::vector<float>(student.rgb.size())};
  for (std::size_t p = 0; p + 2 < student.rgb.size(); p += 3) {
    float largest = 0.0f;
    for (std::size_t c = 0; c < 3; ++c) largest = std::max(largest, std::abs(student.rgb[p + c] - reference.rgb[p + c]));
    const float t = std::min(1.0f, largest / static_cast<float>(kHeatMapFullScale)) * 8.0f;
    const auto knot = std::min<std::size_t>(7, static_cast<std::size_t>(t));
    const float f = t - static_cast<float>(knot);
    for (std::size_t c = 0; c < 3; ++c) out.rgb[p + c] = kInferno[knot][c] + f * (kInferno[knot + 1][c] - kInferno[knot][c]);
  }
  return out;
}

PixelPictures drawPixelPictures(const scene::HarnessScene& harnessScene, const Scenario& scenario,
                                const model::ReferenceSettings& reference, const PixelPicture& drawn) {
  const std::size_t pixels = drawn.pixels();
  PixelPictures out{{drawn.size, drawn.size, {}}, {drawn.size, drawn.size, {}}};
  out.student.rgb.resize(3 * pixels);
  out.reference.rgb.resize(3 * pixels);
  // Each object's surface points, in pixel order; where[p] is pixel p's object and index among them.
  std::vector<std::vector<scene::SurfacePoint>> points(harnessScene.objects.size());
  std::vector<std::pair<int, std::size_t>> where(pixels, {-1, 0});
  const bool sized = drawn.surface.size() == 4 * pixels && drawn.colour.size() == 3 * pixels;
  for (std::size_t p = 0; sized && p < pixels; ++p) {
    const float* s = &drawn.surface[4 * p];
    // What the surface pass wrote: an object of the scene and one of its triangles, else no surface.
    if (!std::isfinite(s[0]) || !std::isfinite(s[1]) || !std::isfinite(s[2]) || !std::isfinite(s[3])) continue;
    const double object = std::round(s[3]), triangle = std::round(s[2]);
    if (object < 0.0 || object >= static_cast<double>(points.size())) continue;
    const auto o = static_cast<std::size_t>(object);
    if (triangle < 0.0 || triangle >= static_cast<double>(harnessScene.objects[o].mesh.triangles.size() / 3)) continue;
    const glm::dvec3 weights(1.0 - s[0] - s[1], s[0], s[1]);
    where[p] = {static_cast<int>(o), points[o].size()};
    points[o].push_back({static_cast<std::uint32_t>(triangle), weights});
  }
  const scene::HarnessScene samples = scene::samplesAt(harnessScene, points);
  const VertexOutputs expected = model::evaluateScenario(samples, scenario, reference);
  for (std::size_t p = 0; p < pixels; ++p) {
    float* student = &out.student.rgb[3 * p];
    float* ref = &out.reference.rgb[3 * p];
    const auto [object, index] = where[p];
    if (object < 0 || index >= samples.objects[static_cast<std::size_t>(object)].mesh.positions.size()) {
      std::copy(kPictureBackground, kPictureBackground + 3, student);
      std::copy(kPictureBackground, kPictureBackground + 3, ref);
      continue;
    }
    const glm::dvec3 colour(drawn.colour[3 * p], drawn.colour[3 * p + 1], drawn.colour[3 * p + 2]);
    if (finite(colour)) {
      for (int c = 0; c < 3; ++c) student[c] = static_cast<float>(std::clamp(colour[c], 0.0, 1.0));
    } else {
      std::copy(kNonFiniteColour, kNonFiniteColour + 3, student);
    }
    const glm::dvec3& r = expected.colour[samples.firstVertex(static_cast<std::size_t>(object)) + index];
    for (int c = 0; c < 3; ++c) ref[c] = static_cast<float>(std::clamp(r[c], 0.0, 1.0));
  }
  return out;
}

/// What the students of one command share (PictureMaker).
struct PictureMaker::Shared {
  /// The reference's picture of one scenario at one size, drawn from these expected outputs.
  struct Reference {
    std::string scenarioId;
    int size = 0;
    VertexOutputs expected;
    Picture picture;
    std::string png;
    PictureComparison identical;  ///< the picture compared with itself
  };
  /// Enough for every scenario a report shows under a few references; the oldest goes first.
  static constexpr std::size_t kMaxReferences = 64;

  std::mutex mutex;
  std::vector<std::shared_ptr<const Reference>> references;
  std::map<std::pair<int, int>, std::string> blankDifference;  ///< the PNG of heatMap(p, p), by size
};

namespace {

bool sameOutputs(const VertexOutputs& a, const VertexOutputs& b) {
  return a.colour.size() == b.colour.size() && a.clipPosition.size() == b.clipPosition.size() &&
         std::memcmp(a.colour.data(), b.colour.data(), a.colour.size() * sizeof a.colour[0]) == 0 &&
         std::memcmp(a.clipPosition.data(), b.clipPosition.data(), a.clipPosition.size() * sizeof a.clipPosition[0]) == 0;
}

/// The pictures of one chosen scenario; `shared` (may be null) holds what students have in common.
Result<std::optional<ScenarioPictures>> scenarioPictures(const ImageCodec& codec, const pipeline::GradingSetup& setup,
                                                         const pipeline::SubmissionResult& result,
                                                         const pipeline::PictureChoice& choice, int size,
                                                         PictureMaker::Shared* shared) {
  const Scenario& scenario = setup.scenarios[choice.scenario];
  ScenarioPictures p;
  p.scenarioId = scenario.id;
  p.description = scenario.description;
  p.why = choice.why;
  std::shared_ptr<const PictureMaker::Shared::Reference> reference;
  Picture student, ownReference;  // the reference's picture is the shared one's when there is one
  if (setup.rubric.perFragment()) {
    // The fragment path's outputs are at sample points, not a mesh's vertices: its pictures are the GL's, and
    // its reference is evaluated at each student's own surface points (nothing to share).
    const auto drawn = std::find_if(result.pixelPictures.begin(), result.pixelPictures.end(),
                                    [&](const PixelPicture& d) { return d.scenarioId == scenario.id; });
    if (drawn == result.pixelPictures.end()) return std::optional<ScenarioPictures>();
    PixelPictures both = drawPixelPictures(setup.harnessScene, scenario, *result.reference, *drawn);
    student = std::move(both.student);
    ownReference = std::move(both.reference);
  } else {
    VertexOutputs expected = model::evaluateScenario(setup.scene, scenario, *result.reference);
    if (shared != nullptr) {
      const std::lock_guard<std::mutex> lock(shared->mutex);
      for (const auto& r : shared->references)
        if (r->scenarioId == scenario.id && r->size == size && sameOutputs(r->expected, expected)) reference = r;
    }
    if (reference == nullptr) {
      auto made = std::make_shared<PictureMaker::Shared::Reference>();
      made->scenarioId = scenario.id;
      made->size = size;
      made->picture = drawOutputs(setup.scene, expected, size, size);
      made->expected = std::move(expected);
      Result<std::string> png = codec.encodePng(made->picture);
      if (!png) return png.failure();
      made->png = std::move(*png);
      made->identical = comparePictures(made->picture, made->picture);
      reference = made;
      if (shared != nullptr) {
        const std::lock_guard<std::mutex> lock(shared->mutex);
        if (shared->references.size() >= PictureMaker::Shared::kMaxReferences)
          shared->references.erase(shared->references.begin());
        shared->references.push_back(reference);
      }
    }
    student = drawOutputs(setup.scene, result.outputs[choice.scenario], size, size);
    p.referencePng = reference->png;
  }
  const Picture& referencePicture = reference != nullptr ? reference->picture : ownReference;
  p.width = student.width;
  p.height = student.height;
  if (reference != nullptr && student.rgb == referencePicture.rgb) {
    // The student's picture is the reference's, pixel for pixel: its PNG, its comparison, a blank difference
    // (made once a size).
    p.studentPng = reference->png;
    p.comparison = reference->identical;
    const std::pair<int, int> key{student.width, student.height};
    if (shared != nullptr) {
      const std::lock_guard<std::mutex> lock(shared->mutex);
      if (const auto found = shared->blankDifference.find(key); found != shared->blankDifference.end())
        p.differencePng = found->second;
    }
    if (p.differencePng.empty()) {
      Result<std::string> png = codec.encodePng(heatMap(student, referencePicture));
      if (!png) return png.failure();
      p.differencePng = std::move(*png);
      if (shared != nullptr) {
        const std::lock_guard<std::mutex> lock(shared->mutex);
        shared->blankDifference.emplace(key, p.differencePng);
      }
    }
    return std::optional<ScenarioPictures>(std::move(p));
  }
  p.comparison = comparePictures(student, referencePicture);
  const Picture difference = heatMap(student, referencePicture);
  for (auto [picture, png] : {std::pair<const Picture*, std::string*>{&student, &p.studentPng},
                              std::pair<const Picture*, std::string*>{&referencePicture, &p.referencePng},
                              std::pair<const Picture*, std::string*>{&difference, &p.differencePng}}) {
    if (!png->empty()) continue;  // the shared reference's
    Result<std::string> encoded = codec.encodePng(*picture);
    if (!encoded) return encoded.failure();
    *png = std::move(*encoded);
  }
  return std::optional<ScenarioPictures>(std::move(p));
}

Result<std::vector<ScenarioPictures>> picturesOf(const ImageCodec& codec, const pipeline::GradingSetup& setup,
                                                 const pipeline::SubmissionResult& result, int size, std::size_t limit,
                                                 PictureMaker::Shared* shared) {
  std::vector<ScenarioPictures> pictures;
  for (const pipeline::PictureChoice& choice : pipeline::pictureChoices(setup, result, limit)) {
    Result<std::optional<ScenarioPictures>> made = scenarioPictures(codec, setup, result, choice, size, shared);
    if (!made) return made.failure();
    if (*made) pictures.push_back(std::move(**made));
  }
  return pictures;
}

}  // namespace

Result<std::vector<ScenarioPictures>> makePictures(const ImageCodec& codec, const pipeline::GradingSetup& setup,
                                                   const pipeline::SubmissionResult& result, int size,
                                                   std::size_t limit) {
  return picturesOf(codec, setup, result, size, limit, nullptr);
}

namespace {

std::shared_future<PictureCodec> ready(PictureCodec codec) {
  std::promise<PictureCodec> promise;
  promise.set_value(std::move(codec));
  return promise.get_future().share();
}

}  // namespace

PictureMaker::PictureMaker(PictureCodec codec) : PictureMaker(ready(std::move(codec))) {}

PictureMaker::PictureMaker(std::shared_future<PictureCodec> loading)
    : codec_(std::move(loading)), shared_(std::make_unique<Shared>()) {}

PictureMaker::~PictureMaker() = default;

Result<std::vector<ScenarioPictures>> PictureMaker::make(const pipeline::GradingSetup& setup,
                                                         const pipeline::SubmissionResult& result) const {
  const PictureCodec& codec = codec_.get();
  if (!codec) return codec.failure();
  return picturesOf(*codec, setup, result, pipeline::kPictureSize, 3, shared_.get());
}

}  // namespace grader::report
