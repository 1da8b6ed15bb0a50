// `site add`: a studio shape becomes a building of the site, saved where it opens again with the
// shape it came from.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include <nlohmann/json.hpp>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/scene_mesh.hpp"
#include "game/commands/commands.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/building/building_shape_system.hpp"
#include "systems/studio/contour_document.hpp"
#include "systems/studio/initial_shape.hpp"
#include "tests/game/presentation_test_support.hpp"

namespace sks::game {
namespace {

namespace fs = std::filesystem;

class SiteAdd : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sketchstage_site_add_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* name : {"demo_site.gltf", "demo_site.bin"}) fs::copy_file(test::demo_site_path().parent_path() / name, dir_ / name);
    contour::ContourDocument shape;
    shape.skeleton = contour::initial_skeleton();
    shape.skeleton.nodes.push_back({{500, 200}, 30});
    shape.skeleton.edges.push_back({0, 2, -1});
    contour::save_document(shape, (dir_ / "wing.json").string());
    saved_ = shape.skeleton;
  }
  void TearDown() override { fs::remove_all(dir_); }

  SiteAddOptions options(const std::string& out) const {
    SiteAddOptions o;
    o.site_path = (dir_ / "demo_site.gltf").string();
    o.shape_path = (dir_ / "wing.json").string();
    o.out_path = (dir_ / out).string();
    o.x = 30.0;
    o.z = -20.0;
    return o;
  }

  fs::path dir_;
  Skeleton saved_;
};

TEST_F(SiteAdd, TheSiteHasOneMoreBuildingThatHoldsItsShape) {
  const std::size_t before = load_presentation_scene(dir_ / "demo_site.gltf").buildings.size();
  ASSERT_EQ(run_site_add(options("with_wing.gltf")), 0);
  const PresentationScene site = load_presentation_scene(dir_ / "with_wing.gltf");
  EXPECT_EQ(site.buildings.size(), before + 1);
  const SceneBuilding* wing = test::building_named(site, "wing");
  ASSERT_NE(wing, nullptr);
  EXPECT_NEAR(wing->mesh.lo.y, 0.0f, 1e-4f) << "it stands on the ground";
  EXPECT_NEAR(wing->mesh.hi.y, 30.0f, 1e-3f) << "at the default height";
  // Reopened, the shape it came from is the studio document that was drawn.
  const nlohmann::json extras = nlohmann::json::parse(wing->extras_json);
  const nlohmann::json& drawn = extras["sketchstage"]["drawn"];
  EXPECT_EQ(drawn["kind"], "footprint");
  const contour::ContourDocument reopened = contour::parse_document(drawn["document"].dump(), "extras");
  ASSERT_EQ(reopened.skeleton.nodes.size(), saved_.nodes.size());
  for (std::size_t i = 0; i < saved_.nodes.size(); ++i) {
    EXPECT_EQ(reopened.skeleton.nodes[i].position, saved_.nodes[i].position);
    EXPECT_EQ(reopened.skeleton.nodes[i].weight, saved_.nodes[i].weight);
  }
  EXPECT_EQ(reopened.skeleton.edges.size(), saved_.edges.size());
  EXPECT_FALSE(reopened.contour.loops.empty()) << "its contour follows from the skeleton again";
}

TEST_F(SiteAdd, AddedAgainAndAsARoundTowerTheBuildingsAddUp) {
  ASSERT_EQ(run_site_add(options("site.gltf")), 0);
  SiteAddOptions tower = options("site.gltf");
  tower.site_path = (dir_ / "site.gltf").string();
  tower.profile = true;
  tower.importance = 9;
  ASSERT_EQ(run_site_add(tower), 0);
  const PresentationScene site = load_presentation_scene(dir_ / "site.gltf");
  EXPECT_EQ(site.buildings.size(), load_presentation_scene(dir_ / "demo_site.gltf").buildings.size() + 2);
  int nines = 0;
  for (const SceneBuilding& b : site.buildings) nines += b.building.importance == 9 ? 1 : 0;
  EXPECT_GE(nines, 1);
}

// The drawn building deformed as the file says, shaped by the building system like any other.
struct Shaped {
  std::vector<glm::vec3> rest;     // world space
  std::vector<glm::vec3> rest_normals;
  std::vector<glm::vec3> deformed;
  std::vector<glm::vec3> deformed_normals;
};

Shaped shaped(const fs::path& site_path, const BuildingDeformation& d) {
  PresentationScene site = load_presentation_scene(site_path);
  for (SceneBuilding& b : site.buildings)
    if (b.building.name == "wing") b.building.deformation = d;
  ecs::World world;
  add_scene_to_world(world, site);
  systems::shape_buildings(world);
  Shaped out;
  world.view<const Building, const SceneMesh, const DeformedMesh>().each(
      [&](ecs::Entity, const Building& b, const SceneMesh& mesh, const DeformedMesh& deformed) {
        if (b.name != "wing") return;
        for (std::size_t i = 0; i < mesh.geometry().positions.size(); ++i) out.rest.push_back(mesh.world_position(i));
        out.rest_normals = mesh.geometry().normals;
        out.deformed = deformed.positions;
        out.deformed_normals = deformed.normals;
      });
  return out;
}

TEST_F(SiteAdd, OperatorsShapeTheDrawnBuildingAsTheyShapeTheOthers) {
  ASSERT_EQ(run_site_add(options("with_wing.gltf")), 0);
  BuildingDeformation stretch;
  stretch.stretch = 1.5;
  const Shaped tall = shaped(dir_ / "with_wing.gltf", stretch);
  ASSERT_FALSE(tall.deformed.empty());
  float low = 1e9f, high = -1e9f;
  for (const glm::vec3& p : tall.deformed) low = std::min(low, p.y), high = std::max(high, p.y);
  EXPECT_NEAR(low, 0.0f, 1e-3f) << "stretch keeps the base";
  EXPECT_NEAR(high, 45.0f, 0.05f);

  BuildingDeformation bend;
  bend.bend_angle_deg = 30.0;
  const Shaped bent = shaped(dir_ / "with_wing.gltf", bend);
  ASSERT_EQ(bent.deformed_normals.size(), bent.rest.size());
  glm::dvec3 roof(0.0);
  for (std::size_t i = 0; i < bent.rest.size(); ++i)
    if (bent.rest_normals[i].y > 0.99f && bent.rest[i].y > 29.9f) roof += glm::dvec3(bent.deformed_normals[i]);
  ASSERT_GT(glm::length(roof), 0.0);
  const double turned = std::acos(glm::normalize(roof).y) * 180.0 / M_PI;
  EXPECT_NEAR(turned, 30.0, 1.5) << "bend turns the roof's normal by the angle";
}

TEST_F(SiteAdd, ASaveThatCannotSucceedIsRefusedFirst) {
  SiteAddOptions o = options("no_such_folder/out.gltf");
  EXPECT_THROW(run_site_add(o), std::exception);
  o = options("out.txt");
  EXPECT_THROW(run_site_add(o), std::exception);
  EXPECT_FALSE(fs::exists(dir_ / "out.txt"));
}

}  // namespace
}  // namespace sks::game
