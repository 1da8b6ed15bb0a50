#include "engine/gltf/scene_files.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using ordered = nlohmann::ordered_json;

fs::path folder_of(const fs::path& file) {
  std::error_code error;
  const fs::path folder = fs::absolute(file).parent_path();
  const fs::path canonical = fs::weakly_canonical(folder, error);
  return error ? folder : canonical;
}

}  // namespace

std::string lowercase_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

PlannedFile plan_file(fs::path to, std::vector<std::uint8_t> bytes, const std::string& what) {
  PlannedFile file{std::move(to), std::move(bytes), false};
  std::error_code error;
  if (!fs::exists(file.to, error)) return file;
  if (!fs::is_regular_file(file.to, error) || read_whole_file(file.to) != file.bytes)
    throw GltfError(file.to.string() + ": a different file is already there; " + what + " would replace it");
  file.already_there = true;
  return file;
}

std::vector<std::string> external_files(const ordered& root, const std::string& file) {
  std::vector<std::string> uris;
  for (const char* list : {"buffers", "images"}) {
    const auto it = root.find(list);
    if (it == root.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const ordered& item = (*it)[i];
      if (!item.is_object()) continue;
      const auto uri = item.find("uri");
      if (uri == item.end() || !uri->is_string()) continue;
      const std::string& text = uri->get_ref<const std::string&>();
      if (text.rfind("data:", 0) == 0) continue;
      const std::string pointer = "/" + std::string(list) + "/" + std::to_string(i) + "/uri";
      check_uri(text, file, pointer);
      const std::string decoded = percent_decoded(text);
      if (std::find(uris.begin(), uris.end(), decoded) == uris.end()) uris.push_back(decoded);
    }
  }
  return uris;
}

std::vector<PlannedFile> plan_copies(const fs::path& source, const fs::path& target, const std::vector<std::string>& uris) {
  const fs::path from_folder = folder_of(source), to_folder = folder_of(target);
  std::vector<PlannedFile> copies;
  if (from_folder == to_folder) return copies;
  for (const std::string& uri : uris) {
    const fs::path from = from_folder / uri;
    std::error_code error;
    if (!lies_inside(from_folder, from.string()) || !fs::is_regular_file(from, error))
      throw GltfError(from.string() + ": cannot be copied beside " + target.string() + ": no such file in the scene's folder");
    copies.push_back(plan_file(to_folder / uri, read_scene_file(from),
                               "the scene's " + uri + " (save into another folder, or beside " + source.string() + ")"));
  }
  return copies;
}

std::vector<std::uint8_t> read_scene_file(const fs::path& path) {
  try {
    return read_whole_file(path);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
}

void write_scene_file(const fs::path& path, std::span<const std::uint8_t> bytes) {
  try {
    write_file_atomically(path, bytes);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
}

void write_planned(const std::vector<PlannedFile>& files) {
  for (const PlannedFile& file : files) {
    if (file.already_there) continue;
    std::error_code error;
    fs::create_directories(file.to.parent_path(), error);
    write_scene_file(file.to, file.bytes);
  }
}

void check_save_target(const fs::path& target) {
  const std::string ext = lowercase_extension(target);
  if (ext != ".gltf" && ext != ".glb") throw GltfError(target.string() + ": a scene is saved as .gltf or .glb");
  try {
    check_can_save(target);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
}

}  // namespace sks::gltf
