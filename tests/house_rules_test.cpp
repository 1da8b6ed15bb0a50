// The house rules (CONVENTIONS.md, docs/architecture.md) checked on the source tree itself: which
// layer may include which, which capability another's headers, and how long a file may grow.
// What breaks a rule today is listed below by name, as a debt (issue 19): a new crossing fails,
// and so does a listed one that is gone, so the list only shrinks.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sks {
namespace {

namespace fs = std::filesystem;

const fs::path root = SKETCHSTAGE_SOURCE_DIR;

struct Include {
  std::string file;    // relative to the root, as "systems/render/scene_renderer.cpp"
  std::string target;  // as written: "engine/ecs/world.hpp"
};

bool is_source(const fs::path& p) { return p.extension() == ".cpp" || p.extension() == ".hpp" || p.extension() == ".in"; }

std::vector<fs::path> sources_under(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::recursive_directory_iterator(root / folder))
    if (entry.is_regular_file() && is_source(entry.path())) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string from_root(const fs::path& p) { return fs::relative(p, root).generic_string(); }

// The project's own includes ("..." with a path from the root) of every source under `folder`.
std::vector<Include> includes_under(const std::string& folder) {
  std::vector<Include> out;
  for (const fs::path& file : sources_under(folder)) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      const std::size_t at = line.find("#include \"");
      if (at == std::string::npos || line.find_first_not_of(" \t") != at) continue;
      const std::size_t start = at + 10;
      const std::size_t end = line.find('"', start);
      if (end != std::string::npos) out.push_back({from_root(file), line.substr(start, end - start)});
    }
  }
  return out;
}

std::string top(const std::string& path) { return path.substr(0, path.find('/')); }

// "systems/render/x.hpp" -> "render"
std::string capability(const std::string& path) {
  const std::size_t first = path.find('/');
  return path.substr(first + 1, path.find('/', first + 1) - first - 1);
}

TEST(HouseRules, EngineIncludesNothingAboveIt) {
  for (const Include& i : includes_under("engine")) {
    const std::string layer = top(i.target);
    EXPECT_TRUE(layer != "components" && layer != "systems" && layer != "game") << i.file << " includes " << i.target;
  }
}

// Components are plain data: GLM, the standard library, each other, and the engine's entity and
// field-hashing headers.
TEST(HouseRules, ComponentsArePlainData) {
  const std::set<std::string> engine_allowed = {"engine/ecs/entity.hpp", "engine/ecs/fields.hpp"};
  for (const Include& i : includes_under("components"))
    EXPECT_TRUE(top(i.target) == "components" || engine_allowed.contains(i.target)) << i.file << " includes " << i.target;
}

TEST(HouseRules, SystemsIncludeNoSession) {
  for (const Include& i : includes_under("systems")) EXPECT_NE(top(i.target), "game") << i.file << " includes " << i.target;
}

// A capability (a folder of systems/) includes another's headers only where listed here: each a
// crossing issue 19 is to replace by a component (a request, or what render shows) or by the
// other capability's face, once each has one.
const std::set<std::pair<std::string, std::string>> crossings_owed = {
    {"systems/dispatch/operator_dispatch.cpp", "systems/presentation/id_buffer.hpp"},
    {"systems/dispatch/operator_dispatch.cpp", "systems/presentation/screen_projection.hpp"},
    {"systems/layout/automatic_layout_system.cpp", "systems/presentation/occlusion.hpp"},
    {"systems/layout/automatic_layout_system.cpp", "systems/presentation/screen_projection.hpp"},
    {"systems/posture/characteristic_branch.cpp", "systems/contour/branch_joining.hpp"},
    {"systems/posture/ghost_tracking.cpp", "systems/contour/axis_box.hpp"},
    {"systems/posture/ghost_tracking.cpp", "systems/contour/contour_extraction.hpp"},
    {"systems/posture/ghost_tracking.cpp", "systems/contour/scalis_edge.hpp"},
    {"systems/posture/ghost_tracking.cpp", "systems/contour/skeleton_field.hpp"},
    {"systems/posture/posturing_system.cpp", "systems/contour/skeleton_history_ops.hpp"},
    {"systems/posture/posturing_system.cpp", "systems/contour/stroke_operator.hpp"},
    {"systems/presentation/screen_projection.cpp", "systems/camera/quaternion_slerp.hpp"},
    {"systems/strokes/stroke_capture_system.cpp", "systems/history/edit_history_ops.hpp"},
};

TEST(HouseRules, ACapabilityIncludesAnothersHeadersOnlyWhereOwed) {
  std::set<std::pair<std::string, std::string>> seen;
  for (const Include& i : includes_under("systems")) {
    if (top(i.target) != "systems" || capability(i.target) == capability(i.file)) continue;
    seen.insert({i.file, i.target});
    EXPECT_TRUE(crossings_owed.contains({i.file, i.target})) << i.file << " includes " << i.target << ", another capability's header";
  }
  for (const auto& owed : crossings_owed)
    EXPECT_TRUE(seen.contains(owed)) << owed.first << " no longer includes " << owed.second << ": strike it from crossings_owed";
}

// Component ids come from one table (components/component_ids.hpp), so none is given twice;
// the engine's one (InputFrame) is checked against the table by component_ids_test.
TEST(HouseRules, EveryComponentIdNamesItsRowInTheTable) {
  for (const std::string folder : {"engine", "components", "systems", "game"}) {
    for (const fs::path& file : sources_under(folder)) {
      std::ifstream in(file);
      for (std::string line; std::getline(in, line);) {
        if (line.find("static constexpr std::uint16_t component_id = ") == std::string::npos) continue;
        if (from_root(file) == "engine/input/input_frame.hpp") continue;
        EXPECT_NE(line.find("component_ids::"), std::string::npos) << from_root(file) << ": " << line;
      }
    }
  }
}

// A file is read in one sitting.
TEST(HouseRules, NoSourceFileIsOver400Lines) {
  const std::set<std::string> owed = {};
  for (const std::string folder : {"engine", "components", "systems", "game", "tools"}) {
    for (const fs::path& file : sources_under(folder)) {
      std::ifstream in(file);
      std::size_t lines = 0;
      for (std::string line; std::getline(in, line);) ++lines;
      if (lines > 400) EXPECT_TRUE(owed.contains(from_root(file))) << from_root(file) << " has " << lines << " lines";
      else EXPECT_FALSE(owed.contains(from_root(file))) << from_root(file) << " has " << lines << " lines now: strike it from owed";
    }
  }
}

}  // namespace
}  // namespace sks
