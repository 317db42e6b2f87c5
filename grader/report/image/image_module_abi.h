#pragma once
/// The C interface of grader_image.so, the module that holds OpenImageIO (image/oiio_module.cpp), which encodes
/// the HTML report's pictures as PNG. The grader
/// loads it only when it writes a picture (report/image_codec.h): linking OpenImageIO into the grader itself
/// would load its ~260 shared libraries in every process, about 300 ms before `grader check` could start.
/// Plain C types only, so that the module and the grader agree without sharing a C++ ABI; no exception crosses.

#include <stddef.h>

extern "C" {

/// Bumped whenever a declaration below changes: the loader refuses a module of another version.
inline constexpr int kGraderImageAbiVersion = 1;

/// Receives the encoded bytes, in pieces.
typedef void (*GraderImageSink)(void* context, const char* data, size_t size);

typedef int (*GraderImageAbiVersionFn)(void);
/// Encodes an 8-bit RGB picture as PNG into `sink`. Returns 0, or non-zero with `error` filled.
typedef int (*GraderImageEncodePngFn)(int width, int height, const unsigned char* rgb, int compressionLevel,
                                      GraderImageSink sink, void* context, char* error, size_t errorSize);

}  // extern "C"
