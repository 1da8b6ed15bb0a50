#include "engine/gfx/software_renderer.hpp"

#include <gtest/gtest.h>

#include "engine/platform/headless_context.hpp"

namespace sks::gfx {
namespace {

TEST(SoftwareRenderer, TheCpuRasterisersAreKnownByTheirRendererString) {
  EXPECT_TRUE(is_software_renderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(is_software_renderer("softpipe"));
  EXPECT_TRUE(is_software_renderer("Software Rasterizer (swrast)"));
  EXPECT_FALSE(is_software_renderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(is_software_renderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7, DRM 3.54)"));
  EXPECT_FALSE(is_software_renderer(""));
}

TEST(SoftwareRenderer, OsMesaIsOne) {
  platform::HeadlessContext context({8, 8});
  EXPECT_TRUE(is_software_renderer(context.description())) << context.description();
}

}  // namespace
}  // namespace sks::gfx
