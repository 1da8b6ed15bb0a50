#pragma once
// Image files through OpenImageIO. Writes go to a temporary file beside the target and are renamed
// over it only once complete, so a failed write never leaves a partial file over a good one.
// Every error is a std::runtime_error that names the file and says what went wrong.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "engine/gfx/image.hpp"

namespace sks::gfx {

// `pixels`: width * height top-down RGBA8 pixels. Always PNG, whatever the extension.
void write_png(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> pixels);

// `pixels`: width * height top-down RGBA float pixels, linear, stored as 32-bit float OpenEXR
// whatever the extension.
void write_exr(const std::filesystem::path& path, int width, int height, std::span<const float> pixels);

// Any format OpenImageIO reads, converted to RGBA8: grey is replicated, a missing alpha is opaque.
Rgba8Image read_image_rgba8(const std::filesystem::path& path);

// An image file's bytes in memory (PNG, JPEG, WebP, BMP, GIF, TGA, EXR or HDR, told apart by
// their first bytes), decoded to RGBA8 as read_image_rgba8 does; errors start with `name`.
// Refused beyond 16384 pixels a side or 8192x8192 in all, so a forged header cannot exhaust memory.
Rgba8Image decode_image_rgba8(std::span<const std::uint8_t> bytes, const std::string& name);

// The same for float data (EXR and friends), without any colour conversion.
RgbaFloatImage read_image_rgba_float(const std::filesystem::path& path);

}  // namespace sks::gfx
