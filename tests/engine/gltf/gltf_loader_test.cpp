#include "engine/gltf/gltf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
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

TEST_F(GltfLoaderTest, ReadsTheQuadAndWhereItsNodePlacesIt) {
  test::write_text(dir_ / "scene.gltf", test::quad_gltf().dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  ASSERT_EQ(scene.nodes.size(), 2u);
  ASSERT_TRUE(scene.nodes[0].mesh);
  EXPECT_EQ(scene.nodes[0].mesh->indices.size(), 6u);
  EXPECT_EQ(scene.nodes[0].mesh->positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(glm::dvec3(scene.nodes[0].world * glm::dvec4(1, 0, 0, 1)), glm::dvec3(11, 0, 0));  // the node's translation
  EXPECT_TRUE(scene.nodes[1].camera);
}

TEST_F(GltfLoaderTest, ComposesTheHierarchyAndFlipsMirroredWinding) {
  json doc = test::quad_gltf();
  doc["scenes"][0]["nodes"] = {2};
  doc["nodes"].push_back({{"name", "parent"}, {"scale", {-1, 1, 1}}, {"translation", {0, 5, 0}}, {"children", {0, 1}}});
  test::write_text(dir_ / "scene.gltf", doc.dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  const TriangleMesh& mesh = *scene.nodes[0].mesh;
  EXPECT_EQ(glm::dvec3(scene.nodes[0].world * glm::dvec4(glm::dvec3(mesh.positions[1]), 1.0)), glm::dvec3(-11, 5, 0));
  EXPECT_EQ(mesh.indices[1], 2u);  // 0 1 2 became 0 2 1, so the face still points out once placed
}

TEST_F(GltfLoaderTest, NodesThatShareAMeshShareItsTrianglesOncePerWinding) {
  json doc = test::quad_gltf();
  doc["nodes"].push_back({{"name", "copy"}, {"mesh", 0}, {"translation", {50, 0, 0}}});
  doc["nodes"].push_back({{"name", "mirror"}, {"mesh", 0}, {"scale", {-1, 1, 1}}});
  doc["scenes"][0]["nodes"] = {0, 1, 2, 3};
  test::write_text(dir_ / "scene.gltf", doc.dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  ASSERT_EQ(scene.nodes.size(), 4u);
  EXPECT_EQ(scene.nodes[0].mesh, scene.nodes[2].mesh) << "read once for both";
  ASSERT_NE(scene.nodes[3].mesh, nullptr);
  EXPECT_NE(scene.nodes[0].mesh, scene.nodes[3].mesh) << "the mirrored node's winding is flipped";
  EXPECT_EQ(scene.nodes[3].mesh->indices[1], scene.nodes[0].mesh->indices[2]);
}

TEST_F(GltfLoaderTest, ANodeThatPlacesAMeshPastFloatRangeIsRefused) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["scale"] = {1e38, 1, 1};
  doc["nodes"][0]["translation"] = {3e38, 0, 0};
  EXPECT_NE(error_of(doc).find("/nodes/0: places mesh 0 where its positions are not finite"), std::string::npos) << error_of(doc);
}

TEST_F(GltfLoaderTest, NamesEachFaultWithItsPointer) {
  json doc = test::quad_gltf();
  doc["accessors"][0]["count"] = 5;
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() +
                               ": /accessors/0: byteOffset + stride*(count-1) + element size exceeds bufferView 0 (0 + 12*4 + 12 > 48); "
                               "read as /meshes/0/primitives/0/attributes/POSITION");

  doc = test::quad_gltf();
  doc["bufferViews"][1]["byteLength"] = 20;
  EXPECT_NE(error_of(doc).find("/bufferViews/1/byteLength: byteOffset + byteLength exceeds buffer 0 (48 + 20 > 60)"), std::string::npos);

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
  // A link inside the folder that points out of it.
  test::write_text(dir_.parent_path() / ("sks-outside-" + std::to_string(::getpid()) + ".bin"), std::string(60, '\0'));
  fs::create_symlink(dir_.parent_path() / ("sks-outside-" + std::to_string(::getpid()) + ".bin"), dir_ / "link.bin");
  json doc = test::quad_gltf();
  doc["buffers"][0]["uri"] = "link.bin";
  EXPECT_NE(error_of(doc).find("/buffers/0/uri: 'link.bin' is a link that leads outside the scene's folder"), std::string::npos);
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

TEST_F(GltfLoaderTest, SurvivesMalformedUrisAndDeepNesting) {
  json doc = test::quad_gltf();
  doc["images"] = {{{"uri", "%!QAAAQAAA5"}}};  // tinygltf issue 416: std::bad_alloc in tinygltf's own parser
  test::write_text(dir_ / "scene.gltf", doc.dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("/images/0/uri: malformed percent escape in the URI; drawn without it"), std::string::npos) << scene.warnings[0];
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

// A Blender 3.6 export with NaN in one mesh's normals, which are worked out again anyway.
TEST_F(GltfLoaderTest, NanNormalsOpenWithAWarningNamingMeshAndAttribute) {
  json doc = test::quad_gltf();
  doc["meshes"][0]["name"] = "Circle.003";
  std::vector<std::uint8_t> bytes(60 + 48, 0);
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  const float normals[12] = {0, 0, 1, 0, 0, 1, std::nanf(""), 0, 1, 0, 0, 1};
  std::memcpy(bytes.data(), positions, 48);
  std::memcpy(bytes.data() + 48, indices, 12);
  std::memcpy(bytes.data() + 60, normals, 48);
  doc["buffers"][0] = {{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}};
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 48}});
  doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
  test::write_text(dir_ / "scene.gltf", doc.dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  EXPECT_EQ(scene.nodes[0].mesh->indices.size(), 6u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0], (dir_ / "scene.gltf").string() +
                                   ": /accessors/2: element 2 is not finite (NaN or infinity); it is /meshes/0 \"Circle.003\"/primitives/0/"
                                   "attributes/NORMAL, which is not read (normals are worked out from the positions): opened without it");
  // The same NaN in the positions is a fault in what is drawn.
  doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 2;
  doc["accessors"][2]["min"] = {0, 0, 1};
  doc["accessors"][2]["max"] = {0, 0, 1};
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() + ": /accessors/2: element 2 is not finite (NaN or infinity); read as "
                                                             "/meshes/0 \"Circle.003\"/primitives/0/attributes/POSITION");
}

TEST_F(GltfLoaderTest, MatrixWithTranslationIsRefusedWhereItIs) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() + ": /nodes/0: has both a matrix and translation, rotation or scale");
}

TEST_F(GltfLoaderTest, APositionBeyondItsDeclaredBoundsIsRefused) {
  json doc = test::quad_gltf({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  doc["accessors"][0]["max"] = {1, 0.5, 0};  // as if vertex 2 had been moved after export
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() + ": /accessors/0/max/1: position 2 has y = 1.000000, above the declared max "
                                                             "0.500000 (a damaged vertex?); read as /meshes/0/primitives/0/attributes/POSITION");
  doc["accessors"][0].erase("min");
  doc["accessors"][0].erase("max");
  test::write_text(dir_ / "scene.gltf", doc.dump());
  const Scene scene = load_gltf(dir_ / "scene.gltf");
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("/meshes/0/primitives/0/attributes/POSITION: accessor 0 has no min and max"), std::string::npos);
}

TEST_F(GltfLoaderTest, NamesARequiredExtensionItDoesNotRead) {
  json doc = test::quad_gltf();
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() +
                               ": /extensionsRequired/0: the file requires the extension KHR_draco_mesh_compression, which sketchstage "
                               "does not read (it reads EXT_mesh_gpu_instancing, KHR_lights_punctual, KHR_materials_emissive_strength and "
                               "KHR_texture_transform)");
}

TEST_F(GltfLoaderTest, ALightReferenceOfTheWrongTypeIsRefused) {
  json doc = test::quad_gltf();
  doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}}};
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  doc["nodes"][1]["extensions"]["KHR_lights_punctual"] = 0;
  EXPECT_EQ(error_of(doc), (dir_ / "scene.gltf").string() +
                               ": /nodes/1/extensions/KHR_lights_punctual: must be an object with the light's index, such as {\"light\": 0}");
}

TEST_F(GltfLoaderTest, AFileOfAnotherKindIsNamedAsSuch) {
  test::write_text(dir_ / "scene.glb", "glTx not really a container");
  try {
    load_gltf(dir_ / "scene.glb");
    ADD_FAILURE() << "loaded";
  } catch (const GltfError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "scene.glb").string() +
                                         ": byte 0: neither a GLB (it does not start with 'glTF') nor glTF JSON (it does not start with '{')");
  }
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
  // Faults only in what is drawn without (an image's buffer): opened, with a warning naming it.
  const std::vector<std::pair<std::string, std::string>> warned = {{"invalid-buffer-index.gltf", "/images/0"}};
  for (const char* sub : {"gltf-sdk", "tinygltf"})
    for (const auto& entry : fs::recursive_directory_iterator(dir / sub)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".gltf" && ext != ".glb") continue;
      const std::string name = entry.path().filename().string();
      const bool ok = std::find(valid.begin(), valid.end(), name) != valid.end();
      const auto warning = std::find_if(warned.begin(), warned.end(), [&](const auto& w) { return w.first == name; });
      try {
        const Scene scene = load_gltf(entry.path());
        EXPECT_TRUE(ok || warning != warned.end()) << entry.path() << " loaded";
        if (warning != warned.end()) {
          EXPECT_TRUE(std::any_of(scene.warnings.begin(), scene.warnings.end(),
                                  [&](const std::string& w) { return w.find(warning->second) != std::string::npos; }))
              << name;
        }
      } catch (const GltfError& e) {
        EXPECT_FALSE(ok || warning != warned.end()) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
      }
    }
}

// The glTF-Validator's own test files, each with its report. A valid file opens, but for those
// that cannot be (said precisely: a URL, a buffer with no data that a mesh needs). An invalid
// one is refused, or opens with a warning naming one of the places its report names; a fault of
// a kind that always lies in what is read (indices, the node tree, cameras, the container) is
// refused.
TEST(GltfSharedData, ValidatorFilesAgreeWithTheirReports) {
  const fs::path dir = test::shared_gltf_dir() / "negative" / "gltf-validator" / "test" / "base" / "data";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no glTF-Validator files at " << dir.string();
  const std::vector<std::string> must_refuse = {
      "ACCESSOR_INDEX_OOB", "ACCESSOR_INDEX_PRIMITIVE_RESTART", "NODE_LOOP", "NODE_PARENT_OVERRIDE", "CAMERA_ZFAR_LEQUAL_ZNEAR",
      "CAMERA_XMAG_YMAG_ZERO", "INVALID_JSON", "SCENE_NON_ROOT_NODE", "ROTATION_NON_UNIT", "UNKNOWN_ASSET_MAJOR_VERSION"};
  const std::vector<std::pair<std::string, std::string>> valid_but_refused = {
      {"root/named_objects.gltf", "/buffers/0: has no data"},
      {"root/unused_objects.gltf", "/buffers/0: has no data"}};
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
    std::vector<std::string> places;
    for (const json& m : report["issues"]["messages"]) {
      if (m["severity"] != 0) continue;
      const std::string code = m["code"];
      places.push_back(m.value("pointer", ""));
      required |= code.rfind("GLB_", 0) == 0 || std::find(must_refuse.begin(), must_refuse.end(), code) != must_refuse.end();
    }
    const std::string name = fs::relative(entry.path(), dir).string();
    const bool valid = places.empty();
    const auto known = std::find_if(valid_but_refused.begin(), valid_but_refused.end(), [&](const auto& k) { return k.first == name; });
    try {
      const Scene scene = load_gltf(entry.path());
      EXPECT_FALSE(required) << name << " loaded, but its report has an error in what is read";
      EXPECT_TRUE(known == valid_but_refused.end()) << name << " now loads: take it off the list";
      const bool placed = std::any_of(scene.warnings.begin(), scene.warnings.end(), [&](const std::string& w) {
        return std::any_of(places.begin(), places.end(), [&](const std::string& p) { return !p.empty() && w.find(": " + p) != std::string::npos; });
      });
      EXPECT_TRUE(valid || placed) << name << " loaded without a warning at any of its report's places, such as " << places[0];
    } catch (const GltfError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
      if (known != valid_but_refused.end()) {
        EXPECT_NE(std::string(e.what()).find(known->second), std::string::npos) << e.what();
      } else {
        EXPECT_FALSE(valid) << "a valid file is refused: " << e.what();
      }
    }
  }
  EXPECT_GT(files, 250);
}

}  // namespace
}  // namespace sks::gltf
