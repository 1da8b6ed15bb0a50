// Everything saved opens again: long random sequences of every operator, in the presentation
// (hundreds of operators) and in the contour studio (strokes that grow, posture and carve, with
// undo and redo), with every scene and document saved along the way reopened and compared with
// what was saved.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/input/script.hpp"
#include "engine/sim/track_player.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "components/contour.hpp"
#include "game/studio/studio_session.hpp"
#include "systems/studio/contour_document.hpp"
#include "systems/dispatch/building_operators.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::game {
namespace {

// Raw 64-bit draws (mt19937_64 is the same on every library; its distributions are not).
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::uint64_t below(std::uint64_t n) { return engine_() % n; }

 private:
  std::mt19937_64 engine_;
};

BuildingDeformation random_operator(Draws& draw, const BuildingDeformation& d) {
  // Strokes from a twitch to ten times the building's size on screen.
  const double stroke = draw.uniform(0.0, 10.0), building = draw.uniform(0.2, 3.0);
  const double heading = draw.uniform(0.0, 6.283185307179586);
  const glm::dvec3 right(std::cos(heading), draw.uniform(-0.3, 0.3), std::sin(heading));
  switch (draw.below(8)) {
    case 0: return dispatch::stretch(d, stroke, building, true);
    case 1: return dispatch::stretch(d, stroke, building, false);
    case 2: return dispatch::bend(d, stroke, building, glm::normalize(right), true);
    case 3: return dispatch::bend(d, stroke, building, glm::normalize(right), false);
    case 4: return dispatch::twist(d, stroke, building, true);
    case 5: return dispatch::twist(d, stroke, building, false);
    case 6: return dispatch::bump(d, draw.uniform(-0.5, 1.5), draw.uniform(0.0, 4.0), true);
    default: return dispatch::bump(d, draw.uniform(-0.5, 1.5), draw.uniform(0.0, 4.0), false);
  }
}

TEST(SaveReloadProperty, EveryPresentationSavedAfterHundredsOfRandomOperatorsOpensAsSaved) {
  test::TempDir dir;
  const std::filesystem::path source = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes";
  for (const char* file : {"demo_site.gltf", "demo_site.bin"}) std::filesystem::copy_file(source / file, dir / file);
  const std::filesystem::path scene_path = dir / "demo_site.gltf";
  PresentationScene scene = load_presentation_scene(scene_path);
  ASSERT_FALSE(scene.buildings.empty());
  Draws draw(20261220);
  for (int op = 1; op <= 600; ++op) {
    BuildingDeformation& d = scene.buildings[draw.below(scene.buildings.size())].building.deformation;
    d = random_operator(draw, d);
    if (op % 50 != 0) continue;
    const std::filesystem::path saved = dir / ("presented-" + std::to_string(op) + ".gltf");
    save_presentation_scene(scene, scene_path, saved);
    PresentationScene again;
    ASSERT_NO_THROW(again = load_presentation_scene(saved)) << "after " << op << " operators";
    ASSERT_EQ(again.buildings.size(), scene.buildings.size());
    for (std::size_t b = 0; b < scene.buildings.size(); ++b)
      EXPECT_EQ(again.buildings[b].building.deformation, scene.buildings[b].building.deformation)
          << scene.buildings[b].building.name << " after " << op << " operators";
  }
}

// A stroke of 6 to 30 samples from a random start in and around the initial oval: inside it
// grows a branch, on the contour it postures, outside it carves.
std::string random_stroke(Draws& draw, int& tick) {
  double x = draw.uniform(380.0, 900.0), y = draw.uniform(200.0, 520.0);
  const double heading = draw.uniform(0.0, 6.283185307179586), step = draw.uniform(2.0, 14.0), turn = draw.uniform(-0.2, 0.2);
  const int samples = 6 + static_cast<int>(draw.below(25));
  std::string text = "at " + std::to_string(tick++) + " pen down " + std::to_string(x) + " " + std::to_string(y) + " pressure " +
                     std::to_string(draw.uniform(0.1, 1.0)) + "\n";
  for (int i = 0; i < samples; ++i) {
    x += step * std::cos(heading + turn * i);
    y += step * std::sin(heading + turn * i);
    text += "at " + std::to_string(tick++) + " pen move " + std::to_string(x) + " " + std::to_string(y) + "\n";
  }
  text += "at " + std::to_string(tick++) + " pen up " + std::to_string(x) + " " + std::to_string(y) + "\n";
  if (draw.below(8) == 0) text += "at " + std::to_string(tick++) + " key Z ctrl\n";            // undo
  else if (draw.below(12) == 0) text += "at " + std::to_string(tick++) + " key Z ctrl shift\n"; // redo
  tick += 2;
  return text;
}

double area(const ContourLoop& loop) {
  double twice = 0.0;
  for (std::size_t i = 0, j = loop.points.size() - 1; i < loop.points.size(); j = i++)
    twice += static_cast<double>(loop.points[j].x) * loop.points[i].y - static_cast<double>(loop.points[i].x) * loop.points[j].y;
  return 0.5 * twice;
}

// Hundreds of strokes as ten documents of two dozen each: past about thirty random strokes (fast
// tips that tracking cannot follow, so each tick extracts the contour afresh at half the smallest
// weight) a studio tick grows to tens of milliseconds, which is the studio's to mend (issue 23),
// not this test's to wait for.
class StudioSaveReload : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(StudioSaveReload, EveryDocumentSavedAfterRandomStrokesOpensAsSaved) {
  test::TempDir dir;
  Simulation studio = make_studio_simulation();
  Draws draw(GetParam());
  int tick = 1;
  std::string script;
  for (int stroke = 0; stroke < 24; ++stroke) script += random_stroke(draw, tick);
  const input::InputTrack track = input::parse_script(script, "random strokes");
  TrackPlayer player(studio, track);
  std::uint32_t next_save = 100;
  while (!player.finished()) {
    const std::uint32_t at = player.step();
    if (at < next_save && !player.finished()) continue;
    next_save += 100;
    const contour::ContourDocument document = current_document(studio.world());
    const std::string path = (dir / ("shape-" + std::to_string(at) + ".json")).string();
    contour::save_document(document, path);
    contour::ContourDocument again;
    ASSERT_NO_THROW(again = contour::open_document(path)) << "saved at tick " << at;
    // The skeleton is the document; the contour is extracted again from it when it is opened (a
    // fresh extraction, where the session tracked its contour as it changed), so it is the same
    // shape within a small fraction of a pixel.
    contour::ContourDocument skeleton_only = document, again_skeleton = again;
    skeleton_only.contour = again_skeleton.contour = Contour{};
    EXPECT_EQ(contour::document_to_json(again_skeleton), contour::document_to_json(skeleton_only)) << "saved at tick " << at;
    ASSERT_EQ(again.contour.loops.size(), document.contour.loops.size()) << "saved at tick " << at;
    for (std::size_t l = 0; l < document.contour.loops.size(); ++l)
      EXPECT_NEAR(area(again.contour.loops[l]), area(document.contour.loops[l]), 1e-3 * std::fabs(area(document.contour.loops[l])) + 1.0)
          << "loop " << l << " saved at tick " << at;
  }
}

INSTANTIATE_TEST_SUITE_P(TenDocuments, StudioSaveReload, ::testing::Range<std::uint64_t>(1220, 1230));

}  // namespace
}  // namespace sks::game
