// The scene renderer's materials, pixel by pixel: base colour textures where the coordinates put
// them, cut-outs that let the ground through and cast only where solid, see-through glass,
// emission at night, one side or both, normal maps, and a Khronos sample's own texture.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "components/sun.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/content_hash.hpp"
#include "engine/gfx/image_io.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/presentation/scene/auto_framing.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/render/scene_renderer.hpp"
#include "tests/support/gltf_samples.hpp"
#include "tests/support/test_sites.hpp"

namespace sks::render {
namespace {

namespace fs = std::filesystem;

constexpr int size = 160;

// An image of four quadrants (top-left, top-right, bottom-left, bottom-right), each `side` pixels,
// as PNG bytes; RGBA8 straight alpha.
std::vector<std::uint8_t> quadrant_png(const std::uint8_t (&colours)[4][4], int side = 8) {
  const int n = 2 * side;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(n * n * 4));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int q = (y >= side ? 2 : 0) + (x >= side ? 1 : 0);
      for (int c = 0; c < 4; ++c) pixels[static_cast<std::size_t>((y * n + x) * 4 + c)] = colours[q][c];
    }
  const fs::path path = fs::temp_directory_path() / ("sks-quadrants-" + std::to_string(::getpid()) + ".png");
  gfx::write_png(path, n, n, pixels);
  std::vector<std::uint8_t> bytes = read_whole_file(path);
  fs::remove(path);
  return bytes;
}

SurfaceTexture texture_of(std::vector<std::uint8_t> bytes, const std::string& name = "quadrants.png") {
  auto image = std::make_shared<EncodedImage>();
  image->name = name;
  image->bytes = std::move(bytes);
  SurfaceTexture texture;
  texture.image_hash = content_hash(image->bytes);
  texture.image = std::move(image);
  return texture;
}

game::SceneBuilding building_of(MeshShape mesh, const SurfaceMaterial& material) {
  game::SceneBuilding b;
  b.building.name = "piece";
  b.mesh = test::painted(std::move(mesh), material);
  return b;
}

// Renders `site` straight down over 40 m (4 px a metre), the sun as given, without shadows
// unless asked.
class MaterialRendering : public ::testing::Test {
 protected:
  gfx::Rgba8Image render(game::PresentationScene site, bool shadows = false) {
    site.viewpoints = {test::straight_down(20.0f)};
    ecs::World world;
    game::add_scene_to_world(world, site);
    SceneRenderer renderer(context_.gl(), 1024);
    SceneRenderOptions options;
    options.shadows = shadows;
    options.viewpoint = 0u;
    renderer.render(world, size, size, options);
    warnings_ = renderer.take_warnings();
    decodes_ = renderer.texture_decode_count();
    return context_.read_pixels();
  }
  // The pixel over ground point (x, z), metres.
  static const std::uint8_t* at(const gfx::Rgba8Image& image, float x, float z) {
    return image.pixel(static_cast<int>((x + 20.0f) * 4.0f), static_cast<int>((z + 20.0f) * 4.0f));
  }

  platform::HeadlessContext context_{{size, size}};
  std::vector<std::string> warnings_;
  std::size_t decodes_ = 0;
};

game::PresentationScene green_ground() {
  game::PresentationScene site;
  site.scenery.push_back(test::ground_square(60.0f, {0.01f, 0.3f, 0.01f, 1.0f}));
  site.sun.direction = glm::normalize(glm::vec3(0.0f, -1.0f, 0.0f));
  return site;
}

TEST_F(MaterialRendering, ATextureShowsWhereItsCoordinatesPutIt) {
  const std::uint8_t colours[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  SurfaceMaterial material;
  material.base_color_texture = texture_of(quadrant_png(colours));
  game::PresentationScene site = green_ground();
  site.buildings.push_back(building_of(test::square_shape(10.0f, 1.0f), material));
  const gfx::Rgba8Image image = render(site);
  const std::uint8_t* north_west = at(image, -5, -5);
  const std::uint8_t* north_east = at(image, 5, -5);
  const std::uint8_t* south_west = at(image, -5, 5);
  const std::uint8_t* south_east = at(image, 5, 5);
  EXPECT_GT(north_west[0], 2 * north_west[1]) << "red at the image's top-left";
  EXPECT_GT(north_east[1], 2 * north_east[0]) << "green at its top-right";
  EXPECT_GT(south_west[2], 2 * south_west[0]) << "blue at its bottom-left";
  EXPECT_GT(std::min({south_east[0], south_east[1], south_east[2]}), 150) << "white at its bottom-right";
  EXPECT_EQ(decodes_, 1u);
  EXPECT_TRUE(warnings_.empty());
}

// KHR_texture_transform moves the coordinates before the image is sampled: half the image
// across, or a quarter turn (the ratified matrix: (u, v) becomes (-v, u), repeated).
TEST_F(MaterialRendering, ATextureTransformMovesTheImage) {
  const std::uint8_t colours[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  SurfaceMaterial material;
  material.base_color_texture = texture_of(quadrant_png(colours));
  material.base_color_texture.offset = {0.5f, 0.0f};
  game::PresentationScene site = green_ground();
  site.buildings.push_back(building_of(test::square_shape(10.0f, 1.0f), material));
  const gfx::Rgba8Image shifted = render(site);
  EXPECT_GT(at(shifted, -5, -5)[1], 2 * at(shifted, -5, -5)[0]) << "the image's top-right (green) at the quad's top-left";
  EXPECT_GT(at(shifted, 5, -5)[0], 2 * at(shifted, 5, -5)[1]) << "and its top-left (red) at the quad's top-right";

  material.base_color_texture.offset = {0.0f, 0.0f};
  material.base_color_texture.rotation = 1.5707963f;
  site.buildings[0] = building_of(test::square_shape(10.0f, 1.0f), material);
  const gfx::Rgba8Image turned = render(site);
  EXPECT_GT(at(turned, -5, -5)[1], 2 * at(turned, -5, -5)[0]) << "(0.25, 0.25) samples (0.75, 0.25): green";
  EXPECT_GT(std::min({at(turned, 5, -5)[0], at(turned, 5, -5)[1], at(turned, 5, -5)[2]}), 150) << "(0.75, 0.25) samples (0.75, 0.75): white";
}

TEST_F(MaterialRendering, OneImageIsDecodedOnceForEveryMaterialThatUsesIt) {
  const std::uint8_t colours[4][4] = {{255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}};
  const SurfaceTexture shared = texture_of(quadrant_png(colours));
  game::PresentationScene site = green_ground();
  SurfaceMaterial a;
  a.base_color_texture = shared;
  SurfaceMaterial b = a;
  b.base_color = {0.5f, 0.5f, 0.5f, 1.0f};
  site.buildings.push_back(building_of(test::box_shape({-15, 0, -15}, {-5, 4, -5}), a));
  site.buildings.push_back(building_of(test::box_shape({5, 0, 5}, {15, 4, 15}), b));
  render(site);
  EXPECT_EQ(decodes_, 1u);
}

TEST_F(MaterialRendering, AnImageThatCannotBeDecodedIsDrawnWithoutAndSaidOnce) {
  SurfaceMaterial material = plain_material({0.8f, 0.2f, 0.2f, 1.0f});
  material.base_color_texture = texture_of({'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'}, "site.gltf /images/0 (wall.png)");
  game::PresentationScene site = green_ground();
  site.buildings.push_back(building_of(test::box_shape({-15, 0, -15}, {-5, 4, -5}), material));
  site.buildings.push_back(building_of(test::box_shape({5, 0, 5}, {15, 4, 15}), material));
  const gfx::Rgba8Image image = render(site);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("site.gltf /images/0 (wall.png): not an image format this program reads"), std::string::npos) << warnings_[0];
  EXPECT_GT(at(image, -10, -10)[0], at(image, -10, -10)[1] + 60) << "the factor's red, untextured";
}

TEST_F(MaterialRendering, ACutOutShowsTheGroundThroughItsHolesAndCastsOnlyWhereSolid) {
  // Opaque red on the west half, transparent on the east, 3 m above the ground.
  const std::uint8_t colours[4][4] = {{255, 0, 0, 255}, {255, 0, 0, 0}, {255, 0, 0, 255}, {255, 0, 0, 0}};
  SurfaceMaterial leaf;
  leaf.base_color_texture = texture_of(quadrant_png(colours));
  leaf.alpha = SurfaceAlpha::mask;
  game::PresentationScene site = green_ground();
  site.buildings.push_back(building_of(test::square_shape(8.0f, 3.0f), leaf));
  // The sun 45 degrees up in the west: the solid half's shadow falls 3 m east, under the hole.
  site.sun.direction = glm::normalize(glm::vec3(1.0f, -1.0f, 0.0f));
  const gfx::Rgba8Image lit = render(site, false);
  const gfx::Rgba8Image shadowed = render(site, true);
  EXPECT_GT(at(lit, -4, 0)[0], at(lit, -4, 0)[1] + 60) << "red where solid";
  EXPECT_GT(at(lit, 4, 0)[1], at(lit, 4, 0)[0] + 60) << "the green ground through the hole";
  EXPECT_LT(at(shadowed, 1.5f, 0)[1] + 20, at(lit, 1.5f, 0)[1]) << "the solid half's shadow, seen through the hole";
  EXPECT_NEAR(at(shadowed, 6.5f, 0)[1], at(lit, 6.5f, 0)[1], 3) << "the hole casts nothing";
}

TEST_F(MaterialRendering, GlassBlendsWithWhatIsBehindItAndTheFrameStaysOpaque) {
  SurfaceMaterial glass = plain_material({0.0f, 0.0f, 1.0f, 0.5f});
  glass.alpha = SurfaceAlpha::blend;
  game::PresentationScene site = green_ground();
  site.buildings.push_back(building_of(test::square_shape(8.0f, 3.0f), glass));
  const gfx::Rgba8Image image = render(site);
  SurfaceMaterial solid = plain_material({0.0f, 0.0f, 1.0f, 1.0f});
  game::PresentationScene opaque_site = green_ground();
  opaque_site.buildings.push_back(building_of(test::square_shape(8.0f, 3.0f), solid));
  const gfx::Rgba8Image opaque = render(opaque_site);
  const gfx::Rgba8Image ground = render(green_ground());
  const std::uint8_t* seen = at(image, 0, 0);
  EXPECT_GT(seen[1], at(opaque, 0, 0)[1] + 20) << "green shows through";
  EXPECT_LT(seen[1], at(ground, 0, 0)[1] - 20) << "but dimmed";
  EXPECT_GT(seen[2], at(ground, 0, 0)[2] + 20) << "tinted blue";
  EXPECT_EQ(seen[3], 255) << "the frame's alpha stays opaque";
}

TEST_F(MaterialRendering, AnEmissiveSurfaceGlowsAtNight) {
  game::PresentationScene site = green_ground();
  site.sun.direction = glm::normalize(glm::vec3(0.0f, 1.0f, 0.2f));  // below the horizon
  SurfaceMaterial lamp = plain_material({0.0f, 0.0f, 0.0f, 1.0f});
  lamp.emissive = {1.0f, 0.5f, 0.0f};
  site.buildings.push_back(building_of(test::box_shape({-5, 0, -5}, {5, 3, 5}), lamp));
  const gfx::Rgba8Image image = render(site);
  const std::uint8_t* roof = at(image, 0, 0);
  EXPECT_GT(roof[0], 200);
  EXPECT_GT(roof[1], 100);
  EXPECT_LT(roof[2], 40);
  EXPECT_LT(at(image, -15, -15)[1], 60) << "the ground is dark";
}

TEST_F(MaterialRendering, ASurfaceFacingAwayShowsOnlyWhenDoubleSided) {
  SurfaceMaterial one_side = plain_material({1.0f, 0.0f, 0.0f, 1.0f});
  SurfaceMaterial both_sides = one_side;
  both_sides.double_sided = true;
  game::PresentationScene site = green_ground();
  site.buildings.push_back(building_of(test::square_shape(8.0f, 3.0f, true), one_side));
  const gfx::Rgba8Image culled = render(site);
  site.buildings[0] = building_of(test::square_shape(8.0f, 3.0f, true), both_sides);
  const gfx::Rgba8Image shown = render(site);
  EXPECT_GT(at(culled, 0, 0)[1], at(culled, 0, 0)[0] + 60) << "a back face is not drawn";
  EXPECT_GT(at(shown, 0, 0)[0], at(shown, 0, 0)[1] + 60) << "a double-sided back face is";
  EXPECT_GT(at(shown, 0, 0)[0], 120) << "and lit as its side toward the sun";
}

// A square lit from low in the east (or the north) with a normal map of one tilt all over:
// toward the sun it is brighter than flat, away from it darker; a flat map draws as no map.
TEST_F(MaterialRendering, ANormalMapTurnsTheSurfaceTowardOrAwayFromTheSun) {
  const auto square_with = [&](glm::vec3 to_sun, std::optional<glm::vec3> tilt) {
    game::PresentationScene site = green_ground();
    site.sun.direction = -glm::normalize(to_sun);
    SurfaceMaterial paint = plain_material({0.6f, 0.6f, 0.6f, 1.0f});
    if (tilt) {
      const glm::vec3 n = glm::normalize(*tilt);
      const auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround((v * 0.5f + 0.5f) * 255.0f)); };
      const std::uint8_t c[4] = {byte(n.x), byte(n.y), byte(n.z), 255};
      const std::uint8_t colours[4][4] = {{c[0], c[1], c[2], c[3]}, {c[0], c[1], c[2], c[3]}, {c[0], c[1], c[2], c[3]}, {c[0], c[1], c[2], c[3]}};
      paint.normal_texture = texture_of(quadrant_png(colours));
    }
    site.buildings.push_back(building_of(test::square_shape(10.0f, 1.0f), paint));
    return static_cast<int>(at(render(site), 0, 0)[0]);
  };
  const glm::vec3 east_sun{1.0f, 0.8f, 0.0f};
  const int flat = square_with(east_sun, std::nullopt);
  EXPECT_NEAR(square_with(east_sun, glm::vec3(0, 0, 1)), flat, 3) << "a flat map is no map";
  // Tangent space: +x along the texture's u (east here), +y up the image (north, -z here).
  EXPECT_GT(square_with(east_sun, glm::vec3(0.6f, 0, 0.8f)), flat + 15) << "tilted toward the sun";
  EXPECT_LT(square_with(east_sun, glm::vec3(-0.6f, 0, 0.8f)), flat - 15) << "tilted away";
  const glm::vec3 north_sun{0.0f, 0.8f, -1.0f};
  const int flat_north = square_with(north_sun, std::nullopt);
  EXPECT_GT(square_with(north_sun, glm::vec3(0, 0.6f, 0.8f)), flat_north + 15) << "+y of the map is up the image: north";
  EXPECT_LT(square_with(north_sun, glm::vec3(0, -0.6f, 0.8f)), flat_north - 15);
}

// BoxTextured's faces carry the Cesium logo: blue sky, green hills, grey ground, where an
// untextured render would be white.
TEST(KhronosSampleRendering, BoxTexturedShowsItsLogo) {
  const fs::path path = test::shared_gltf_dir() / "positive" / "BoxTextured" / "glTF-Binary" / "BoxTextured.glb";
  if (!fs::exists(path)) GTEST_SKIP() << "../shared/data is absent: " << path;
  const game::PresentationScene scene = game::load_presentation_scene(path);
  ecs::World world;
  game::add_scene_to_world(world, scene);
  platform::HeadlessContext context({size, size});
  SceneRenderer renderer(context.gl(), 1024);
  SceneRenderOptions options;
  options.viewpoint = 0u;  // framed: the overview
  renderer.render(world, size, size, options);
  const gfx::Rgba8Image image = context.read_pixels();
  int blue = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      blue += p[2] > p[0] + 40 && p[2] > p[1] + 10 ? 1 : 0;  // the logo's blue, not the sky's pale one
    }
  EXPECT_GT(blue, size * size / 20) << "the logo's blue covers a good part of the box";
  EXPECT_EQ(renderer.texture_decode_count(), 1u);
}

}  // namespace
}  // namespace sks::render
