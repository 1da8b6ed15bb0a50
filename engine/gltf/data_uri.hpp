#pragma once
// RFC 2397 data: URIs as glTF embeds buffers and images in them: `data:[<media type>][;base64],<data>`,
// the data base64 (strictly: no stray characters, correct padding) or percent-encoded.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sks::gltf {

struct DataUri {
  std::string media_type;  // as written, lower case; empty when none was given
  std::vector<std::uint8_t> bytes;
};

bool is_data_uri(const std::string& uri);

// The decoded URI, or nothing with `why` saying what is malformed.
std::optional<DataUri> decode_data_uri(const std::string& uri, std::string& why);

}  // namespace sks::gltf
