// Writes the demo site: make_demo_site OUT.gltf (its buffer goes beside it as OUT.bin).
// assets/scenes/demo_site.gltf is made by `make_demo_site assets/scenes/demo_site.gltf`.

#include <cstdio>
#include <exception>
#include <filesystem>

#include "engine/core/atomic_file.hpp"
#include "tools/demo_site/demo_site.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_demo_site OUT.gltf\n");
    return 2;
  }
  try {
    const std::filesystem::path gltf = argv[1];
    std::filesystem::path bin = gltf;
    bin.replace_extension(".bin");
    const sks::demo_site::DemoSiteFiles files = sks::demo_site::make_demo_site(bin.filename().string());
    sks::write_file_atomically(bin, files.bin);
    sks::write_file_atomically(gltf, std::span(reinterpret_cast<const std::uint8_t*>(files.gltf.data()), files.gltf.size()));
    std::printf("wrote %s (%zu bytes) and %s (%zu bytes)\n", gltf.string().c_str(), files.gltf.size(), bin.string().c_str(), files.bin.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_demo_site: %s\n", e.what());
    return 1;
  }
  return 0;
}
