#include "tools/demo_site/palette_png.hpp"

#include <algorithm>
#include <stdexcept>

namespace sks::demo_site {

namespace {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0xFFFFFFFFu) {
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void chunk(std::vector<std::uint8_t>& out, const char (&type)[5], const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put_u32(out, crc32(out.data() + start, out.size() - start) ^ 0xFFFFFFFFu);
}

// zlib stream of stored deflate blocks (RFC 1950, 1951 §3.2.4).
std::vector<std::uint8_t> stored_zlib(const std::vector<std::uint8_t>& raw) {
  std::vector<std::uint8_t> out = {0x78, 0x01};
  constexpr std::size_t block = 65535;
  std::size_t at = 0;
  do {
    const std::size_t n = std::min(block, raw.size() - at);
    const bool last = at + n == raw.size();
    out.push_back(last ? 1 : 0);
    const auto len = static_cast<std::uint16_t>(n);
    out.insert(out.end(), {static_cast<std::uint8_t>(len), static_cast<std::uint8_t>(len >> 8),
                           static_cast<std::uint8_t>(~len), static_cast<std::uint8_t>(~len >> 8)});
    out.insert(out.end(), raw.begin() + static_cast<std::ptrdiff_t>(at), raw.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  } while (at < raw.size());
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t byte : raw) {
    a = (a + byte) % 65521u;
    b = (b + a) % 65521u;
  }
  put_u32(out, (b << 16) | a);
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_palette_png(const PaletteImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.palette.empty() || image.palette.size() > 256 ||
      image.indices.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument("encode_palette_png: an image needs a size, 1 to 256 colours and one index a pixel");
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 3, 0, 0, 0});  // 8 bits, palette, deflate, adaptive filter, no interlace
  chunk(out, "IHDR", header);
  std::vector<std::uint8_t> palette;
  for (const Rgb& c : image.palette) palette.insert(palette.end(), c.begin(), c.end());
  chunk(out, "PLTE", palette);
  std::vector<std::uint8_t> raw;
  raw.reserve(image.indices.size() + static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);  // no filter
    const auto row = image.indices.begin() + static_cast<std::ptrdiff_t>(y) * image.width;
    raw.insert(raw.end(), row, row + image.width);
  }
  chunk(out, "IDAT", stored_zlib(raw));
  chunk(out, "IEND", {});
  return out;
}

}  // namespace sks::demo_site
