#include "engine/gltf/data_uri.hpp"

#include <algorithm>
#include <cctype>

#include "engine/core/hex.hpp"

namespace sks::gltf {

namespace {

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}


bool decode_base64(const std::string& text, std::size_t from, std::vector<std::uint8_t>& out, std::string& why) {
  const std::size_t length = text.size() - from;
  if (length % 4 != 0) {
    why = "its base64 data is " + std::to_string(length) + " characters, not a multiple of 4";
    return false;
  }
  out.reserve(length / 4 * 3);
  for (std::size_t i = from; i < text.size(); i += 4) {
    int v[4];
    int padding = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text[i + static_cast<std::size_t>(k)];
      const bool last_group = i + 4 == text.size();
      if (c == '=' && last_group && k >= 2 && (k == 3 || text[i + 3] == '=')) {
        v[k] = 0;
        ++padding;
        continue;
      }
      v[k] = padding > 0 ? -1 : base64_value(c);
      if (v[k] < 0) {
        why = "character " + std::to_string(i + static_cast<std::size_t>(k)) + " is not base64";
        return false;
      }
    }
    const std::uint32_t bits = static_cast<std::uint32_t>(v[0] << 18 | v[1] << 12 | v[2] << 6 | v[3]);
    out.push_back(static_cast<std::uint8_t>(bits >> 16));
    if (padding < 2) out.push_back(static_cast<std::uint8_t>(bits >> 8));
    if (padding < 1) out.push_back(static_cast<std::uint8_t>(bits));
  }
  return true;
}

bool decode_percent(const std::string& text, std::size_t from, std::vector<std::uint8_t>& out, std::string& why) {
  for (std::size_t i = from; i < text.size(); ++i) {
    if (text[i] != '%') {
      out.push_back(static_cast<std::uint8_t>(text[i]));
      continue;
    }
    const int hi = i + 2 < text.size() ? hex_digit(text[i + 1]) : -1;
    const int lo = hi >= 0 ? hex_digit(text[i + 2]) : -1;
    if (lo < 0) {
      why = "malformed percent escape at character " + std::to_string(i);
      return false;
    }
    out.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
    i += 2;
  }
  return true;
}

// type/subtype, each an RFC 2045 token.
bool is_media_type(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '-' || c == '+' || c == '.' || c == '_';
  }) && text.find('/', slash + 1) == std::string::npos;
}

}  // namespace

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::optional<DataUri> decode_data_uri(const std::string& uri, std::string& why) {
  const std::size_t comma = uri.find(',');
  if (!is_data_uri(uri) || comma == std::string::npos) {
    why = "a data: URI needs a comma before its data";
    return std::nullopt;
  }
  std::string header = uri.substr(5, comma - 5);
  std::transform(header.begin(), header.end(), header.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  bool base64 = false;
  if (header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0) {
    base64 = true;
    header.resize(header.size() - 7);
  }
  DataUri out;
  // Parameters (;charset=...) may follow the type; glTF's media types take none, but they are legal.
  out.media_type = header.substr(0, header.find(';'));
  if (!out.media_type.empty() && !is_media_type(out.media_type)) {
    why = "'" + header + "' is not a media type";
    return std::nullopt;
  }
  for (std::size_t at = header.find(';'); at != std::string::npos; at = header.find(';', at + 1)) {
    const std::size_t end = std::min(header.find(';', at + 1), header.size());
    if (header.substr(at + 1, end - at - 1).find('=') == std::string::npos) {
      why = "'" + header.substr(at + 1, end - at - 1) + "' is not a parameter (name=value) of the media type";
      return std::nullopt;
    }
  }
  if (!(base64 ? decode_base64(uri, comma + 1, out.bytes, why) : decode_percent(uri, comma + 1, out.bytes, why))) return std::nullopt;
  return out;
}

}  // namespace sks::gltf
