// `sketchstage render` (and `scene render`) to OpenEXR: the same picture as the PNG, kept in linear
// light as floats, so that encoding it to sRGB gives the PNG's bytes back.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "engine/gfx/image_io.hpp"
#include "game/commands/commands.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::game {
namespace {

int srgb_byte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float encoded = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<int>(std::lround(encoded * 255.0f));
}

// Values more than 1 apart when the EXR's linear light is encoded as the PNG's sRGB bytes.
struct Comparison {
  int far_off = 0;
  int values = 0;
  float brightest = 0.0f;
  int first_red = 0;
};

Comparison render_both(int msaa, const std::filesystem::path& dir) {
  SceneImageOptions options;
  options.scene_path = (std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf").string();
  options.width = 320;
  options.height = 180;
  options.viewpoint = "1";
  options.msaa = msaa;
  options.out_path = (dir / "site.png").string();
  EXPECT_EQ(run_scene_render(options), 0);
  options.out_path = (dir / "site.exr").string();
  EXPECT_EQ(run_scene_render(options), 0);
  const gfx::Rgba8Image png = gfx::read_image_rgba8(dir / "site.png");
  const gfx::RgbaFloatImage exr = gfx::read_image_rgba_float(dir / "site.exr");
  EXPECT_EQ(exr.width, 320);
  EXPECT_EQ(exr.height, 180);
  Comparison c;
  c.first_red = srgb_byte(exr.pixels[0]);
  for (std::size_t i = 0; i < png.pixels.size(); i += 4)
    for (std::size_t ch = 0; ch < 3; ++ch) {
      c.brightest = std::max(c.brightest, exr.pixels[i + ch]);
      if (std::abs(srgb_byte(exr.pixels[i + ch]) - png.pixels[i + ch]) > 1) ++c.far_off;
      ++c.values;
    }
  return c;
}

TEST(SceneRenderCommand, AnExrHoldsThePngsPictureInLinearLight) {
  test::TempDir dir;
  const Comparison single = render_both(1, dir.path());
  // The one exception is the pool's see-through water: a PNG's framebuffer is not sRGB-capable, so
  // it blends sRGB bytes where an EXR blends linear light (under 0.1% of the values here).
  EXPECT_LT(single.far_off, single.values / 1000) << "sRGB of the EXR is the PNG, within rounding, but for blending";
  EXPECT_GT(single.brightest, 0.5f);
  EXPECT_LT(single.first_red, 250) << "linear values, not sRGB ones stored as floats";
  // Multisampled, the EXR averages its samples in linear light and the PNG its sRGB bytes (the
  // framebuffer is not sRGB-capable), so only the blended edge pixels may differ.
  const Comparison multi = render_both(4, dir.path());
  EXPECT_LT(multi.far_off, multi.values / 20) << "the same picture but at its anti-aliased edges";
}

}  // namespace
}  // namespace sks::game
