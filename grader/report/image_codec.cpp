#include "grader/report/image_codec.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace grader::report {
namespace {

/// The compression PNGs are written with: pictures of flat shading compress well even at the fastest level.
constexpr int kPngCompressionLevel = 1;

void appendTo(void* context, const char* data, std::size_t size) { static_cast<std::string*>(context)->append(data, size); }

}  // namespace

std::string ImageCodec::defaultModulePath() {
  if (const char* env = std::getenv("GRADER_IMAGE_MODULE"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ((ec ? std::filesystem::path(".") : self.parent_path()) / "grader_image.so").string();
}

Result<ImageCodec> ImageCodec::load(const std::string& modulePath) {
  const std::string what = "the picture module " + modulePath;
  const std::string hint = "install grader_image.so beside grader (or set $GRADER_IMAGE_MODULE)";
  // Never unloaded: OpenImageIO keeps threads and static state that must outlive every caller.
  void* handle = ::dlopen(modulePath.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    return fail("cannot load " + what + ": " + (why != nullptr ? why : "unknown error"), {}, hint);
  }
  const auto version = reinterpret_cast<GraderImageAbiVersionFn>(::dlsym(handle, "grader_image_abi_version"));
  ImageCodec codec;
  codec.encode_ = reinterpret_cast<GraderImageEncodePngFn>(::dlsym(handle, "grader_image_encode_png"));
  if (version == nullptr || codec.encode_ == nullptr)
    return fail(what + " is not grader_image.so (a function is missing)", {}, hint);
  if (version() != kGraderImageAbiVersion)
    return fail(what + " is of another grader version (interface " + std::to_string(version()) + ", this grader needs " +
                    std::to_string(kGraderImageAbiVersion) + ")",
                {}, hint);
  return codec;
}

Result<std::string> ImageCodec::encodePng(const Picture& picture) const {
  // 8-bit pixels converted here: OpenImageIO would convert floats on its thread pool, row by row.
  std::vector<unsigned char> pixels(picture.rgb.size());
  // std::lround of the float, exactly (x + 0.5 is exact in double for 0 <= x <= 255) without a libm call per
  // channel; NaN gives 0, as lround's LONG_MIN did.
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const float x = std::clamp(picture.rgb[i], 0.0f, 1.0f) * 255.0f;
    pixels[i] = x == x ? static_cast<unsigned char>(static_cast<double>(x) + 0.5) : 0;
  }
  std::string bytes;
  char error[512] = "";
  if (encode_(picture.width, picture.height, pixels.data(), kPngCompressionLevel, appendTo, &bytes, error,
              sizeof error) != 0)
    return fail(error);
  return bytes;
}

}  // namespace grader::report
