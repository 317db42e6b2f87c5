#include "grader/core/scenario.h"

#include <algorithm>

namespace grader {

const char* lightSpaceName(LightSpace space) { return space == LightSpace::World ? "world" : "eye"; }

bool Scenario::hasTag(const std::string& tag) const {
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

}  // namespace grader
