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

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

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

std::vector<FileCopy> plan_copies(const fs::path& source, const fs::path& target, const std::vector<std::string>& uris) {
  const fs::path from_folder = folder_of(source), to_folder = folder_of(target);
  std::vector<FileCopy> copies;
  if (from_folder == to_folder) return copies;
  for (const std::string& uri : uris) {
    FileCopy copy{from_folder / uri, to_folder / uri, false};
    std::error_code error;
    if (!lies_inside(from_folder, copy.from.string()) || !fs::is_regular_file(copy.from, error))
      throw GltfError(copy.from.string() + ": cannot be copied beside " + target.string() + ": no such file in the scene's folder");
    if (fs::exists(copy.to, error)) {
      if (!fs::is_regular_file(copy.to, error) || read_whole_file(copy.to) != read_whole_file(copy.from))
        throw GltfError(copy.to.string() + ": a different file is already there; the scene's " + uri +
                        " would replace it (save into another folder, or beside " + source.string() + ")");
      copy.already_there = true;
    }
    copies.push_back(copy);
  }
  return copies;
}

void copy_files(const std::vector<FileCopy>& copies) {
  for (const FileCopy& copy : copies) {
    if (copy.already_there) continue;
    std::error_code error;
    fs::create_directories(copy.to.parent_path(), error);
    try {
      write_file_atomically(copy.to, read_whole_file(copy.from));
    } catch (const std::runtime_error& e) {
      throw GltfError(e.what());
    }
  }
}

void check_save_target(const fs::path& target) {
  const std::string ext = lower_extension(target);
  if (ext != ".gltf" && ext != ".glb") throw GltfError(target.string() + ": a scene is saved as .gltf or .glb");
  try {
    check_can_save(target);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
}

}  // namespace sks::gltf
