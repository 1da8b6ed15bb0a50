#pragma once
// A file's bytes mapped into memory, for reading a large file once from start to end (a capture
// of millions of reports): no copy and no buffer to fill first. What cannot be mapped (a pipe, an
// empty file) is read whole instead.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace sks {

class MappedFile {
 public:
  // Throws std::runtime_error naming the file when it cannot be opened or read.
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::span<const std::uint8_t> bytes() const { return {data_, size_}; }
  std::string_view text() const { return {reinterpret_cast<const char*>(data_), size_}; }

 private:
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  void* mapping_ = nullptr;         // null when read instead
  std::vector<std::uint8_t> read_;  // the bytes, where not mapped
};

}  // namespace sks
