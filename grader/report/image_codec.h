#pragma once
/// What the HTML report needs of OpenImageIO (encoding PNG), through grader_image.so,
/// a module loaded with dlopen when a command first needs pictures (image/image_module_abi.h says why). An
/// ImageCodec is the loaded module: made once per command, shared read-only by its threads.

#include <string>

#include "grader/core/result.h"
#include "grader/report/image/image_module_abi.h"
#include "grader/report/picture.h"

namespace grader::report {

class ImageCodec {
 public:
  /// Loads the module at `modulePath`. Fails, saying what to do, when it is missing, unloadable or of
  /// another version.
  static Result<ImageCodec> load(const std::string& modulePath);
  /// Where the module is: $GRADER_IMAGE_MODULE, else grader_image.so beside the running executable.
  static std::string defaultModulePath();

  /// `picture` as PNG, 8 bits per channel.
  Result<std::string> encodePng(const Picture& picture) const;

 private:
  GraderImageEncodePngFn encode_ = nullptr;
};

/// A command's picture codec, or why it has none (the module could not be loaded).
using PictureCodec = Result<ImageCodec>;

}  // namespace grader::report
