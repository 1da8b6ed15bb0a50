#pragma once
// Pixels as the engine hands them around: rows top-down (row 0 is the top of the picture),
// tightly packed, RGBA, the way image files store them. OpenGL reads bottom-up; see readback.hpp.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sks::gfx {

struct Rgba8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes

  const std::uint8_t* pixel(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
  }
};

struct RgbaFloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // width * height * 4 floats
};

// Reverses the row order in place: bottom-up <-> top-down.
void flip_rows(std::vector<std::uint8_t>& pixels, int width, int height, int bytes_per_pixel);

}  // namespace sks::gfx
