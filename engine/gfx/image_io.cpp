#include "engine/gfx/image_io.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/program_files.hpp"
#include "engine/gfx/image_codec.hpp"
#include "engine/gfx/image_errors.hpp"

namespace sks::gfx {

namespace {

void check_pixels(const std::filesystem::path& path, int width, int height, std::size_t values) {
  if (width <= 0 || height <= 0)
    throw file_error(path, "cannot write an image of " + std::to_string(width) + "x" + std::to_string(height) +
                               " pixels, " + what_is_kept(path));
  if (values != pixel_count(width, height) * 4)
    throw file_error(path, "the pixel data holds " + std::to_string(values) + " values, " +
                               std::to_string(width) + "x" + std::to_string(height) + " RGBA needs " +
                               std::to_string(pixel_count(width, height) * 4) + "; " + what_is_kept(path));
}

constexpr const char* module_name = "libsketchstage_image_codec.so";

// Where the module may be, in order: named by SKETCHSTAGE_IMAGE_CODEC, in the module folders of an
// install or a build tree (program_files.hpp), and beside the program.
std::vector<std::filesystem::path> module_candidates() {
  std::vector<std::filesystem::path> paths;
  if (const char* named = std::getenv("SKETCHSTAGE_IMAGE_CODEC"); named != nullptr && *named != '\0') paths.emplace_back(named);
  for (const std::string& folder : module_folders())
    for (std::filesystem::path& path : program_file_candidates(folder, module_name)) paths.push_back(std::move(path));
  if (const std::filesystem::path program = program_path(); !program.empty()) paths.push_back(program.parent_path() / module_name);
  return paths;
}

struct LoadedCodec {
  const ImageCodec* codec = nullptr;
  std::string error;  // why not, when codec is null
};

LoadedCodec load_codec() {
  std::string tried;
  for (const std::filesystem::path& path : module_candidates()) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) continue;
    // Never closed: OpenImageIO keeps threads and caches for the life of the process.
    void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr) {
      tried += std::string(tried.empty() ? "" : "; ") + ::dlerror();
      continue;
    }
    using Entry = const ImageCodec* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(module, sketchstage_image_codec_symbol));
    if (entry != nullptr) return {entry(), {}};
    tried += "; " + path.string() + " has no " + sketchstage_image_codec_symbol;
  }
  return {nullptr, "image files need " + std::string(module_name) + " (OpenImageIO), " +
                       (tried.empty() ? "which is not installed beside the program" : "which did not load: " + tried)};
}

// Loaded on first use, once; a failed load is said at each use, naming the file.
const ImageCodec& codec_for(const std::filesystem::path& path) {
  static const LoadedCodec loaded = load_codec();
  if (loaded.codec == nullptr) throw file_error(path, loaded.error);
  return *loaded.codec;
}

}  // namespace

void write_png(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> pixels) {
  check_pixels(path, width, height, pixels.size());
  write_file_atomically(path, codec_for(path).encode(path, "png", width, height, false, pixels.data()));
}

void write_exr(const std::filesystem::path& path, int width, int height, std::span<const float> pixels) {
  check_pixels(path, width, height, pixels.size());
  write_file_atomically(path, codec_for(path).encode(path, "openexr", width, height, true, pixels.data()));
}

Rgba8Image read_image_rgba8(const std::filesystem::path& path) { return codec_for(path).read_rgba8(path); }

Rgba8Image decode_image_rgba8(std::span<const std::uint8_t> bytes, const std::string& name) {
  return codec_for(name).decode_rgba8(bytes, name);
}

RgbaFloatImage read_image_rgba_float(const std::filesystem::path& path) { return codec_for(path).read_rgba_float(path); }

}  // namespace sks::gfx
