#pragma once
/// The fragment path's picture of one scenario as the GL drew it: per pixel, the student's fragment shader's
/// colour and the surface point it was computed at. The report draws the reference's picture from the same
/// surface points, so both pictures show the same pixels of the same surfaces and a difference in the heat map
/// comes from the shaders alone. Rows top to bottom.

#include <cstdint>
#include <string>
#include <vector>

namespace grader {

/// Background of every picture: dark grey, apart from black (a common wrong colour) and the heat map's zero.
inline constexpr float kPictureBackground[3] = {0.16f, 0.16f, 0.18f};

struct PixelPicture {
  std::string scenarioId;
  int size = 0;  ///< width and height in pixels
  /// 3 floats per pixel: the colour the fragment shader wrote (unclamped, NaN and inf kept); the background
  /// colour where it drew nothing.
  std::vector<float> colour;
  /// 4 floats per pixel: the weights of the triangle's second and third corners (perspective-correct, as the
  /// student's varyings were interpolated), the triangle's index in its object's mesh, the object's index in
  /// the scene; object -1 where no surface is.
  std::vector<float> surface;

  std::size_t pixels() const { return static_cast<std::size_t>(size) * static_cast<std::size_t>(size); }
};

}  // namespace grader
