#include "engine/gfx/float_target.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/platform/headless_context.hpp"

namespace sks::gfx {
namespace {

TEST(FloatTarget, KeepsValuesAboveOneAndBelowZeroAndReadsTopDown) {
  platform::HeadlessContext context({32, 16});
  const gl::Api& gl = context.gl();
  FloatTarget target(gl, 8, 4);
  target.bind();
  gl.Viewport(0, 0, 8, 4);
  gl.ClearColor(2.5f, 0.25f, -1.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // GL's bottom row: the last row of the picture.
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 0, 8, 1);
  gl.ClearColor(7.0f, 0.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  const RgbaFloatImage image = target.read();
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 4);
  EXPECT_FLOAT_EQ(image.pixels[0], 2.5f);
  EXPECT_FLOAT_EQ(image.pixels[1], 0.25f);
  EXPECT_FLOAT_EQ(image.pixels[2], -1.0f);
  EXPECT_FLOAT_EQ(image.pixels[(3 * 8) * 4], 7.0f) << "the bottom row comes last";
}

TEST(FloatTarget, RefusesASizeOutOfRange) {
  platform::HeadlessContext context({16, 16});
  EXPECT_THROW(FloatTarget(context.gl(), 0, 4), std::runtime_error);
  EXPECT_THROW(FloatTarget(context.gl(), 9000, 4), std::runtime_error);
}

}  // namespace
}  // namespace sks::gfx
