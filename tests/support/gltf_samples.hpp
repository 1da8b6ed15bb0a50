#pragma once
// Small glTF files for tests: one triangle (or a quad) with its buffer in a data: URI, as JSON to
// be broken on purpose, and the folder of the shared sample files.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace sks::test {

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = static_cast<std::uint32_t>(bytes[i]) << 16 |
                            (i + 1 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 1]) << 8 : 0u) |
                            (i + 2 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 2]) : 0u);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

// A quad of 4 vertices (36 bytes of floats at 0) and 6 uint16 indices (at 48) in buffer 0;
// node 0 "tower" holds mesh 0, node 1 a camera; `positions` may be changed first.
inline nlohmann::json quad_gltf(std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}) {
  std::vector<std::uint8_t> bytes(60, 0);
  std::memcpy(bytes.data(), positions.data(), 48);
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::memcpy(bytes.data() + 48, indices, 12);
  using nlohmann::json;
  // glTF requires a POSITION accessor's bounds; the loader checks them against the data.
  std::vector<float> lo(3, 0.0f), hi(3, 0.0f);
  for (std::size_t i = 0; i < 12; ++i) {
    if (!std::isfinite(positions[i])) continue;  // left to the data check
    lo[i % 3] = std::min(lo[i % 3], positions[i]);
    hi[i % 3] = std::max(hi[i % 3], positions[i]);
  }
  return json{
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 1}}}}},
      {"nodes", {{{"name", "tower"}, {"mesh", 0}, {"translation", {10, 0, 0}}}, {{"name", "view"}, {"camera", 0}}}},
      {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", lo}, {"max", hi}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}}, {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 12}}}},
      {"buffers", {{{"byteLength", 60}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
  };
}

// quad_gltf whose tower is drawn at each of `translations` (EXT_mesh_gpu_instancing): buffer 1,
// buffer view 2, accessor 2.
inline nlohmann::json instanced_quad_gltf(const std::vector<float>& translations) {
  nlohmann::json doc = quad_gltf();
  std::vector<std::uint8_t> bytes(translations.size() * 4);
  std::memcpy(bytes.data(), translations.data(), bytes.size());
  doc["buffers"].push_back({{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
  doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", bytes.size()}});
  doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", translations.size() / 3}, {"type", "VEC3"}});
  doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"] = {{"attributes", {{"TRANSLATION", 2}}}};
  doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  return doc;
}

// quad_gltf with texture coordinates (accessor 2, buffer view 2: the image's top-left corner at
// the quad's top-left, (0, 1, 0)) and material 0: base colour texture 0, image 0 holding
// `image_bytes` in a data: URI, sampler 0 (repeat).
inline nlohmann::json textured_quad_gltf(const std::vector<std::uint8_t>& image_bytes) {
  using nlohmann::json;
  json doc = quad_gltf();
  const float uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};
  std::vector<std::uint8_t> bytes(92, 0);
  const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::memcpy(bytes.data(), positions.data(), 48);
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::memcpy(bytes.data() + 48, indices, 12);
  std::memcpy(bytes.data() + 60, uvs, 32);
  doc["buffers"][0] = {{"byteLength", 92}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 32}});
  doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
  doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  doc["materials"] = {{{"name", "logo"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
  doc["samplers"] = {{{"wrapS", 10497}, {"wrapT", 10497}}};
  doc["images"] = {{{"name", "logo.png"}, {"uri", "data:image/png;base64," + base64(image_bytes)}}};
  return doc;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A fresh folder per test, removed after it.
class SceneFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("sks-scene-" + std::to_string(::getpid()) + "-" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

inline std::filesystem::path shared_gltf_dir() { return std::filesystem::path(SKETCHSTAGE_SHARED_DATA_DIR) / "gltf"; }

}  // namespace sks::test
