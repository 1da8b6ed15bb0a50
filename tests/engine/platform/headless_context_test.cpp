#include "engine/platform/headless_context.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/gfx/gl.hpp"

namespace sks::platform {
namespace {

// Exactly representable in 8 bits, so a clear reads back without rounding doubt.
constexpr float unit(int byte) { return static_cast<float>(byte) / 255.0f; }

void expect_pixel(const gfx::Rgba8Image& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                  std::uint8_t a) {
  const std::uint8_t* p = image.pixel(x, y);
  EXPECT_EQ(p[0], r) << "at " << x << "," << y;
  EXPECT_EQ(p[1], g) << "at " << x << "," << y;
  EXPECT_EQ(p[2], b) << "at " << x << "," << y;
  EXPECT_EQ(p[3], a) << "at " << x << "," << y;
}

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find(library) != std::string::npos) return true;
  return false;
}

// OSMesa (and LLVM behind it) is opened with the first headless context, not at start.
TEST(HeadlessContext, OsmesaIsLoadedWithTheFirstContext) {
  if (mapped("libOSMesa")) GTEST_SKIP() << "an earlier case of this process made a context (ctest runs each case alone)";
  HeadlessOptions options;
  options.width = 16;
  options.height = 16;
  options.gl = HeadlessGl::osmesa;
  HeadlessContext context(options);
  EXPECT_TRUE(mapped("libOSMesa"));
  EXPECT_NE(context.description().find("OSMesa"), std::string::npos) << context.description();
}

TEST(HeadlessContext, GivesAnOpenGl33CoreContext) {
  HeadlessContext context({64, 32});
  const gl::Api& gl = context.gl();
  GLint major = 0;
  GLint minor = 0;
  GLint profile = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33) << reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
  EXPECT_EQ(context.width(), 64);
  EXPECT_EQ(context.height(), 32);
  EXPECT_EQ(&gl::current(), &context.gl());
}

TEST(HeadlessContext, ClearReadsBackExactPixels) {
  HeadlessContext context({16, 8});
  const gl::Api& gl = context.gl();
  gl.ClearColor(unit(51), unit(102), unit(204), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  const gfx::Rgba8Image image = context.read_pixels();
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 8);
  ASSERT_EQ(image.pixels.size(), 16u * 8u * 4u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) expect_pixel(image, x, y, 51, 102, 204, 255);
}

TEST(HeadlessContext, ReadBackIsTopDown) {
  HeadlessContext context({8, 6});
  const gl::Api& gl = context.gl();
  gl.ClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  // GL counts rows from the bottom: this is the top half of the picture.
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 3, 8, 3);
  gl.ClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  const gfx::Rgba8Image image = context.read_pixels();
  for (int x = 0; x < 8; ++x) {
    expect_pixel(image, x, 0, 255, 0, 0, 255);
    expect_pixel(image, x, 2, 255, 0, 0, 255);
    expect_pixel(image, x, 3, 0, 0, 255, 255);
    expect_pixel(image, x, 5, 0, 0, 255, 255);
  }
}

TEST(HeadlessContext, TwoContextsKeepTheirOwnPixels) {
  HeadlessContext first({4, 4});
  first.gl().ClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  first.gl().Clear(GL_COLOR_BUFFER_BIT);
  HeadlessContext second({4, 4});
  EXPECT_EQ(&gl::current(), &second.gl());
  second.gl().ClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  second.gl().Clear(GL_COLOR_BUFFER_BIT);
  first.make_current();
  EXPECT_EQ(&gl::current(), &first.gl());
  expect_pixel(first.read_pixels(), 1, 1, 255, 0, 0, 255);
  second.make_current();
  expect_pixel(second.read_pixels(), 1, 1, 0, 255, 0, 255);
}

TEST(HeadlessContext, ReadingANonCurrentContextIsRefused) {
  HeadlessContext first({4, 4});
  HeadlessContext second({4, 4});
  EXPECT_THROW((void)first.read_pixels(), std::logic_error);
}

TEST(HeadlessContext, InvalidSizeSaysSo) {
  try {
    HeadlessContext context({0, 10});
    FAIL() << "a 0x10 context was created";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("invalid framebuffer size 0x10"), std::string::npos) << error.what();
  }
}

// EGL on a device: a GPU server's, or here Mesa's software device. Skipped, saying why, where this
// machine's EGL offers no device at all.
std::optional<HeadlessContext> egl_context(HeadlessOptions options) {
  options.gl = HeadlessGl::egl;
  try {
    return std::optional<HeadlessContext>(std::in_place, options);
  } catch (const std::runtime_error& e) {
    std::printf("no EGL context here: %s\n", e.what());
    return std::nullopt;
  }
}

TEST(HeadlessContext, EglOnADeviceReadsBackTheSamePixelsAsOsmesa) {
  std::optional<HeadlessContext> egl = egl_context({8, 6});
  if (!egl) GTEST_SKIP() << "this machine's EGL has no device";
  EXPECT_EQ(egl->description().rfind("EGL device ", 0), 0u) << egl->description();
  const gl::Api& gl = egl->gl();
  EXPECT_EQ(&gl::current(), &gl);
  gl.ClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(0, 3, 8, 3);
  gl.ClearColor(unit(200), unit(100), unit(50), 1.0f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.Disable(GL_SCISSOR_TEST);
  const gfx::Rgba8Image image = egl->read_pixels();
  expect_pixel(image, 2, 0, 200, 100, 50, 255);
  expect_pixel(image, 2, 5, 0, 0, 255, 255);
  // And it lives beside an OSMesa context, each with its own pixels.
  HeadlessContext osmesa({8, 6});
  EXPECT_EQ(osmesa.description().rfind("OSMesa: ", 0), 0u) << osmesa.description();
  osmesa.gl().ClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  osmesa.gl().Clear(GL_COLOR_BUFFER_BIT);
  egl->make_current();
  expect_pixel(egl->read_pixels(), 2, 0, 200, 100, 50, 255);
}

TEST(HeadlessContext, EglMultisamplesLikeOsmesa) {
  std::optional<HeadlessContext> egl = egl_context({16, 16, 24, 8, 4});
  if (!egl) GTEST_SKIP() << "this machine's EGL has no device";
  EXPECT_EQ(egl->samples(), 4);
  egl->gl().ClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  egl->gl().Clear(GL_COLOR_BUFFER_BIT);
  expect_pixel(egl->read_pixels(), 8, 8, 255, 0, 0, 255);
}

TEST(HeadlessContext, AutomaticChoosesAWorkingContext) {
  HeadlessOptions options{8, 8};
  options.gl = HeadlessGl::automatic;
  HeadlessContext context(options);  // a GPU's EGL where there is one, OSMesa otherwise: never fails for want of a GPU
  EXPECT_FALSE(context.description().empty());
  context.gl().ClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  context.gl().Clear(GL_COLOR_BUFFER_BIT);
  expect_pixel(context.read_pixels(), 1, 1, 0, 0, 255, 255);
}

TEST(GlLoader, NamesEveryMissingEntryPoint) {
  try {
    (void)gl::load([](const char*) -> void* { return nullptr; });
    FAIL() << "loading from an empty get-proc-address succeeded";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("glGetString"), std::string::npos) << message;
    EXPECT_NE(message.find("glDrawArrays"), std::string::npos) << message;
    EXPECT_NE(message.find("3.3 core"), std::string::npos) << message;
  }
}

TEST(GlLoader, NoCurrentContextOnAFreshThreadIsAnError) {
  HeadlessContext context({4, 4});
  bool threw = false;
  std::thread([&threw] {
    try {
      (void)gl::current();
    } catch (const std::logic_error&) {
      threw = true;
    }
  }).join();
  EXPECT_TRUE(threw);
  EXPECT_EQ(gl::current_if_any(), &context.gl());
}

TEST(GlLoader, ContextDestructionForgetsItsTable) {
  { HeadlessContext context({4, 4}); }
  EXPECT_EQ(gl::current_if_any(), nullptr);
}

}  // namespace
}  // namespace sks::platform
