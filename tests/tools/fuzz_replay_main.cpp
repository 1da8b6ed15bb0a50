// The fuzz targets as regression tests in every build: each file named on the command line (or in
// a folder named there) goes through the target's LLVMFuzzerTestOneInput once, as libFuzzer would
// replay it, so an input that once crashed stays tested without clang or libFuzzer. A crash, a
// sanitizer report or an uncaught exception fails the test.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "engine/core/atomic_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path path = argv[i];
    if (std::filesystem::is_directory(path)) {
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.is_regular_file()) inputs.push_back(entry.path());
    } else {
      inputs.push_back(path);
    }
  }
  for (const std::filesystem::path& input : inputs) {
    const std::vector<std::uint8_t> bytes = sks::read_whole_file(input);
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    std::printf("ok %s (%zu bytes)\n", input.filename().c_str(), bytes.size());
  }
  std::printf("%zu inputs replayed\n", inputs.size());
  return inputs.empty() ? 1 : 0;
}
