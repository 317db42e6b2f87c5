#include "grader/intake/moodle_name.h"

#include <algorithm>

namespace grader::intake {

std::optional<MoodleName> parseMoodleName(std::string_view name) {
  static constexpr std::string_view kMarker = "_assignsubmission_";
  // The full name may itself hold underscores and digits: take the first marker preceded by "_<digits>".
  for (std::size_t marker = name.find(kMarker); marker != std::string_view::npos;
       marker = name.find(kMarker, marker + 1)) {
    const std::size_t underscore = name.rfind('_', marker == 0 ? 0 : marker - 1);
    if (underscore == std::string_view::npos || underscore == 0 || marker == 0) continue;
    const std::string_view number = name.substr(underscore + 1, marker - underscore - 1);
    if (number.empty() ||
        !std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const std::size_t pluginStart = marker + kMarker.size();
    const std::size_t pluginEnd = name.find('_', pluginStart);
    if (pluginEnd == std::string_view::npos || pluginEnd == pluginStart) continue;
    MoodleName parsed{std::string(name.substr(0, underscore)), std::string(number),
                      std::string(name.substr(pluginStart, pluginEnd - pluginStart)),
                      std::string(name.substr(pluginEnd + 1))};
    if (parsed.fullName == "Participant") parsed.fullName += " " + parsed.participantNumber;
    return parsed;
  }
  return std::nullopt;
}

}  // namespace grader::intake
