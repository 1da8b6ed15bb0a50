#include "engine/gltf/image_reader.hpp"

#include <system_error>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;

// Larger than any texture a presentation would carry; a bigger file is taken as a mistake.
constexpr std::uintmax_t max_image_bytes = std::uintmax_t{256} << 20;

// The bytes of the file `uri` names beside the glTF, or why there are none.
std::vector<std::uint8_t> read_beside(const std::string& uri, const ConfinedFolder& folder, const std::string& file,
                                      const std::string& where, std::string& why) {
  if (folder.folder.empty()) {
    why = "'" + uri + "': external files are not read here";
    return {};
  }
  try {
    check_uri(uri, file, where);
  } catch (const GltfError&) {
    why = "'" + uri + "' is not a relative path inside the glTF's folder";
    return {};
  }
  const fs::path path = folder.folder / percent_decoded(uri);
  std::error_code error;
  if (!lies_inside(folder.folder, path.string()) || !fs::is_regular_file(path, error)) {
    why = "'" + uri + "' is not found beside the file";
    return {};
  }
  if (fs::file_size(path, error) > max_image_bytes || error) {
    why = "'" + uri + "' is larger than 256 MiB";
    return {};
  }
  try {
    return read_whole_file(path);
  } catch (const std::runtime_error& e) {
    why = e.what();
    return {};
  }
}

}  // namespace

bool store_encoded_image(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes, int size,
                         void*) {
  if (size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

std::vector<Image> read_images(const tinygltf::Model& model, const ConfinedFolder& folder, const std::string& file,
                               std::vector<std::string>& warnings) {
  std::vector<Image> images;
  images.reserve(model.images.size());
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& source = model.images[i];
    Image image;
    image.name = !source.name.empty() ? source.name : source.uri;
    image.pointer = "/images/" + std::to_string(i);
    std::string why;
    if (!source.image.empty()) {
      image.encoded.assign(source.image.begin(), source.image.end());
    } else if (!source.uri.empty()) {
      image.encoded = read_beside(source.uri, folder, file, image.pointer + "/uri", why);
    } else {
      why = "no data";
    }
    if (image.encoded.empty()) {
      if (why.empty()) why = "empty";
      warnings.push_back(file + ": " + image.pointer + ": " + why + "; drawn without it");
    }
    images.push_back(std::move(image));
  }
  return images;
}

}  // namespace sks::gltf
