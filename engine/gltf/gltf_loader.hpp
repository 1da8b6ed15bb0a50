#pragma once
// Loads a glTF 2.0 scene (.gltf with its files, or .glb, told apart by content) for a
// presentation: untrusted input, so the JSON's shape is checked before anything is read from it,
// external files come only from the glTF's own folder, and everything the scene reads is checked
// before it is read. A fault in what is read throws one GltfError naming the file, the JSON
// pointer (or GLB byte) of the fault and, for data, where it is read (the mesh by index and
// name, the primitive and the attribute); a fault in what is not read (normals, animations,
// skins) is a warning in Scene::warnings.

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
