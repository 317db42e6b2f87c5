#include "grader/core/version.h"

namespace grader {

std::string_view graderVersion() { return GRADER_VERSION; }

}  // namespace grader
