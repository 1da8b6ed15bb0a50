#pragma once
// The files a glTF scene refers to (buffers and images by relative URI), when the scene is saved
// somewhere else than the folder it came from: they are copied beside the new file under the same
// relative names, so the saved scene opens wherever it was put. A file already there with other
// contents is never overwritten: the save is refused before anything is written.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sks::gltf {

// A file a save writes beside its target, its bytes read once while the save is planned.
struct PlannedFile {
  std::filesystem::path to;
  std::vector<std::uint8_t> bytes;
  bool already_there = false;  // the same bytes are at `to`: nothing to write
};

// `bytes` to go at `to`. Throws GltfError naming `to` and `what` would replace it when a different
// file already has that name.
PlannedFile plan_file(std::filesystem::path to, std::vector<std::uint8_t> bytes, const std::string& what);

// A scene's file (or one it refers to) read whole, or written whole by temporary file and rename;
// a failure is a GltfError naming the file.
std::vector<std::uint8_t> read_scene_file(const std::filesystem::path& path);
void write_scene_file(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

// ".glb", ".gltf", ...: the extension in lower case.
std::string lowercase_extension(const std::filesystem::path& path);

// The relative URIs (percent-decoded) of the scene's buffers and images, each once, in file order.
// Throws GltfError naming `file` for a malformed URI.
std::vector<std::string> external_files(const nlohmann::ordered_json& root, const std::string& file);

// The copies that saving `source` as `target` needs for `uris`: none when both are in one folder.
// Throws GltfError naming the file when a source file is missing or leaves the scene's folder, or
// when a different file already has a copy's name.
std::vector<PlannedFile> plan_copies(const std::filesystem::path& source, const std::filesystem::path& target,
                                     const std::vector<std::string>& uris);

// Writes each planned file that is not already there (whole files, by temporary and rename).
void write_planned(const std::vector<PlannedFile>& files);

// Throws GltfError naming `target` when a scene could not be saved there: its folder missing, not
// a folder or not writable, the name a folder, or the extension neither .gltf nor .glb. For
// checking before the work that will be saved starts.
void check_save_target(const std::filesystem::path& target);

}  // namespace sks::gltf
