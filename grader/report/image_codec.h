#pragma once
/// What the HTML report needs of OpenImageIO (comparing two pictures, encoding PNG), through grader_image.so,
/// a module loaded with dlopen when a command first needs pictures (image/image_module_abi.h says why). An
/// ImageCodec is the loaded module: made once per command, shared read-only by its threads.

#include <string>

#include "grader/core/result.h"
#include "grader/report/image/image_module_abi.h"
#include "grader/report/picture.h"

namespace grader::report {

/// OpenImageIO's comparison of two pictures of one size.
struct PictureComparison {
  double meanError = 0.0;  ///< mean absolute channel difference
  double rmsError = 0.0;
  double psnr = 0.0;       ///< dB; infinite when identical
  double maxError = 0.0;
  std::size_t pixelsOff = 0;  ///< pixels off by more than one 8-bit level in some channel
  std::size_t pixels = 0;
};

class ImageCodec {
 public:
  /// Loads the module at `modulePath`. Fails, saying what to do, when it is missing, unloadable or of
  /// another version.
  static Result<ImageCodec> load(const std::string& modulePath);
  /// Where the module is: $GRADER_IMAGE_MODULE, else grader_image.so beside the running executable.
  static std::string defaultModulePath();

  Result<PictureComparison> compare(const Picture& student, const Picture& reference) const;
  /// `picture` as PNG, 8 bits per channel.
  Result<std::string> encodePng(const Picture& picture) const;

 private:
  GraderImageCompareFn compare_ = nullptr;
  GraderImageEncodePngFn encode_ = nullptr;
};

/// A command's picture codec, or why it has none (the module could not be loaded).
using PictureCodec = Result<ImageCodec>;

}  // namespace grader::report
