#include "systems/render/hud_line.hpp"

#include <gtest/gtest.h>

#include "engine/platform/headless_context.hpp"
#include "systems/render/render_style.hpp"

namespace sks::render {
namespace {

int dark_pixels(const gfx::Rgba8Image& image, int x0, int y0, int x1, int y1) {
  int count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) count += image.pixel(x, y)[0] < 100 ? 1 : 0;
  return count;
}

class HudLineRendering : public ::testing::Test {
 protected:
  gfx::Rgba8Image draw(std::string_view text) {
    context_.gl().ClearColor(0.0f, 0.5f, 0.0f, 1.0f);  // red 0: dark, so the panel shows
    context_.gl().Clear(GL_COLOR_BUFFER_BIT);
    hud_.render(text, 640, 360);
    return context_.read_pixels();
  }
  platform::HeadlessContext context_{{640, 360}};
  HudLine hud_{context_.gl()};
};

TEST_F(HudLineRendering, WritesDarkTextOnAPalePanelAtTheTopLeft) {
  const gfx::Rgba8Image image = draw("mode: present  gesture: Bend!");
  EXPECT_GT(image.pixel(6, 6)[0], 200) << "the panel";
  EXPECT_GT(dark_pixels(image, 0, 0, 320, 30), 100) << "the letters";
  EXPECT_EQ(image.pixel(600, 300)[0], 0) << "the rest of the frame is left alone";
  EXPECT_EQ(image.pixel(6, 60)[0], 0);
}

TEST_F(HudLineRendering, DifferentTextDifferentPixelsEmptyTextNothing) {
  const gfx::Rgba8Image a = draw("mode: present");
  const gfx::Rgba8Image b = draw("mode: select");
  EXPECT_NE(a.pixels, b.pixels);
  const gfx::Rgba8Image none = draw("");
  EXPECT_EQ(none.pixel(6, 6)[0], 0);
}

}  // namespace
}  // namespace sks::render
