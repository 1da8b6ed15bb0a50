#pragma once
// What image_io.cpp and the image codec module (image_codec_oiio.cpp) both say and count: an
// error that names the file, and a picture's pixel count without overflow of int.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace sks::gfx {

inline std::runtime_error file_error(const std::filesystem::path& path, const std::string& what) {
  return std::runtime_error(path.string() + ": " + what);
}

inline std::size_t pixel_count(int width, int height) { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }

}  // namespace sks::gfx
