#include "game/presentation/presentation_session.hpp"

#include <cmath>
#include <stdexcept>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/camera_move_request.hpp"
#include "components/deformed_mesh.hpp"
#include "components/drawn_building.hpp"
#include "components/gesture.hpp"
#include "components/ground_design.hpp"
#include "components/layout_request.hpp"
#include "components/operator_command.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/presentation_style.hpp"
#include "components/scene_mesh.hpp"
#include "components/selected.hpp"
#include "components/shown_deformation.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/content_hash.hpp"
#include "engine/core/program_files.hpp"
#include "game/presentation/scene/drawn_extras.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "game/recording.hpp"
#include "game/session_parts.hpp"
#include "systems/building/building_shape_system.hpp"
#include "systems/building/footprint_design_system.hpp"
#include "systems/camera/camera_system.hpp"
#include "systems/camera/free_orbit.hpp"
#include "systems/camera/walkthrough.hpp"
#include "systems/contour/contour_system.hpp"
#include "systems/dispatch/operator_commands.hpp"
#include "systems/dispatch/operator_dispatch.hpp"
#include "systems/dispatch/presentation_keys.hpp"
#include "systems/layout/automatic_layout_system.hpp"
#include "systems/pointer/pointer_system.hpp"
#include "systems/posture/ghost_contour_system.hpp"
#include "systems/posture/posturing_system.hpp"
#include "systems/presentation/style_keys.hpp"
#include "systems/recognition/gesture_classifier.hpp"
#include "systems/recognition/gesture_recognition_system.hpp"
#include "systems/strokes/stroke_capture_system.hpp"
#include "systems/structuring/structuring_system.hpp"
#include "systems/studio/studio_history_system.hpp"
#include "systems/studio/tool_system.hpp"
#include "systems/sun/sun_clock_system.hpp"

namespace sks::game {

namespace {

std::uint64_t file_hash(const std::filesystem::path& path) { return content_hash(read_whole_file(path.string())); }

}  // namespace

std::string presentation_gesture_set_text() {
  const std::vector<std::uint8_t> bytes =
      read_whole_file(data_file("gestures/presentation.json").string());
  return std::string(bytes.begin(), bytes.end());
}

Simulation make_presentation_simulation(std::uint64_t seed, const PresentationScene& scene, const std::string& gestures_json) {
  Simulation simulation(
      {
          {"pointer", systems::update_pointer},
          {"strokes", systems::capture_strokes},
          {"gestures", systems::recognize_gestures},
          {"keys", systems::apply_presentation_keys},
          {"dispatch", systems::dispatch_gestures},
          // The design mode's footprint: the studio's systems, on the studio's components, which
          // exist only while a footprint is designed (each does nothing without a Skeleton).
          {"design_history", systems::apply_studio_history},
          {"structuring", systems::apply_structuring},
          {"posturing", systems::apply_posturing},
          {"footprint", systems::design_footprint},
          {"tool", systems::update_tool},
          {"contour", systems::update_contour},
          {"ghost", systems::update_ghost_contour},
          {"operators", systems::apply_operator_commands},
          {"walkthrough", systems::walk_viewpoints},
          {"sun", systems::move_sun_by_keys},
          {"style", systems::cycle_style_by_keys},
          {"orbit", systems::orbit_camera},
          {"camera", systems::move_camera},
          {"layout", systems::run_automatic_layout},
          {"buildings", systems::shape_buildings},
      },
      seed);
  ecs::World& world = simulation.world();
  // Every pool exists from tick 0, so each tick's hash has the same parts.
  register_pointer_components(world);
  register_stroke_components(world);
  world.register_component<Gesture>();
  world.register_component<DrawingHint>();
  world.register_component<ShownDeformation>();
  world.register_component<DeformedMesh>();
  world.register_component<PresentationCamera>();
  world.register_component<Selected>();
  world.register_component<OperatorCommand>();
  world.register_component<CameraMoveRequest>();
  world.register_component<LayoutRequest>();
  world.singleton<PresentationMode>();
  world.singleton<PresentationStyle>();
  world.register_component<AutomaticLayout>();
  world.register_component<GroundDesign>();
  world.register_component<DrawnBuilding>();
  register_studio_components(world);
  world.singleton<recognition::GestureClassifier>().set_json = gestures_json;
  add_scene_to_world(world, scene);
  systems::place_sun_by_clock(world);
  // The site as the file left it, before the first input arrives.
  systems::move_camera(world);
  systems::shape_buildings(world);
  return simulation;
}

namespace {

DrawnShape drawn_shape(const DrawnBuilding& drawn) {
  return {drawn.profile, drawn.metres_per_pixel, drawn.profile ? std::nullopt : std::optional<double>(drawn.height), drawn.footprint,
          drawn.origin_pixel};
}

// A designed building's rest shape in its own space (its node only moves it).
gltf::AddedMesh added_mesh(const std::string& name, const SceneMesh& mesh) {
  gltf::AddedMesh m;
  m.name = name;
  m.positions = mesh.geometry().positions;
  m.normals = mesh.geometry().normals;
  m.indices = mesh.geometry().indices;
  m.base_color = mesh.geometry().first_material().base_color;
  return m;
}

// A designed building as saving adds it: placed by translation, its extras made anew.
DesignedBuilding designed_building(const Building& building, const SceneMesh& mesh, const DrawnBuilding& drawn) {
  DesignedBuilding out{added_mesh(building.name, mesh), std::nullopt};
  out.mesh.translation = {drawn.at.x, 0.0, drawn.at.y};
  out.mesh.extras_json = drawn_building_extras(drawn_shape(drawn), building.importance, building.deformation);
  return out;
}

// A file's building shaped again: its node's new mesh, its extras with the new footprint.
DesignedBuilding reshaped_building(const SceneBuilding& loaded, const SceneMesh& mesh, const DrawnBuilding& drawn) {
  DesignedBuilding out{added_mesh(loaded.building.name, mesh), loaded.building.node};
  out.mesh.extras_json = with_drawn_shape(loaded.extras_json, drawn_shape(drawn));
  return out;
}

}  // namespace

PresentationScene presented_scene(const PresentationScene& loaded, const ecs::World& world) {
  PresentationScene out = loaded;
  const ecs::Pool<Building>* pool = world.find_pool<Building>();
  if (pool == nullptr) return out;
  for (std::uint32_t i = 0; i < pool->size(); ++i) {
    const Building& now = pool->read_at(i);
    const ecs::Entity e = pool->entities()[i];
    if (now.node == unsaved_node) {
      const SceneMesh* mesh = world.find_read<SceneMesh>(e);
      const DrawnBuilding* drawn = world.find_read<DrawnBuilding>(e);
      if (mesh != nullptr && drawn != nullptr) out.designed.push_back(designed_building(now, *mesh, *drawn));
      continue;
    }
    for (SceneBuilding& b : out.buildings)
      if (b.building.node == now.node) {
        b.building.deformation = now.deformation;
        b.building.importance = now.importance;
        const SceneMesh* mesh = world.find_read<SceneMesh>(e);
        const DrawnBuilding* drawn = world.find_read<DrawnBuilding>(e);
        // Its footprint shaped again: a rest shape of its own, not the file's.
        if (mesh != nullptr && drawn != nullptr && mesh->shape_hash != b.mesh.shape_hash)
          out.designed.push_back(reshaped_building(b, *mesh, *drawn));
      }
  }
  return out;
}

journal::JournalHeader presentation_journal_header(const std::filesystem::path& scene_path, std::uint64_t seed) {
  journal::JournalHeader header = make_journal_header("live", seed, presentation_mode);
  header.scene = std::filesystem::absolute(scene_path).lexically_normal().string();
  header.scene_hash = file_hash(scene_path);
  return header;
}

Simulation presentation_simulation_for(const journal::JournalHeader& header, const std::string& journal_path) {
  const std::filesystem::path scene = header.scene;
  if (!std::filesystem::exists(scene))
    throw std::runtime_error(journal_path + ": the presentation's scene " + header.scene + " is not there");
  if (file_hash(scene) != header.scene_hash)
    throw std::runtime_error(journal_path + ": the presentation's scene " + header.scene + " has changed since it was recorded");
  return make_presentation_simulation(header.seed, load_presentation_scene(scene), presentation_gesture_set_text());
}

}  // namespace sks::game
