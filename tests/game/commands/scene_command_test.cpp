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

TEST(SceneRenderCommand, AnExrHoldsThePngsPictureInLinearLight) {
  test::TempDir dir;
  SceneImageOptions options;
  options.scene_path = (std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf").string();
  options.width = 320;
  options.height = 180;
  options.viewpoint = "1";
  options.out_path = (dir / "site.png").string();
  ASSERT_EQ(run_scene_render(options), 0);
  options.out_path = (dir / "site.exr").string();
  ASSERT_EQ(run_scene_render(options), 0);
  const gfx::Rgba8Image png = gfx::read_image_rgba8(dir / "site.png");
  const gfx::RgbaFloatImage exr = gfx::read_image_rgba_float(dir / "site.exr");
  ASSERT_EQ(exr.width, 320);
  ASSERT_EQ(exr.height, 180);
  int far_off = 0;
  float brightest = 0.0f;
  for (std::size_t i = 0; i < png.pixels.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c) {
      brightest = std::max(brightest, exr.pixels[i + c]);
      if (std::abs(srgb_byte(exr.pixels[i + c]) - png.pixels[i + c]) > 1) ++far_off;
    }
  EXPECT_EQ(far_off, 0) << "sRGB of the EXR is the PNG, within rounding";
  EXPECT_GT(brightest, 0.5f);
  EXPECT_LT(srgb_byte(exr.pixels[0]), 250) << "linear values, not sRGB ones stored as floats";
}

}  // namespace
}  // namespace sks::game
