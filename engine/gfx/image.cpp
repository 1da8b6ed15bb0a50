#include "engine/gfx/image.hpp"

#include <algorithm>

namespace sks::gfx {

void flip_rows(std::vector<std::uint8_t>& pixels, int width, int height, int bytes_per_pixel) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(bytes_per_pixel);
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    auto top_row = pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(top) * row_bytes);
    auto bottom_row = pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(bottom) * row_bytes);
    std::swap_ranges(top_row, top_row + static_cast<std::ptrdiff_t>(row_bytes), bottom_row);
  }
}

}  // namespace sks::gfx
