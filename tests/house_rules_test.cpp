// The house rules (CONVENTIONS.md, docs/architecture.md) checked on the source tree itself: which
// layer may include which, which capability another's headers, and how long a file may grow.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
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

// ...and of outside libraries only GLM: no component needs another library to be read.
TEST(HouseRules, ComponentsUseNoLibraryButGlm) {
  for (const fs::path& file : sources_under("components")) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      const std::size_t at = line.find("#include <");
      if (at == std::string::npos || line.find_first_not_of(" \t") != at) continue;
      const std::string header = line.substr(at + 10, line.find('>') - at - 10);
      const bool standard = header.find('/') == std::string::npos && header.find('.') == std::string::npos;
      EXPECT_TRUE(standard || header.starts_with("glm/")) << from_root(file) << " includes <" << header << ">";
    }
  }
}

TEST(HouseRules, SystemsIncludeNoSession) {
  for (const Include& i : includes_under("systems")) EXPECT_NE(top(i.target), "game") << i.file << " includes " << i.target;
}

// A capability (a folder of systems/) shows others its face: at most three headers, listed here,
// that say what it offers (a library's types and queries, operations on its components). Another
// capability includes only those; the rest are its internals. No face declares a system: systems
// talk through components (a request, what render shows), never by calling each other.
const std::map<std::string, std::set<std::string>> faces = {
    {"camera", {"systems/camera/quaternion_slerp.hpp"}},
    {"contour", {"systems/contour/skeleton_field.hpp", "systems/contour/contour_extraction.hpp", "systems/contour/axis_box.hpp"}},
    {"history", {"systems/history/undo_list.hpp", "systems/history/edit_history_ops.hpp", "systems/history/skeleton_history_ops.hpp"}},
    {"presentation",
     {"systems/presentation/id_buffer.hpp", "systems/presentation/screen_projection.hpp", "systems/presentation/occlusion.hpp"}},
    {"structuring", {"systems/structuring/stroke_operator.hpp", "systems/structuring/branch_joining.hpp", "systems/structuring/carving.hpp"}},
};

TEST(HouseRules, ACapabilityIncludesOnlyAnothersFace) {
  for (const Include& i : includes_under("systems")) {
    if (top(i.target) != "systems" || capability(i.target) == capability(i.file)) continue;
    const auto face = faces.find(capability(i.target));
    EXPECT_TRUE(face != faces.end() && face->second.contains(i.target))
        << i.file << " includes " << i.target << ", an internal of systems/" << capability(i.target) << " (not in its face)";
  }
}

// The systems the sessions run, by function name: {"contour", systems::update_contour} in game/.
std::set<std::string> system_functions() {
  std::set<std::string> names;
  const std::regex entry(R"re(\{"[a-z_]+", systems::([a-z_]+)\})re");
  for (const fs::path& file : sources_under("game")) {
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) names.insert((*it)[1]);
  }
  return names;
}

TEST(HouseRules, EachFaceIsAtMostThreeHeadersThatDeclareNoSystem) {
  const std::set<std::string> systems = system_functions();
  ASSERT_GT(systems.size(), 20u) << "the sessions' system lists were not found";
  for (const auto& [name, headers] : faces) {
    EXPECT_LE(headers.size(), 3u) << name;
    for (const std::string& header : headers) {
      std::ifstream in(root / header);
      ASSERT_TRUE(in) << header << " is listed in a face but is not there";
      for (std::string line; std::getline(in, line);)
        for (const std::string& system : systems)
          EXPECT_EQ(line.find(" " + system + "("), std::string::npos) << header << " declares the system " << system;
    }
  }
}

// The presentation's dispatch asks the camera and the layout through request components (it
// includes nothing of theirs); render reads components and includes no simulation capability.
TEST(HouseRules, DispatchAndRenderCallNoOtherSystem) {
  for (const Include& i : includes_under("systems/dispatch"))
    EXPECT_TRUE(top(i.target) != "systems" || (capability(i.target) != "camera" && capability(i.target) != "layout"))
        << i.file << " includes " << i.target;
  for (const Include& i : includes_under("systems/render"))
    EXPECT_TRUE(top(i.target) != "systems" || capability(i.target) == "render") << i.file << " includes " << i.target;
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
