// grader_image.so: OpenImageIO behind the C interface of image_module_abi.h, loaded by report/image_codec.cpp
// only when a picture is written.

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "grader/report/image/image_module_abi.h"

namespace {

/// OpenImageIO's algorithms on one thread: these pictures are small, and the batch already keeps every core
/// busy with one grading thread per worker.
constexpr int kThreads = 1;

int failWith(const std::string& message, char* error, size_t errorSize) {
  if (error != nullptr && errorSize > 0) {
    const size_t n = std::min(message.size(), errorSize - 1);
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
  }
  return 1;
}

OIIO::ImageBuf floatBuffer(int width, int height, const float* rgb) {
  OIIO::ImageBuf buffer(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  buffer.set_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, rgb);
  return buffer;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int grader_image_abi_version(void) { return kGraderImageAbiVersion; }

__attribute__((visibility("default"))) int grader_image_compare(int width, int height, const float* a, const float* b,
                                                                float threshold, GraderImageComparison* out,
                                                                char* error, size_t errorSize) {
  try {
    const OIIO::ImageBuf first = floatBuffer(width, height, a), second = floatBuffer(width, height, b);
    const OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(first, second, threshold, threshold, OIIO::ROI::All(), kThreads);
    // CompareResults::error is not reliably set by OpenImageIO 2.4 on success: a failed comparison shows as a
    // mean that is not a number (every pixel these pictures hold is finite).
    if (!std::isfinite(r.meanerror))
      return failWith("OpenImageIO could not compare the pictures: " + OIIO::geterror(), error, errorSize);
    *out = {r.meanerror, r.rms_error, r.PSNR, r.maxerror, static_cast<unsigned long long>(r.nfail)};
    return 0;
  } catch (const std::exception& e) {
    return failWith(std::string("OpenImageIO could not compare the pictures: ") + e.what(), error, errorSize);
  } catch (...) {
    return failWith("OpenImageIO could not compare the pictures", error, errorSize);
  }
}

__attribute__((visibility("default"))) int grader_image_encode_png(int width, int height, const unsigned char* rgb,
                                                                   int compressionLevel, GraderImageSink sink,
                                                                   void* context, char* error, size_t errorSize) {
  try {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("picture.png");
    if (!out) return failWith("OpenImageIO cannot write PNG: " + OIIO::geterror(), error, errorSize);
    out->set_ioproxy(&memory);
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", compressionLevel);
    if (!out->open("picture.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb) || !out->close())
      return failWith("OpenImageIO could not encode a PNG: " + out->geterror(), error, errorSize);
    sink(context, reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return 0;
  } catch (const std::exception& e) {
    return failWith(std::string("OpenImageIO could not encode a PNG: ") + e.what(), error, errorSize);
  } catch (...) {
    return failWith("OpenImageIO could not encode a PNG", error, errorSize);
  }
}

}  // extern "C"
