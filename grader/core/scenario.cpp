#include "grader/core/scenario.h"

#include <algorithm>

namespace grader {

const char* lightSpaceName(LightSpace space) { return space == LightSpace::World ? "world" : "eye"; }

bool Scenario::hasTag(const std::string& tag) const {
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

std::optional<std::size_t> findScenario(const std::vector<Scenario>& scenarios, std::string_view id) {
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    if (scenarios[s].id == id) return s;
  return std::nullopt;
}

}  // namespace grader
