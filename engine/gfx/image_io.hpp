#pragma once
// Image files through OpenImageIO. Writes go to a temporary file beside the target and are renamed
// over it only once complete, so a failed write never leaves a partial file over a good one.
// Every error is a std::runtime_error that names the file and says what went wrong.

#include <cstdint>
#include <filesystem>
#include <span>

#include "engine/gfx/image.hpp"

namespace sks::gfx {

// `pixels`: width * height top-down RGBA8 pixels. Always PNG, whatever the extension.
void write_png(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> pixels);

// `pixels`: width * height top-down RGBA float pixels, linear, stored as 32-bit float OpenEXR
// whatever the extension.
void write_exr(const std::filesystem::path& path, int width, int height, std::span<const float> pixels);

// Any format OpenImageIO reads, converted to RGBA8: grey is replicated, a missing alpha is opaque.
Rgba8Image read_image_rgba8(const std::filesystem::path& path);

// The same for float data (EXR and friends), without any colour conversion.
RgbaFloatImage read_image_rgba_float(const std::filesystem::path& path);

}  // namespace sks::gfx
