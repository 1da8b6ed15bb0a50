#include "engine/gltf/gltf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class GltfLoaderTest : public test::SceneFolderTest {
 protected:
  // The loader's message for `doc`, or "" when it loads.
  std::string error_of(const json& doc) {
    const fs::path path = dir_ / "scene.gltf";
    test::write_text(path, doc.dump());
    try {
      load_gltf(path);
    } catch (const GltfError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(GltfLoaderTest, ReadsTheQuadInWorldSpace) {
  test::write_text(dir_ / "scene.gltf", test::quad_gltf().dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  ASSERT_EQ(scene.nodes.size(), 2u);
  ASSERT_TRUE(scene.nodes[0].mesh);
  EXPECT_EQ(scene.nodes[0].mesh->indices.size(), 6u);
  EXPECT_EQ(scene.nodes[0].mesh->positions[1], glm::vec3(11, 0, 0));  // the node's translation applied
  EXPECT_TRUE(scene.nodes[1].camera);
}

TEST_F(GltfLoaderTest, ComposesTheHierarchyAndFlipsMirroredWinding) {
  json doc = test::quad_gltf();
  doc["scenes"][0]["nodes"] = {2};
  doc["nodes"].push_back({{"name", "parent"}, {"scale", {-1, 1, 1}}, {"translation", {0, 5, 0}}, {"children", {0, 1}}});
  test::write_text(dir_ / "scene.gltf", doc.dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  const TriangleMesh& mesh = *scene.nodes[0].mesh;
  EXPECT_EQ(mesh.positions[1], glm::vec3(-11, 5, 0));
  EXPECT_EQ(mesh.indices[1], 2u);  // 0 1 2 became 0 2 1, so the face still points out
}

TEST_F(GltfLoaderTest, NamesEachFaultWithItsPointer) {
  json doc = test::quad_gltf();
  doc["accessors"][0]["count"] = 5;
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() +
                               ": /accessors/0: byteOffset + stride*(count-1) + element size exceeds bufferView 0 (0 + 12*4 + 12 > 48)");

  doc = test::quad_gltf();
  doc["bufferViews"][1]["byteLength"] = 20;
  EXPECT_NE(error_of(doc).find("/bufferViews/1: byteOffset + byteLength exceeds buffer 0 (48 + 20 > 60)"), std::string::npos);

  doc = test::quad_gltf();
  doc["bufferViews"][0]["byteStride"] = 8;
  EXPECT_NE(error_of(doc).find("/bufferViews/0/byteStride: 8 is smaller than"), std::string::npos);

  doc = test::quad_gltf();
  doc["accessors"][0]["componentType"] = 5123;
  EXPECT_NE(error_of(doc).find("/accessors/0/componentType: positions must be FLOAT"), std::string::npos);

  doc = test::quad_gltf();
  doc["accessors"][1]["count"] = 5;
  EXPECT_NE(error_of(doc).find("/meshes/0/primitives/0: 5 vertices do not make whole triangles"), std::string::npos);

  doc = test::quad_gltf();
  doc["nodes"][0]["mesh"] = 3;
  EXPECT_NE(error_of(doc).find("/nodes/0/mesh: mesh 3 does not exist"), std::string::npos);
}

TEST_F(GltfLoaderTest, RefusesIndicesBeyondTheVertices) {
  json doc = test::quad_gltf();
  doc["accessors"][0]["count"] = 3;  // three vertices; index 3 is used
  EXPECT_NE(error_of(doc).find("/accessors/1: index 5 is 3, not below the vertex count 3"), std::string::npos);
}

TEST_F(GltfLoaderTest, RefusesPositionsThatAreNotFinite) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_NE(error_of(test::quad_gltf({0, 0, 0, 1, 0, 0, inf, 1, 0, 0, 1, 0})).find("/accessors/0: element 2 is not finite"),
            std::string::npos);
  EXPECT_NE(error_of(test::quad_gltf({0, 0, 0, 1, 0, 0, 1, std::nanf(""), 0, 0, 1, 0})).find("not finite"), std::string::npos);
}

TEST_F(GltfLoaderTest, RefusesCyclesAndSecondParents) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["children"] = {1};
  doc["nodes"][1]["children"] = {0};
  EXPECT_NE(error_of(doc).find("the node hierarchy has a cycle"), std::string::npos);

  doc = test::quad_gltf();
  doc["nodes"].push_back({{"children", {1}}});
  doc["nodes"].push_back({{"children", {1}}});
  EXPECT_NE(error_of(doc).find("/nodes/3/children/0: node 1 already has parent 2"), std::string::npos);
}

TEST_F(GltfLoaderTest, NeverReadsOutsideTheFolder) {
  for (const char* uri : {"/etc/passwd", "../outside.bin", "sub/../../outside.bin", "%2e%2e/outside.bin", "http://example.com/a.bin",
                          "file:///etc/passwd", "C:\\\\a.bin"}) {
    json doc = test::quad_gltf();
    doc["buffers"][0]["uri"] = uri;
    EXPECT_NE(error_of(doc).find("/buffers/0/uri: "), std::string::npos) << uri;
  }
  // A link inside the folder that points out of it is refused when tinygltf opens it.
  test::write_text(dir_.parent_path() / ("sks-outside-" + std::to_string(::getpid()) + ".bin"), std::string(60, '\0'));
  fs::create_symlink(dir_.parent_path() / ("sks-outside-" + std::to_string(::getpid()) + ".bin"), dir_ / "link.bin");
  json doc = test::quad_gltf();
  doc["buffers"][0]["uri"] = "link.bin";
  EXPECT_NE(error_of(doc).find("tinygltf"), std::string::npos);
  fs::remove(dir_.parent_path() / ("sks-outside-" + std::to_string(::getpid()) + ".bin"));
}

TEST_F(GltfLoaderTest, ReadsAnExternalBufferBesideTheFile) {
  json doc = test::quad_gltf();
  doc["buffers"][0]["uri"] = "quad.bin";
  std::string bytes(60, '\0');
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::memcpy(bytes.data(), positions, 48);
  std::memcpy(bytes.data() + 48, indices, 12);
  test::write_text(dir_ / "quad.bin", bytes);
  EXPECT_EQ(error_of(doc), "");
  fs::remove(dir_ / "quad.bin");
  EXPECT_NE(error_of(doc).find("/buffers/0/uri: 'quad.bin' is not found beside the file"), std::string::npos);
}

TEST_F(GltfLoaderTest, SurvivesWhatMakesTinygltfThrow) {
  json doc = test::quad_gltf();
  doc["images"] = {{{"uri", "%!QAAAQAAA5"}}};  // tinygltf issue 416: std::bad_alloc
  EXPECT_NE(error_of(doc).find("/images/0/uri: malformed percent escape"), std::string::npos);
  std::string deep(100, '[');
  EXPECT_NE(error_of(json::parse("{\"asset\":{\"version\":\"2.0\"},\"extras\":" + deep + std::string(100, ']') + "}")).find("nested deeper"),
            std::string::npos);
}

TEST_F(GltfLoaderTest, BytesInMemoryMayNotReferToFiles) {
  json doc = test::quad_gltf();
  const std::string text = doc.dump();
  EXPECT_EQ(load_gltf_bytes(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), "mem.gltf").nodes.size(), 2u);
  doc["buffers"][0]["uri"] = "quad.bin";
  const std::string external = doc.dump();
  EXPECT_THROW(load_gltf_bytes(std::span(reinterpret_cast<const std::uint8_t*>(external.data()), external.size()), "mem.gltf"),
               GltfError);
}

// ../shared/data/gltf: the Khronos samples load, the malformed files are refused with the file
// named, and nothing crashes (tools/fuzz.sh and the ASan build run the same files).
TEST(GltfSharedData, EveryPositiveSampleLoads) {
  const fs::path dir = test::shared_gltf_dir() / "positive";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no glTF samples at " << dir.string();
  int loaded = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    EXPECT_NO_THROW(load_gltf(entry.path())) << entry.path();
    ++loaded;
  }
  EXPECT_EQ(loaded, 7);
}

TEST(GltfSharedData, MalformedFilesAreRefusedWithTheirFault) {
  const fs::path dir = test::shared_gltf_dir() / "negative";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no malformed glTF files at " << dir.string();
  // Files that are not malformed: the SDK's valid edge cases and tinygltf's regressions.
  const std::vector<std::string> valid = {"BoxInterleaved.glb", "CubeNoBuffer.glb", "SimpleSparseAccessor.gltf", "issue-492.glb",
                                          "zero-sized-bin-chunk-issue-440.glb"};
  for (const char* sub : {"gltf-sdk", "tinygltf"})
    for (const auto& entry : fs::recursive_directory_iterator(dir / sub)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".gltf" && ext != ".glb") continue;
      const bool ok = std::find(valid.begin(), valid.end(), entry.path().filename().string()) != valid.end();
      try {
        load_gltf(entry.path());
        EXPECT_TRUE(ok) << entry.path() << " loaded";
      } catch (const GltfError& e) {
        EXPECT_FALSE(ok) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
      }
    }
}

// The glTF-Validator's own test files, each with its report: a file whose report has an error in
// what a presentation reads (container, JSON, buffers, accessors, meshes, nodes, cameras) must be
// refused; faults in what is never read (animations, skins, textures, declared min/max, schema
// niceties) may pass. Valid files load, but for the few that go beyond tinygltf 2.7 or this loader.
TEST(GltfSharedData, ValidatorFilesAgreeWithTheirReports) {
  const fs::path dir = test::shared_gltf_dir() / "negative" / "gltf-validator" / "test" / "base" / "data";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no glTF-Validator files at " << dir.string();
  const std::vector<std::string> must_refuse = {
      "ACCESSOR_INDEX_OOB", "ACCESSOR_INVALID_FLOAT", "ACCESSOR_TOO_LONG", "BUFFER_VIEW_TOO_LONG", "NODE_LOOP",
      "NODE_PARENT_OVERRIDE", "ACCESSOR_OFFSET_ALIGNMENT", "ACCESSOR_TOTAL_OFFSET_ALIGNMENT", "ACCESSOR_SMALL_BYTESTRIDE",
      "ACCESSOR_SPARSE_COUNT_OUT_OF_RANGE", "CAMERA_ZFAR_LEQUAL_ZNEAR", "CAMERA_XMAG_YMAG_ZERO", "INVALID_JSON",
      "ACCESSOR_INDEX_PRIMITIVE_RESTART", "SCENE_NON_ROOT_NODE", "BUFFER_VIEW_INVALID_BYTE_STRIDE",
      "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT", "ROTATION_NON_UNIT", "UNKNOWN_ASSET_MAJOR_VERSION", "BUFFER_MISSING_GLB_DATA",
      "BUFFER_BYTE_LENGTH_MISMATCH"};
  const std::vector<std::string> valid_but_refused = {
      "accessor/unknown_type.gltf",          // tinygltf 2.7 refuses unknown accessor types
      "mesh/valid.gltf",                     // tinygltf 2.7 refuses accessors without a buffer view
      "buffer/data_uri.glb",                 // tinygltf 2.7 takes a GLB's data: buffer for a file name
      "buffer/non_relative_uri.gltf",        // a URL: never followed
      "image/valid.gltf",                    // its buffer file is not among the samples
      "glb/extra_data.glb",                  // bytes past the GLB's stated length
      "accessor/valid.gltf", "buffer/custom_property.gltf", "buffer/valid_placeholder.glb", "json/integer_written_as_float.gltf",
      "root/named_objects.gltf", "root/unused_objects.gltf"};  // a .gltf buffer without a uri
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    ++files;
    std::ifstream report_file(entry.path().string() + ".report.json");
    // One report quotes a number beyond double range (1e309), which nlohmann refuses by default.
    const json report = json::parse(report_file, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << entry.path();
    bool required = false;
    for (const json& m : report["issues"]["messages"]) {
      if (m["severity"] != 0) continue;
      const std::string code = m["code"];
      const std::string pointer = m.value("pointer", "");
      required |= code.rfind("GLB_", 0) == 0 ||
                  std::find(must_refuse.begin(), must_refuse.end(), code) != must_refuse.end() ||
                  (code == "UNRESOLVED_REFERENCE" && pointer.find("targets") == std::string::npos && pointer.find("skin") == std::string::npos &&
                   (pointer.rfind("/accessors", 0) == 0 || pointer.rfind("/bufferViews", 0) == 0 || pointer.rfind("/meshes", 0) == 0 ||
                    pointer.rfind("/nodes", 0) == 0 || pointer.rfind("/scene", 0) == 0));
    }
    const std::string name = fs::relative(entry.path(), dir).string();
    const bool valid = report["issues"]["numErrors"] == 0;
    const bool known = std::find(valid_but_refused.begin(), valid_but_refused.end(), name) != valid_but_refused.end();
    try {
      load_gltf(entry.path());
      EXPECT_FALSE(required) << name << " loaded, but its report has an error in what is read";
      EXPECT_FALSE(known) << name << " now loads: take it off the list";
    } catch (const GltfError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
      EXPECT_TRUE(!valid || known) << "a valid file is refused: " << e.what();
    }
  }
  EXPECT_GT(files, 250);
}

}  // namespace
}  // namespace sks::gltf
