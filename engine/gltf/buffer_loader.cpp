#include "engine/gltf/buffer_loader.hpp"

#include <optional>
#include <system_error>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/data_uri.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Where a buffer's bytes come from, or why they cannot.
struct Outcome {
  std::vector<std::uint8_t> bytes;
  std::string where;  // the pointer the fault is at
  std::string why;    // empty: loaded
};

std::string size_text(std::uintmax_t bytes) { return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes"); }

void from_data_uri(const std::string& uri, Outcome& out) {
  std::string why;
  std::optional<DataUri> data = decode_data_uri(uri, why);
  if (!data) {
    out.why = "malformed data: URI: " + why;
  } else if (data->media_type != "application/octet-stream" && data->media_type != "application/gltf-buffer") {
    out.why = "a buffer's data: URI must be application/octet-stream or application/gltf-buffer, not '" + data->media_type + "'";
  } else {
    out.bytes = std::move(data->bytes);
  }
}

void from_file(const std::string& uri, const ConfinedFolder* folder, Outcome& out) {
  out.why = uri_fault(uri);
  if (!out.why.empty()) return;
  if (folder == nullptr || folder->folder.empty()) {
    out.why = "'" + uri + "': external files are not read here";
    return;
  }
  const fs::path path = folder->folder / percent_decoded(uri);
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    out.why = "'" + uri + "' is not found beside the file";
  } else if (!lies_inside(folder->folder, path.string())) {
    out.why = "'" + uri + "' is a link that leads outside the scene's folder";
  } else if (fs::file_size(path, error) > folder->max_file_bytes) {
    out.why = "'" + uri + "' is larger than 1 GiB";
  } else {
    try {
      out.bytes = read_whole_file(path);
    } catch (const std::runtime_error& e) {
      out.why = e.what();
    }
  }
}

Outcome load_buffer(const tinygltf::Model& model, std::size_t i, const json& b, const BufferSources& sources) {
  Outcome out;
  const std::string bp = "/buffers/" + std::to_string(i);
  const std::size_t length = static_cast<std::size_t>(b.value("byteLength", 0.0));
  const std::string& uri = model.buffers[i].uri;
  out.where = bp + "/uri";
  if (!b.contains("uri")) {
    out.where = bp;
    if (!sources.binary || i > 0) {
      out.why = "has no data: no uri, and only a .glb's first buffer takes the BIN chunk";
      return out;
    }
    if (sources.bin.empty()) {
      out.why = "the .glb has no BIN chunk for it";
      return out;
    }
    out.bytes.assign(sources.bin.begin(), sources.bin.end());
  } else if (is_data_uri(uri)) {
    from_data_uri(uri, out);
  } else {
    from_file(uri, sources.folder, out);
  }
  if (out.why.empty() && out.bytes.size() < length) {
    out.where = bp + "/byteLength";
    out.why = "says " + size_text(length) + ", the data holds " + size_text(out.bytes.size());
  }
  if (out.why.empty()) out.bytes.resize(std::min(out.bytes.size(), length));
  return out;
}

}  // namespace

void load_buffers(tinygltf::Model& model, const json& root, const DataUse& use, const BufferSources& sources,
                  const std::string& file, std::vector<std::string>& warnings) {
  if (model.buffers.empty()) return;
  const json& buffers = root["buffers"];  // read_model made one buffer for each of its items
  for (std::size_t i = 0; i < model.buffers.size(); ++i) {
    const bool needed = !use.buffer_reader[i].empty();
    const bool wanted = needed || use.buffer_for_image[i];
    // What is not read is loaded too, for its faults to be found and warned of.
    Outcome out = load_buffer(model, i, buffers[i], sources);
    if (out.why.empty()) {
      model.buffers[i].data = std::move(out.bytes);
      continue;
    }
    if (needed) fail(file, out.where, out.why + " (needed by " + use.buffer_reader[i] + ")");
    warnings.push_back(file + ": " + out.where + ": " + out.why + (wanted ? "; images in it are drawn without" : "; nothing read uses it"));
  }
}

}  // namespace sks::gltf
