#include "engine/gltf/material_reader.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The start of a PNG: its signature and the IHDR chunk's length and type.
const std::vector<std::uint8_t> some_bytes = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 1, 2, 3};

class MaterialReaderTest : public test::SceneFolderTest {
 protected:
  Scene load(const json& doc) {
    test::write_text(dir_ / "scene.gltf", doc.dump());
    return load_gltf(dir_ / "scene.gltf");
  }
  std::string error_of(const json& doc) {
    try {
      load(doc);
    } catch (const GltfError& e) {
      return e.what();
    }
    return "";
  }
  std::string file() const { return (dir_ / "scene.gltf").string(); }
};

TEST_F(MaterialReaderTest, ReadsTheTextureItsImageAndTheCoordinates) {
  const Scene scene = load(test::textured_quad_gltf(some_bytes));
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "logo");
  EXPECT_EQ(scene.materials[0].base_color_texture.image, 0);
  EXPECT_EQ(scene.materials[0].base_color, glm::vec4(1.0f));
  ASSERT_EQ(scene.images.size(), 1u);
  EXPECT_EQ(scene.images[0].encoded, some_bytes) << "kept as the file holds it, not decoded";
  EXPECT_EQ(scene.images[0].pointer, "/images/0");
  const TriangleMesh& mesh = *scene.nodes[0].mesh;
  ASSERT_EQ(mesh.uvs.size(), 4u);
  EXPECT_EQ(mesh.uvs[0], glm::vec2(0, 1));
  EXPECT_EQ(mesh.uvs[2], glm::vec2(1, 0));
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(mesh.parts[0].material, 0);
  EXPECT_EQ(mesh.parts[0].index_count, 6u);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST_F(MaterialReaderTest, ReadsAlphaSidesEmissionAndWrapModes) {
  json doc = test::textured_quad_gltf(some_bytes);
  json& m = doc["materials"][0];
  m["alphaMode"] = "MASK";
  m["alphaCutoff"] = 0.3;
  m["doubleSided"] = true;
  m["emissiveFactor"] = {0.5, 0.25, 0};
  m["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 4.0;
  m["pbrMetallicRoughness"]["baseColorFactor"] = {0.5, 0.5, 1, 0.8};
  doc["samplers"][0] = {{"wrapS", 33071}, {"wrapT", 33648}};
  const Material material = load(doc).materials[0];
  EXPECT_EQ(material.alpha_mode, AlphaMode::mask);
  EXPECT_FLOAT_EQ(material.alpha_cutoff, 0.3f);
  EXPECT_TRUE(material.double_sided);
  EXPECT_EQ(material.emissive, glm::vec3(2.0f, 1.0f, 0.0f));
  EXPECT_EQ(material.base_color, glm::vec4(0.5f, 0.5f, 1.0f, 0.8f));
  EXPECT_EQ(material.base_color_texture.wrap_s, 33071);
  EXPECT_EQ(material.base_color_texture.wrap_t, 33648);

  doc["materials"][0]["alphaMode"] = "BLEND";
  EXPECT_EQ(load(doc).materials[0].alpha_mode, AlphaMode::blend);
}

TEST_F(MaterialReaderTest, ReadsATextureTransform) {
  json doc = test::textured_quad_gltf(some_bytes);
  json& info = doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"];
  info["extensions"]["KHR_texture_transform"] = {{"offset", {0.5, -0.25}}, {"rotation", 1.5}, {"scale", {2, 3}}};
  doc["extensionsUsed"] = {"KHR_texture_transform"};
  const Scene scene = load(doc);
  const TextureUse& use = scene.materials[0].base_color_texture;
  EXPECT_EQ(use.offset, glm::vec2(0.5f, -0.25f));
  EXPECT_FLOAT_EQ(use.rotation, 1.5f);
  EXPECT_EQ(use.scale, glm::vec2(2.0f, 3.0f));
  EXPECT_TRUE(scene.warnings.empty());

  info["extensions"]["KHR_texture_transform"]["texCoord"] = 1;
  EXPECT_EQ(load(doc).warnings.size(), 1u) << "a second coordinate set is drawn with the first";
  info["extensions"]["KHR_texture_transform"] = {{"offset", {0.5}}};
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/offset: "
                                    "must be 2 finite numbers");
  info["extensions"]["KHR_texture_transform"] = {{"rotation", "half"}};
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/pbrMetallicRoughness/baseColorTexture/extensions/KHR_texture_transform/rotation: "
                                    "must be a finite number");
}

TEST_F(MaterialReaderTest, ReadsTheNormalTextureAndItsScale) {
  json doc = test::textured_quad_gltf(some_bytes);
  doc["materials"][0]["normalTexture"] = {{"index", 0}, {"scale", 0.5}};
  Material material = load(doc).materials[0];
  EXPECT_EQ(material.normal_texture.image, 0);
  EXPECT_FLOAT_EQ(material.normal_scale, 0.5f);
  doc["materials"][0]["normalTexture"].erase("scale");
  EXPECT_FLOAT_EQ(load(doc).materials[0].normal_scale, 1.0f) << "glTF's default";
  doc["materials"][0]["normalTexture"]["index"] = 4;
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/normalTexture/index: texture 4 does not exist");
}

TEST_F(MaterialReaderTest, PrimitivesWithTheirOwnMaterialsMakeParts) {
  json doc = test::textured_quad_gltf(some_bytes);
  json second = doc["meshes"][0]["primitives"][0];
  second["material"] = 1;
  doc["meshes"][0]["primitives"].push_back(second);
  doc["meshes"][0]["primitives"].push_back(second);  // the same material again: the same part
  second.erase("material");
  second["attributes"].erase("TEXCOORD_0");
  doc["meshes"][0]["primitives"].push_back(second);
  doc["materials"].push_back({{"name", "glass"}, {"alphaMode", "BLEND"}});
  const Scene scene = load(doc);
  const TriangleMesh& mesh = *scene.nodes[0].mesh;
  ASSERT_EQ(mesh.parts.size(), 3u);
  EXPECT_EQ(mesh.parts[0].material, 0);
  EXPECT_EQ(mesh.parts[1].material, 1);
  EXPECT_EQ(mesh.parts[1].first_index, 6u);
  EXPECT_EQ(mesh.parts[1].index_count, 12u);
  EXPECT_EQ(mesh.parts[2].material, -1);
  EXPECT_EQ(mesh.uvs.size(), mesh.positions.size()) << "the primitive without coordinates gets zeros";
  EXPECT_EQ(mesh.uvs.back(), glm::vec2(0.0f));
}

TEST_F(MaterialReaderTest, ReadsNormalizedByteCoordinates) {
  json doc = test::textured_quad_gltf(some_bytes);
  // The same buffer's index bytes (0 0 1 0 2 0 0 0) read as eight normalized bytes.
  doc["accessors"][2] = {{"bufferView", 1}, {"componentType", 5121}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}};
  const TriangleMesh mesh = *load(doc).nodes[0].mesh;
  EXPECT_EQ(mesh.uvs[0], glm::vec2(0.0f, 0.0f));
  EXPECT_FLOAT_EQ(mesh.uvs[1].x, 1.0f / 255.0f);
  doc["accessors"][2]["normalized"] = false;
  EXPECT_NE(error_of(doc).find("/accessors/2/componentType: texture coordinates must be FLOAT, or normalized"), std::string::npos);
}

TEST_F(MaterialReaderTest, NamesEachFaultWithItsPointer) {
  json doc = test::textured_quad_gltf(some_bytes);
  doc["materials"][0]["alphaMode"] = "SHINY";
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/alphaMode: must be OPAQUE, MASK or BLEND");

  doc = test::textured_quad_gltf(some_bytes);
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 5;
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/pbrMetallicRoughness/baseColorTexture/index: texture 5 does not exist");

  doc = test::textured_quad_gltf(some_bytes);
  doc["samplers"][0]["wrapS"] = 7;
  EXPECT_EQ(error_of(doc), file() + ": /samplers/0/wrapS: 7 is not a wrap mode (33071, 33648 or 10497)");

  doc = test::textured_quad_gltf(some_bytes);
  doc["materials"][0]["emissiveFactor"] = {2, 0, 0};
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/emissiveFactor: numbers must be 0 to 1");

  doc = test::textured_quad_gltf(some_bytes);
  doc["materials"][0]["doubleSided"] = "yes";
  EXPECT_EQ(error_of(doc), file() + ": /materials/0/doubleSided: expected true or false");

  doc = test::textured_quad_gltf(some_bytes);
  doc["textures"][0]["source"] = 3;
  EXPECT_EQ(error_of(doc), file() + ": /textures/0/source: image 3 does not exist");
}

TEST_F(MaterialReaderTest, WarnsOfWhatIsDrawnWithoutAndLoadsTheRest) {
  json doc = test::textured_quad_gltf(some_bytes);
  doc["images"][0] = {{"uri", "absent.png"}};
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
  doc["images"].push_back({{"uri", "../outside.png"}});
  const Scene scene = load(doc);
  ASSERT_EQ(scene.warnings.size(), 4u);
  EXPECT_EQ(scene.warnings[0], file() + ": /materials/0/pbrMetallicRoughness/baseColorTexture/texCoord: only TEXCOORD_0 is drawn; "
                                        "this texture is drawn with it");
  EXPECT_EQ(scene.warnings[1], file() + ": /meshes/0/primitives/0/material: its textures ask for more texture coordinate sets than "
                                        "the primitive has");
  EXPECT_EQ(scene.warnings[2], file() + ": /images/0/uri: 'absent.png' is not found beside the file; drawn without it");
  EXPECT_EQ(scene.warnings[3], file() + ": /images/1/uri: '../outside.png' leaves the file's folder (..); drawn without it");
  EXPECT_TRUE(scene.images[0].encoded.empty());
  EXPECT_EQ(scene.nodes[0].mesh->indices.size(), 6u);
}

TEST_F(MaterialReaderTest, ReadsAnImageFileBesideTheGltf) {
  json doc = test::textured_quad_gltf(some_bytes);
  doc["images"][0] = {{"uri", "tex/wall%20a.png"}};
  fs::create_directories(dir_ / "tex");
  test::write_text(dir_ / "tex" / "wall a.png", std::string(some_bytes.begin(), some_bytes.end()));
  const Scene scene = load(doc);
  EXPECT_EQ(scene.images[0].encoded, some_bytes);
  EXPECT_EQ(scene.images[0].name, "tex/wall%20a.png");
  EXPECT_TRUE(scene.warnings.empty());
}

TEST_F(MaterialReaderTest, AKhronosSampleKeepsItsEmbeddedImage) {
  const fs::path path = test::shared_gltf_dir() / "positive" / "BoxTextured" / "glTF-Binary" / "BoxTextured.glb";
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/data is absent: " << path;
  const Scene scene = load_gltf(path);
  ASSERT_EQ(scene.images.size(), 1u);
  ASSERT_GE(scene.images[0].encoded.size(), 8u);
  EXPECT_EQ(scene.images[0].encoded[1], 'P') << "the PNG from the GLB's binary chunk";
  EXPECT_EQ(scene.materials[0].base_color_texture.image, 0);
  EXPECT_EQ(scene.nodes.back().mesh->uvs.size(), scene.nodes.back().mesh->positions.size());
}

}  // namespace
}  // namespace sks::gltf
