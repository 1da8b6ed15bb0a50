#pragma once
// Helpers for journal tests: temporary folders and synthetic sessions.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/ecs/state_hash.hpp"
#include "engine/input/event.hpp"
#include "tests/support/synthetic_pen_session.hpp"

namespace sks::test {

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("sks-test-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// A hash with `part_count` parts that depends on the tick, as a real World's would.
inline ecs::StateHash fake_hash(std::uint32_t tick, std::size_t part_count = 5) {
  ecs::StateHash h;
  h.combined = 0x1234567890ABCDEFull ^ (std::uint64_t{tick} * 0x9E3779B97F4A7C15ull);
  for (std::size_t i = 0; i < part_count; ++i)
    h.parts.push_back({static_cast<std::uint16_t>(i == 0 ? 0 : 15 + i), h.combined * (i + 3)});
  return h;
}

}  // namespace sks::test
