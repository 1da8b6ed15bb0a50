#include "tools/demo_site/site_textures.hpp"

#include "engine/core/prng.hpp"

namespace sks::demo_site {

namespace {

PaletteImage blank(int width, int height, std::vector<Rgb> palette) {
  PaletteImage image;
  image.width = width;
  image.height = height;
  image.palette = std::move(palette);
  image.indices.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  return image;
}

void put(PaletteImage& image, int x, int y, std::uint8_t index) {
  image.indices[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)] = index;
}

constexpr int bay_pixels = 32;
constexpr int window_left = 5, window_right = 27, window_top = 7, window_bottom = 27;  // [left, right) x [top, bottom)

bool in_window(int lx, int ly) { return lx >= window_left && lx < window_right && ly >= window_top && ly < window_bottom; }
bool on_frame(int lx, int ly) {
  return (lx >= window_left - 1 && lx <= window_right && ly >= window_top - 1 && ly <= window_bottom) && !in_window(lx, ly);
}

}  // namespace

PaletteImage facade_texture() {
  // 0 wall, 1 slab, 2 frame, 3 blind, 4..11 glass from the sky's light (top) to the room's dark.
  std::vector<Rgb> palette = {{{206, 199, 188}}, {{168, 162, 153}}, {{70, 72, 76}}, {{226, 218, 198}}};
  for (int i = 0; i < 8; ++i)
    palette.push_back({{static_cast<std::uint8_t>(120 - i * 10), static_cast<std::uint8_t>(142 - i * 10), static_cast<std::uint8_t>(168 - i * 9)}});
  const int side = facade_bays * bay_pixels;
  PaletteImage image = blank(side, side, palette);
  Prng prng(5040001);
  for (int by = 0; by < facade_bays; ++by)
    for (int bx = 0; bx < facade_bays; ++bx) {
      const int blind = window_top + static_cast<int>(prng.next_below(3)) * static_cast<int>(prng.next_below(8));  // often none
      for (int ly = 0; ly < bay_pixels; ++ly)
        for (int lx = 0; lx < bay_pixels; ++lx) {
          std::uint8_t index = 0;
          if (ly >= bay_pixels - 3) index = 1;
          else if (on_frame(lx, ly)) index = 2;
          else if (in_window(lx, ly)) index = ly < blind ? 3 : static_cast<std::uint8_t>(4 + (ly - window_top) * 8 / (window_bottom - window_top));
          put(image, bx * bay_pixels + lx, by * bay_pixels + ly, index);
        }
    }
  return image;
}

PaletteImage facade_lights_texture() {
  const int side = facade_bays * bay_pixels;
  PaletteImage image = blank(side, side, {{{0, 0, 0}}, {{255, 196, 120}}, {{255, 226, 170}}});
  Prng prng(5040002);
  for (int by = 0; by < facade_bays; ++by)
    for (int bx = 0; bx < facade_bays; ++bx) {
      const std::uint32_t pick = prng.next_below(10);  // about a third lit, a few brighter
      if (pick >= 4) continue;
      for (int ly = window_top; ly < window_bottom; ++ly)
        for (int lx = window_left; lx < window_right; ++lx) put(image, bx * bay_pixels + lx, by * bay_pixels + ly, pick == 0 ? 2 : 1);
    }
  return image;
}

PaletteImage curtain_wall_texture() {
  // 0 mullion, 1 spandrel, 2..9 glass, lighter at the top of each panel.
  std::vector<Rgb> palette = {{{186, 190, 196}}, {{64, 78, 96}}};
  for (int i = 0; i < 8; ++i)
    palette.push_back({{static_cast<std::uint8_t>(132 - i * 9), static_cast<std::uint8_t>(166 - i * 9), static_cast<std::uint8_t>(196 - i * 8)}});
  constexpr int panel = 16;
  PaletteImage image = blank(4 * panel, 4 * panel, palette);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const int lx = x % panel, ly = y % panel;
      std::uint8_t index = static_cast<std::uint8_t>(2 + ly * 8 / panel);
      if (ly >= panel - 3) index = 1;
      if (lx == 0 || ly == 0) index = 0;
      put(image, x, y, index);
    }
  return image;
}

PaletteImage lawn_texture() {
  std::vector<Rgb> palette;
  for (int i = 0; i < 8; ++i)
    palette.push_back({{static_cast<std::uint8_t>(92 + i * 6), static_cast<std::uint8_t>(134 + i * 7), static_cast<std::uint8_t>(70 + i * 4)}});
  constexpr int side = 64, cell = 8, cells = side / cell;
  PaletteImage image = blank(side, side, palette);
  Prng prng(5040003);
  int coarse[cells][cells];
  for (auto& row : coarse)
    for (int& v : row) v = static_cast<int>(prng.next_below(8));
  // Patches: the coarse grid blended across each cell (wrapping, so the texture tiles), and a
  // pixel's own jitter of one shade.
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int cx = x / cell, cy = y / cell, fx = x % cell, fy = y % cell;
      const int a = coarse[cy][cx], b = coarse[cy][(cx + 1) % cells];
      const int c = coarse[(cy + 1) % cells][cx], d = coarse[(cy + 1) % cells][(cx + 1) % cells];
      const int top = a * (cell - fx) + b * fx, bottom = c * (cell - fx) + d * fx;
      int shade = (top * (cell - fy) + bottom * fy) / (cell * cell) + static_cast<int>(prng.next_below(3)) - 1;
      shade = shade < 0 ? 0 : shade > 7 ? 7 : shade;
      put(image, x, y, static_cast<std::uint8_t>(shade));
    }
  return image;
}

PaletteImage court_texture() {
  constexpr int per_metre = 10;
  PaletteImage image = blank(24 * per_metre, 11 * per_metre, {{{198, 120, 92}}, {{242, 240, 234}}, {{60, 60, 62}}});
  const auto line = [&](int x0, int y0, int x1, int y1, std::uint8_t index) {  // a 2-pixel line, axis-aligned
    for (int y = y0; y <= y1 + (y0 == y1 ? 1 : 0); ++y)
      for (int x = x0; x <= x1 + (x0 == x1 ? 1 : 0); ++x) put(image, x, y, index);
  };
  // The doubles court is 23.77 x 10.97 m; it is drawn 23 x 10 m, half a metre in from the edge.
  const int left = 5, right = 235, top = 5, bottom = 103;
  const int single_top = top + 14, single_bottom = bottom - 14;  // singles sidelines 1.37 m in
  const int middle = 120, service = 64;                          // service lines 6.4 m from the net
  line(left, top, right, top, 1);
  line(left, bottom, right, bottom, 1);
  line(left, single_top, right, single_top, 1);
  line(left, single_bottom, right, single_bottom, 1);
  line(left, top, left, bottom, 1);
  line(right, top, right, bottom, 1);
  line(middle - service, single_top, middle - service, single_bottom, 1);
  line(middle + service, single_top, middle + service, single_bottom, 1);
  line(middle - service, (top + bottom) / 2, middle + service, (top + bottom) / 2, 1);
  line(middle, 0, middle, image.height - 2, 2);  // the net
  return image;
}

PaletteImage pool_tiles_texture() {
  constexpr int tile = 8;
  PaletteImage image = blank(4 * tile, 4 * tile, {{{150, 214, 226}}, {{226, 240, 242}}});
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) put(image, x, y, (x % tile == 0 || y % tile == 0) ? 1 : 0);
  return image;
}

}  // namespace sks::demo_site
