#pragma once
/// A text file built into the binary at build time (cmake/GraderOptions.cmake: grader_embed_files).

#include <span>
#include <string_view>

namespace grader {

struct EmbeddedFile {
  std::string_view id;    ///< "lab-3.1-phong"
  std::string_view text;  ///< the file's whole content
};

}  // namespace grader
