#pragma once
// The image codec: OpenImageIO behind a table of functions, built as a module of its own
// (libsketchstage_image_codec.so) that image_io.cpp loads on the first image read or written.
// OpenImageIO brings some 260 libraries with it; linked into the program, loading them cost every
// command a third of a second before main, image or not. Private to engine/gfx.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/gfx/image.hpp"

namespace sks::gfx {

struct ImageCodec {
  // `pixels` of width * height RGBA (uint8 or, with `is_float`, float) encoded as `format` (an
  // OpenImageIO format name: png, openexr) in memory; errors name `path`.
  std::vector<std::uint8_t> (*encode)(const std::filesystem::path& path, const char* format, int width, int height, bool is_float,
                                      const void* pixels);
  Rgba8Image (*read_rgba8)(const std::filesystem::path& path);
  Rgba8Image (*decode_rgba8)(std::span<const std::uint8_t> bytes, const std::string& name);
  RgbaFloatImage (*read_rgba_float)(const std::filesystem::path& path);
};

}  // namespace sks::gfx

// The module's one entry point, looked up by name once it is loaded.
extern "C" const sks::gfx::ImageCodec* sketchstage_image_codec();
inline constexpr const char* sketchstage_image_codec_symbol = "sketchstage_image_codec";
