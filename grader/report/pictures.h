#pragma once
/// Pictures for reports: the student's shading and the reference's side by side, with a difference heat map,
/// for the scenarios that matter. Both pictures are drawn the same way from per-vertex outputs (the student's
/// as OSMesa captured them, the reference's from the CPU model): the harness's fragment shader only passes
/// the per-vertex colour on, so triangles with perspective-correct Gouraud interpolation and a depth test are
/// exactly what it shows, and a difference in the heat map comes from the shaders alone, never from two
/// rasterisers. No GL here: this runs in the grader process. Images are compared and encoded by an ImageCodec.

#include <cstddef>
#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "grader/core/pixel_picture.h"
#include "grader/core/result.h"
#include "grader/core/vertex_outputs.h"
#include "grader/model/lighting_model.h"
#include "grader/pipeline/grade_submission.h"
#include "grader/pipeline/pictures.h"
#include "grader/report/image_codec.h"
#include "grader/report/picture.h"
#include "grader/scene/harness_scene.h"

namespace grader::report {

/// Draws `outputs` (clip positions and colours of every vertex of `scene`, in scene order): each object's
/// triangles, clipped to the view volume per pixel, depth-tested, colours interpolated perspective-correctly
/// then clamped to [0,1] as a framebuffer stores them. Triangles with a vertex at or behind the eye (w <= 0)
/// or a non-finite position are left out; a non-finite colour is drawn in kNonFiniteColour.
Picture drawOutputs(const scene::HarnessScene& scene, const VertexOutputs& outputs, int width, int height);

/// How two pictures of one size differ, over every channel of every pixel.
struct PictureComparison {
  double meanError = 0.0;  ///< mean absolute channel difference
  double rmsError = 0.0;
  double psnr = 0.0;       ///< dB (peak 1); infinite when identical
  double maxError = 0.0;
  std::size_t pixelsOff = 0;  ///< pixels off by more than one 8-bit level in some channel
  std::size_t pixels = 0;
};
/// Pictures of different sizes compare as entirely different (every pixel off, errors of 1).
PictureComparison comparePictures(const Picture& student, const Picture& reference);

/// Where the pictures differ: the largest channel difference per pixel, through the "inferno" colour map
/// (black: equal), scaled so that a difference of kHeatMapFullScale or more is the brightest colour.
inline constexpr double kHeatMapFullScale = 0.25;
Picture heatMap(const Picture& student, const Picture& reference);

/// One scenario's pictures.
struct ScenarioPictures {
  std::string scenarioId;
  std::string description;  ///< the scenario in words ("camera orbited 60 degrees around the scene")
  std::string why;          ///< why it is shown ("worst case of 'specular'", "a reference view")
  int width = 0, height = 0;  ///< of the three pictures (the same size)
  PictureComparison comparison;
  /// The student's picture, the reference's and their difference, encoded: only these are kept (a class's
  /// pages need no pixels once they are written).
  std::string studentPng, referencePng, differencePng;
};

/// The fragment path's pictures of one scenario from what the GL drew (core/pixel_picture.h): the student's
/// colours as the framebuffer shows them, and the reference evaluated by the CPU model at each pixel's surface
/// point (triangle and weights), so both show the same pixels of the same surfaces. Pixels with no surface are
/// the background in both.
struct PixelPictures {
  Picture student;
  Picture reference;
};
PixelPictures drawPixelPictures(const scene::HarnessScene& harnessScene, const Scenario& scenario,
                                const model::ReferenceSettings& reference, const PixelPicture& drawn);

/// The pictures worth showing for `result` (a shader that ran), pipeline::pictureChoices(): on the vertex path
/// drawn from its outputs, on the fragment path from result.pixelPictures; compared and encoded as PNG by
/// `codec`. Empty when the shader did not run; a failure when a picture could not be compared or encoded.
Result<std::vector<ScenarioPictures>> makePictures(const ImageCodec& codec, const pipeline::GradingSetup& setup,
                                                   const pipeline::SubmissionResult& result,
                                                   int size = pipeline::kPictureSize, std::size_t limit = 3);

/// makePictures for every student of a command, sharing what their pictures have in common: on the vertex
/// path the reference's picture and PNG of a scenario (the same for every student graded with the same
/// reference), a student's PNG when their picture is the reference's pixel for pixel, and the difference of
/// two equal pictures. Thread-safe; the pictures are those makePictures makes, byte for byte.
class PictureMaker {
 public:
  explicit PictureMaker(PictureCodec codec);
  /// With the codec being loaded (ImageCodec::load on a thread of its own, started by the caller): the first
  /// picture waits for it, so a command's grading goes on while OpenImageIO's libraries load.
  explicit PictureMaker(std::shared_future<PictureCodec> loading);
  ~PictureMaker();
  PictureMaker(const PictureMaker&) = delete;
  PictureMaker& operator=(const PictureMaker&) = delete;

  /// The codec, or why there is none (waits for it to be loaded).
  const PictureCodec& codec() const { return codec_.get(); }
  /// makePictures(codec, setup, result) with what students share; the codec's failure when there is none.
  Result<std::vector<ScenarioPictures>> make(const pipeline::GradingSetup& setup,
                                             const pipeline::SubmissionResult& result) const;

  struct Shared;  ///< what students share (pictures.cpp)

 private:
  std::shared_future<PictureCodec> codec_;
  std::unique_ptr<Shared> shared_;
};

}  // namespace grader::report
