#include "game/presentation/scene/scene_notices.hpp"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "game/presentation/scene/auto_framing.hpp"
#include "tests/support/test_sites.hpp"

namespace sks::game {
namespace {

PresentationScene site() {
  PresentationScene scene;
  scene.file_node_count = 2;
  scene.shown_node_count = 2;
  scene.buildings.emplace_back().mesh = test::box_mesh({0, 0, 0}, {10, 20, 10});
  return scene;
}

// A camera at `position` looking down -z turned by `yaw` radians about +y.
Viewpoint camera(glm::vec3 position, float yaw) {
  Viewpoint v;
  v.node = 1;
  v.name = "street";
  v.position = position;
  v.orientation = glm::angleAxis(yaw, glm::vec3(0, 1, 0));
  return v;
}

TEST(SceneNotices, AnOrdinarySiteHasNone) {
  PresentationScene scene = site();
  scene.viewpoints.push_back(camera({5, 10, 60}, 0.0f));  // looking at the building
  EXPECT_TRUE(scene_notices(scene, "s.gltf").empty());
}

TEST(SceneNotices, NothingToPresentIsSaid) {
  PresentationScene scene;
  EXPECT_EQ(scene_notices(scene, "s.gltf"), std::vector<std::string>{"s.gltf: the file has no nodes: there is nothing to present"});
  scene.file_node_count = 3;
  EXPECT_EQ(scene_notices(scene, "s.gltf"),
            std::vector<std::string>{"s.gltf: the shown scene holds none of the file's 3 nodes: there is nothing to present"});
  scene.shown_node_count = 3;
  EXPECT_EQ(scene_notices(scene, "s.gltf"),
            std::vector<std::string>{"s.gltf: no node of the shown scene has a mesh: there is nothing to present"});
}

TEST(SceneNotices, OnlyScenerySaysNothingCanBeSelected) {
  PresentationScene scene = site();
  scene.scenery.push_back(SceneScenery{Scenery{0, "ground"}, std::move(scene.buildings[0].mesh)});
  scene.buildings.clear();
  const auto notices = scene_notices(scene, "s.gltf");
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0], "s.gltf: no buildings: all 1 meshes are scenery (by their names or extras.sketchstage.role), so nothing can be "
                        "selected or deformed");
}

TEST(SceneNotices, ACameraThatSeesNoneOfTheSite) {
  PresentationScene scene = site();
  scene.viewpoints.push_back(camera({5, 10, 60}, 3.14159f));  // turned away
  Viewpoint framed = camera({5, 10, 60}, 3.14159f);
  framed.node = framed_viewpoint_node;  // framed ones are made to see the site
  scene.viewpoints.push_back(framed);
  EXPECT_EQ(scene_notices(scene, "s.gltf"), std::vector<std::string>{"s.gltf: /nodes/1 \"street\": this camera sees none of the site"});
}

}  // namespace
}  // namespace sks::game
