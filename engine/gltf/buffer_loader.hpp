#pragma once
// Loads the data of the buffers the presentation reads (data_use.hpp): a GLB's BIN chunk, a data:
// URI, or a file beside the glTF (confined to its folder, at most 1 GiB). A buffer that is read
// and cannot be had refuses the file with its pointer; one only images use is a warning (the
// image is drawn without); one nothing reads is not loaded, its URI only checked.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/data_use.hpp"

namespace sks::gltf {

struct BufferSources {
  bool binary = false;                // a GLB: its first buffer may take the BIN chunk
  std::span<const std::uint8_t> bin;  // the BIN chunk; empty when none
  const ConfinedFolder* folder = nullptr;
};

void load_buffers(tinygltf::Model& model, const nlohmann::json& root, const DataUse& use, const BufferSources& sources,
                  const std::string& file, std::vector<std::string>& warnings);

}  // namespace sks::gltf
