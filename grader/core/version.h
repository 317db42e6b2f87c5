#pragma once
/// The grader's release ("0.1.0", from CMakeLists.txt's project version). Batch journals are keyed on it: bump
/// it whenever a change can change a grade, so that --resume never reuses a result the new grader would not give.

#include <string_view>

namespace grader {

std::string_view graderVersion();

}  // namespace grader
