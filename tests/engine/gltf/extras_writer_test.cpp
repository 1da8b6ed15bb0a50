#include "engine/gltf/extras_writer.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ExtrasWriterTest : public test::SceneFolderTest {
 protected:
  static json read_json(const fs::path& path) {
    std::ifstream in(path);
    return json::parse(in);
  }
};

TEST_F(ExtrasWriterTest, SetsOnlyTheExtrasAndKeepsTheirOtherMembers) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["extras"] = {{"blender", 7}};
  test::write_text(dir_ / "s.gltf", doc.dump(2));
  write_extras(dir_ / "s.gltf", dir_ / "s.gltf", {{0, "sketchstage", "{\"importance\":9}"}});
  json saved = read_json(dir_ / "s.gltf");
  EXPECT_EQ(saved["nodes"][0]["extras"]["blender"], 7);
  EXPECT_EQ(saved["nodes"][0]["extras"]["sketchstage"]["importance"], 9);
  saved["nodes"][0]["extras"].erase("sketchstage");
  EXPECT_EQ(saved, doc);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // no temporary left
}

TEST_F(ExtrasWriterTest, KeepsAGlbsBinaryChunkByteForByte) {
  const std::vector<std::uint8_t> bin = {8, 0, 0, 0, 'B', 'I', 'N', 0, 1, 2, 3, 4, 5, 6, 7, 8};
  write_file_atomically(dir_ / "s.glb", join_glb(R"({"asset":{"version":"2.0"},"nodes":[{"name":"a"}]})", bin));
  write_extras(dir_ / "s.glb", dir_ / "t.glb", {{0, "sketchstage", "{\"importance\":3}"}});
  const std::vector<std::uint8_t> bytes = read_whole_file(dir_ / "t.glb");
  const GlbParts parts = split_glb(bytes, "t.glb");
  EXPECT_EQ(json::parse(parts.json)["nodes"][0]["extras"]["sketchstage"]["importance"], 3);
  EXPECT_EQ(std::vector<std::uint8_t>(parts.after_json.begin(), parts.after_json.end()), bin);
}

TEST_F(ExtrasWriterTest, RefusesWhatCannotHoldTheEdit) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["extras"] = 5;
  test::write_text(dir_ / "s.gltf", doc.dump());
  EXPECT_THROW(write_extras(dir_ / "s.gltf", dir_ / "s.gltf", {{0, "sketchstage", "{}"}}), GltfError);
  EXPECT_THROW(write_extras(dir_ / "s.gltf", dir_ / "s.gltf", {{9, "sketchstage", "{}"}}), GltfError);
  doc = test::quad_gltf();
  doc["buffers"][0]["uri"] = "s.bin";
  test::write_text(dir_ / "s.gltf", doc.dump());
  fs::create_directories(dir_ / "elsewhere");
  EXPECT_THROW(write_extras(dir_ / "s.gltf", dir_ / "elsewhere" / "s.gltf", {{0, "sketchstage", "{}"}}), GltfError);
}

}  // namespace
}  // namespace sks::gltf
