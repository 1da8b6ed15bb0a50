#pragma once
// A minimal PNG encoder for the demo site's generated textures: 8-bit palette images with the
// image data in stored (uncompressed) deflate blocks, so the bytes depend on nothing but the
// pixels, not on a zlib version. Palette images keep that small enough to ship.

#include <array>
#include <cstdint>
#include <vector>

namespace sks::demo_site {

using Rgb = std::array<std::uint8_t, 3>;

struct PaletteImage {
  int width = 0;
  int height = 0;
  std::vector<Rgb> palette;            // at most 256 colours
  std::vector<std::uint8_t> indices;   // width * height, rows top-down
};

std::vector<std::uint8_t> encode_palette_png(const PaletteImage& image);

}  // namespace sks::demo_site
