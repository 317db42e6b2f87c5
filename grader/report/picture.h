#pragma once
/// A picture of the HTML report, as the grader draws it (no library needed to hold one).

#include <vector>

namespace grader::report {

/// An RGB picture, rows top to bottom, channels in [0,1].
struct Picture {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  ///< 3 * width * height
};

/// Pixel colour of a vertex whose colour is NaN or infinite, so that the student sees where.
inline constexpr float kNonFiniteColour[3] = {1.0f, 0.0f, 1.0f};

}  // namespace grader::report
