#include "engine/gltf/buffer_loader.hpp"

#include <gtest/gtest.h>

#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class BufferLoaderTest : public test::SceneFolderTest {
 protected:
  fs::path file() const { return dir_ / "scene.gltf"; }
  // The loader's message for `doc`, or "" when it loads; its warnings in `warnings`.
  std::string error_of(const json& doc, std::vector<std::string>* warnings = nullptr) {
    test::write_text(file(), doc.dump());
    try {
      const Scene scene = load_gltf(file());
      if (warnings != nullptr) *warnings = scene.warnings;
    } catch (const GltfError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(BufferLoaderTest, AMalformedDataUriIsNamedWithWhatIsWrong) {
  json doc = test::quad_gltf();
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AA=A";
  EXPECT_EQ(error_of(doc), file().string() + ": /buffers/0/uri: malformed data: URI: character 39 is not base64 "
                                             "(needed by /meshes/0/primitives/0/attributes/POSITION)");
  doc["buffers"][0]["uri"] = "data:text/plain;base64,AAAA";
  EXPECT_EQ(error_of(doc), file().string() + ": /buffers/0/uri: a buffer's data: URI must be application/octet-stream or "
                                             "application/gltf-buffer, not 'text/plain' (needed by /meshes/0/primitives/0/attributes/POSITION)");
}

TEST_F(BufferLoaderTest, DataShorterThanItsByteLengthIsRefused) {
  json doc = test::quad_gltf();
  doc["buffers"][0]["byteLength"] = 64;
  EXPECT_EQ(error_of(doc), file().string() + ": /buffers/0/byteLength: says 64 bytes, the data holds 60 bytes "
                                             "(needed by /meshes/0/primitives/0/attributes/POSITION)");
}

TEST_F(BufferLoaderTest, AFileOverOneGibibyteIsNamedWithoutBeingRead) {
  json doc = test::quad_gltf();
  doc["buffers"][0]["uri"] = "huge.bin";
  {
    std::ofstream touch(dir_ / "huge.bin");
  }
  fs::resize_file(dir_ / "huge.bin", (std::uintmax_t{1} << 30) + 1);  // sparse: no disk is used
  EXPECT_EQ(error_of(doc), file().string() + ": /buffers/0/uri: 'huge.bin' is larger than 1 GiB "
                                             "(needed by /meshes/0/primitives/0/attributes/POSITION)");
}

TEST_F(BufferLoaderTest, ABufferNothingReadsMayBeMissing) {
  json doc = test::quad_gltf();
  doc["buffers"].push_back({{"byteLength", 16}});                              // no uri: data to come from elsewhere
  doc["buffers"].push_back({{"byteLength", 16}, {"uri", "https://example.com/a.bin"}});
  std::vector<std::string> warnings;
  EXPECT_EQ(error_of(doc, &warnings), "");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], file().string() + ": /buffers/1: has no data: no uri, and only a .glb's first buffer takes the BIN chunk; "
                                           "nothing read uses it");
  EXPECT_EQ(warnings[1], file().string() + ": /buffers/2/uri: 'https://example.com/a.bin' is a URL; only paths relative to the file "
                                           "are read; nothing read uses it");
}

TEST(BufferLoader, AGlbsBinChunkServesItsFirstBuffer) {
  json doc = test::quad_gltf();
  doc["buffers"][0].erase("uri");
  std::vector<std::uint8_t> chunk = {64, 0, 0, 0, 'B', 'I', 'N', 0};
  chunk.resize(8 + 64, 0);  // zeros: a degenerate quad, but a readable one
  EXPECT_EQ(load_gltf_bytes(join_glb(doc.dump(), chunk), "s.glb").nodes[0].mesh->indices.size(), 6u);
  chunk = {16, 0, 0, 0, 'B', 'I', 'N', 0};
  chunk.resize(8 + 16, 0);
  try {
    load_gltf_bytes(join_glb(doc.dump(), chunk), "s.glb");
    ADD_FAILURE() << "loaded";
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "s.glb: /buffers/0/byteLength: says 60 bytes, the data holds 16 bytes "
                           "(needed by /meshes/0/primitives/0/attributes/POSITION)");
  }
}

}  // namespace
}  // namespace sks::gltf
