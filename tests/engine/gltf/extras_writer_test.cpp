#include "engine/gltf/extras_writer.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_loader.hpp"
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

TEST_F(ExtrasWriterTest, AnEditOfWhatIsAlreadyThereChangesNoByte) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["extras"] = {{"sketchstage", {{"importance", 9}}}};
  const std::string text = doc.dump(3) + "\n";
  test::write_text(dir_ / "s.gltf", text);
  write_extras(dir_ / "s.gltf", dir_ / "t.gltf", {{0, "sketchstage", "{ \"importance\" : 9 }"}});
  const std::vector<std::uint8_t> saved = read_whole_file(dir_ / "t.gltf");
  EXPECT_EQ(std::string(saved.begin(), saved.end()), text);
}

TEST_F(ExtrasWriterTest, AnEditIsWrittenInTheFilesOwnIndentation) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["extras"] = {{"sketchstage", {{"importance", 9}}}};
  test::write_text(dir_ / "s.gltf", doc.dump(3) + "\n");
  write_extras(dir_ / "s.gltf", dir_ / "s.gltf", {{0, "sketchstage", "{\"importance\":2,\"deformation\":{\"stretch\":1.5}}"}});
  const std::vector<std::uint8_t> saved = read_whole_file(dir_ / "s.gltf");
  const std::string text(saved.begin(), saved.end());
  EXPECT_NE(text.find("\n               \"importance\": 2,\n               \"deformation\": {\n                  \"stretch\": 1.5\n"),
            std::string::npos) << text;
  nlohmann::ordered_json expected = doc;
  expected["nodes"][0]["extras"]["sketchstage"] = {{"importance", 2}, {"deformation", {{"stretch", 1.5}}}};
  EXPECT_EQ(text, expected.dump(3) + "\n") << "as if the whole file had been written so";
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
  doc["buffers"][0]["uri"] = "s.bin";  // and no s.bin beside it
  test::write_text(dir_ / "s.gltf", doc.dump());
  fs::create_directories(dir_ / "elsewhere");
  EXPECT_THROW(write_extras(dir_ / "s.gltf", dir_ / "elsewhere" / "s.gltf", {{0, "sketchstage", "{}"}}), GltfError);
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "s.gltf"));
}

// The quad with its buffer in `s.bin` beside it, and a texture in a subfolder.
class SceneWithFiles : public ExtrasWriterTest {
 protected:
  void SetUp() override {
    ExtrasWriterTest::SetUp();
    doc_ = test::quad_gltf();
    const std::string uri = doc_["buffers"][0]["uri"];
    bin_ = decoded(uri.substr(uri.find(',') + 1));
    doc_["buffers"][0]["uri"] = "s.bin";
    doc_["images"] = json::array({{{"uri", "tex/wall%20a.png"}}});
    write_file_atomically(dir_ / "s.bin", bin_);
    fs::create_directories(dir_ / "tex");
    test::write_text(dir_ / "tex" / "wall a.png", "not really a png");
    test::write_text(dir_ / "s.gltf", doc_.dump(2));
    fs::create_directories(dir_ / "elsewhere");
  }
  static std::vector<std::uint8_t> decoded(const std::string& base64) {
    std::vector<std::uint8_t> out;
    std::uint32_t bits = 0;
    int count = 0;
    for (const char c : base64) {
      const auto at = std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/").find(c);
      if (at == std::string::npos) break;
      bits = bits << 6 | static_cast<std::uint32_t>(at);
      if ((count += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (count -= 8)));
    }
    return out;
  }
  json doc_;
  std::vector<std::uint8_t> bin_;
};

TEST_F(SceneWithFiles, SavedInAnotherFolderItsFilesGoBesideItAndItOpens) {
  write_extras(dir_ / "s.gltf", dir_ / "elsewhere" / "t.gltf", {{0, "sketchstage", "{\"importance\":4}"}});
  EXPECT_EQ(read_whole_file(dir_ / "elsewhere" / "s.bin"), bin_);
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere" / "tex" / "wall a.png"));
  const Scene scene = load_gltf(dir_ / "elsewhere" / "t.gltf");
  EXPECT_EQ(scene.nodes.size(), 2u);
  write_extras(dir_ / "s.gltf", dir_ / "elsewhere" / "u.gltf", {});
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere" / "u.gltf")) << "the same files already there are no conflict";
}

TEST_F(SceneWithFiles, ADifferentFileOfTheSameNameIsNeverOverwritten) {
  test::write_text(dir_ / "elsewhere" / "s.bin", "someone else's");
  try {
    write_extras(dir_ / "s.gltf", dir_ / "elsewhere" / "t.gltf", {});
    FAIL() << "saved";
  } catch (const GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("a different file is already there"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "t.gltf")) << "refused before anything was written";
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "tex"));
  std::ifstream kept(dir_ / "elsewhere" / "s.bin");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "someone else's");
}

TEST_F(SceneWithFiles, AGlbNameWritesAGlbWithTheBufferInside) {
  write_extras(dir_ / "s.gltf", dir_ / "elsewhere" / "t.glb", {{0, "sketchstage", "{\"importance\":4}"}});
  const std::vector<std::uint8_t> bytes = read_whole_file(dir_ / "elsewhere" / "t.glb");
  const GlbParts parts = split_glb(bytes, "t.glb");
  EXPECT_EQ(std::vector<std::uint8_t>(parts.bin.begin(), parts.bin.begin() + static_cast<std::ptrdiff_t>(bin_.size())), bin_);
  EXPECT_FALSE(json::parse(parts.json)["buffers"][0].contains("uri"));
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere" / "s.bin")) << "the buffer is in the GLB";
  EXPECT_EQ(load_gltf(dir_ / "elsewhere" / "t.glb").nodes.size(), 2u);

  // And back: a .gltf name for a GLB writes its BIN chunk beside it.
  write_extras(dir_ / "elsewhere" / "t.glb", dir_ / "back.gltf", {});
  EXPECT_EQ(read_json(dir_ / "back.gltf")["buffers"][0]["uri"], "back.bin");
  const std::vector<std::uint8_t> back = read_whole_file(dir_ / "back.bin");
  EXPECT_EQ(std::vector<std::uint8_t>(back.begin(), back.begin() + static_cast<std::ptrdiff_t>(bin_.size())), bin_);
  EXPECT_EQ(load_gltf(dir_ / "back.gltf").nodes.size(), 2u);
}

}  // namespace
}  // namespace sks::gltf
