// Any bytes given as a glTF or GLB presentation scene: a GltfError or a scene, never a crash, a
// hang or a read of another file (bytes in memory may not refer to files). Images stay encoded
// here, as loading leaves them: decoding them is OpenImageIO's, tested in image_io_test.

#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "game/presentation/scene/presentation_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 256 * 1024) return 0;  // keeps each run short; the loader's own bounds are tested
  try {
    const sks::gltf::Scene scene = sks::gltf::load_gltf_bytes(std::span(data, size), "fuzz.gltf");
    sks::game::make_presentation_scene(scene, "fuzz.gltf");
  } catch (const sks::gltf::GltfError&) {
  }
  return 0;
}
