#include "engine/gltf/image_reader.hpp"

#include <algorithm>
#include <optional>
#include <system_error>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/data_uri.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;

// Larger than any texture a presentation would carry; a bigger file is taken as a mistake.
constexpr std::uintmax_t max_image_bytes = std::uintmax_t{256} << 20;

// The bytes of the file `uri` names beside the glTF, or why there are none.
std::vector<std::uint8_t> read_beside(const std::string& uri, const ConfinedFolder& folder, std::string& why) {
  if (folder.folder.empty()) {
    why = "'" + uri + "': external files are not read here";
    return {};
  }
  why = uri_fault(uri);
  if (!why.empty()) return {};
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

// An image in a buffer view: the view exists and lies in its buffer's data.
std::vector<std::uint8_t> read_view(const tinygltf::Model& model, int view, std::string& why) {
  if (static_cast<std::size_t>(view) >= model.bufferViews.size()) {
    why = "bufferView " + std::to_string(view) + " does not exist";
    return {};
  }
  const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(view)];
  if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size()) {
    why = "its bufferView's buffer " + std::to_string(v.buffer) + " does not exist";
    return {};
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(v.buffer)].data;
  if (v.byteStride != 0) {
    why = "its bufferView " + std::to_string(view) + " has a byteStride, which image data may not";
    return {};
  }
  if (data.empty()) {
    why = "its bufferView's buffer " + std::to_string(v.buffer) + " holds no data";
    return {};
  }
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
    why = "bufferView " + std::to_string(view) + " lies outside its buffer's data";
    return {};
  }
  return {data.begin() + static_cast<std::ptrdiff_t>(v.byteOffset), data.begin() + static_cast<std::ptrdiff_t>(v.byteOffset + v.byteLength)};
}

std::vector<std::uint8_t> read_data_uri(const std::string& uri, std::string& why) {
  std::string fault;
  std::optional<DataUri> data = decode_data_uri(uri, fault);
  if (!data) {
    why = "malformed data: URI: " + fault;
    return {};
  }
  if (data->media_type != "image/png" && data->media_type != "image/jpeg") {
    why = "an image's data: URI must be image/png or image/jpeg, not '" + data->media_type + "'";
    return {};
  }
  return std::move(data->bytes);
}

// The start of a PNG (its signature, then the IHDR chunk) or a JPEG (start of image, then a marker).
bool is_png_or_jpeg(const std::vector<std::uint8_t>& bytes) {
  static constexpr std::uint8_t png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  static constexpr std::uint8_t header[] = {'I', 'H', 'D', 'R'};
  const bool is_png = bytes.size() >= 16 && std::equal(std::begin(png), std::end(png), bytes.begin()) &&
                      std::equal(std::begin(header), std::end(header), bytes.begin() + 12);
  const bool is_jpeg = bytes.size() >= 4 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF && bytes[3] >= 0xC0 && bytes[3] != 0xFF;
  return is_png || is_jpeg;
}

}  // namespace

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
    std::string where = image.pointer;
    if (source.bufferView >= 0) {
      where += "/bufferView";
      image.encoded = read_view(model, source.bufferView, why);
    } else if (is_data_uri(source.uri)) {
      where += "/uri";
      image.encoded = read_data_uri(source.uri, why);
    } else if (!source.uri.empty()) {
      where += "/uri";
      image.encoded = read_beside(source.uri, folder, why);
    } else {
      why = "no data";
    }
    if (image.encoded.empty()) {
      if (why.empty()) why = "empty";
      warnings.push_back(file + ": " + where + ": " + why + "; drawn without it");
    } else if (!is_png_or_jpeg(image.encoded)) {
      // glTF's images are PNG or JPEG; the decoder may still read another format.
      warnings.push_back(file + ": " + image.pointer + ": the data is neither PNG nor JPEG");
    }
    images.push_back(std::move(image));
  }
  return images;
}

}  // namespace sks::gltf
