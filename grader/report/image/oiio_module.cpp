// grader_image.so: OpenImageIO behind the C interface of image_module_abi.h, loaded by report/image_codec.cpp
// only when a picture is written.

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "grader/report/image/image_module_abi.h"

namespace {

int failWith(const std::string& message, char* error, size_t errorSize) {
  if (error != nullptr && errorSize > 0) {
    const size_t n = std::min(message.size(), errorSize - 1);
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
  }
  return 1;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int grader_image_abi_version(void) { return kGraderImageAbiVersion; }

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
    // No row filter: libpng's default tries all five on every row, twice the time for the same size on these
    // pictures of flat shading (measured: 0.96 against 2.20 ms for 256 x 256 at level 1, 21.0 against 21.2 KB).
    spec.attribute("png:filter", 0x08);  // PNG_FILTER_NONE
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
