#pragma once
// Loads a glTF 2.0 scene (.gltf with its files, or .glb, told apart by content) through tinygltf
// for a presentation: untrusted input, so every tinygltf call is guarded (2.7 throws on some
// malformed URIs), external files come only from the glTF's own folder, and everything the
// scene uses is checked before it is read. Any fault throws one GltfError naming the file and
// the JSON pointer (or GLB byte) of the fault.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "engine/gltf/gltf_scene.hpp"

namespace sks::gltf {

Scene load_gltf(const std::filesystem::path& path);

// A glTF or GLB in memory, named `name` in messages; it may not refer to external files.
Scene load_gltf_bytes(std::span<const std::uint8_t> bytes, const std::string& name);

}  // namespace sks::gltf
