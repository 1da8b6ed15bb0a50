#pragma once
// Writes numbered PNG frames (frame_000123.png, by tick) into a folder, every N ticks and at the
// last one.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/gfx/image.hpp"
#include "engine/gfx/image_io.hpp"

namespace sks::game {

class FrameWriter {
 public:
  FrameWriter(const std::optional<std::string>& dir, std::uint32_t every) : every_(every == 0 ? 1 : every) {
    if (!dir) return;
    dir_ = *dir;
    std::filesystem::create_directories(*dir_);
  }
  bool enabled() const { return dir_.has_value(); }
  bool wants(std::uint32_t tick, std::uint32_t tick_count) const {
    return dir_ && (tick % every_ == 0 || tick + 1 == tick_count);
  }
  void write(std::uint32_t tick, const gfx::Rgba8Image& image) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06u.png", tick);
    gfx::write_png(*dir_ / name, image.width, image.height, image.pixels);
    ++written_;
  }
  std::uint32_t written() const { return written_; }
  std::string folder() const { return dir_ ? dir_->string() : std::string(); }

 private:
  std::optional<std::filesystem::path> dir_;
  std::uint32_t every_;
  std::uint32_t written_ = 0;
};

}  // namespace sks::game
