// Loading sites larger than the demo site: its mesh nodes tiled N times on a grid (the copies
// refer to the same meshes, as a file that reuses them does), read, checked and made into a
// presentation, everything before the first frame but the GL upload. Reports the tiles, nodes,
// triangles and the process's peak memory (the largest site run so far sets it).

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/gltf/gltf_loader.hpp"
#include "game/presentation/presentation_session.hpp"

namespace sks::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

const fs::path demo_site = fs::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf";

// The demo site with its mesh nodes repeated `tiles` times, 400 m apart, in a folder of its own.
fs::path tiled_demo_site(int tiles) {
  const fs::path folder = fs::temp_directory_path() / ("sks-tiled-site-" + std::to_string(tiles));
  const fs::path path = folder / "tiled.gltf";
  if (fs::exists(path)) return path;
  fs::create_directories(folder);
  fs::copy_file(fs::path(demo_site).replace_extension(".bin"), folder / "demo_site.bin", fs::copy_options::overwrite_existing);
  std::ifstream in(demo_site);
  ordered_json doc = ordered_json::parse(in);
  const ordered_json originals = doc["nodes"];
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles))));
  for (int t = 1; t < tiles; ++t)
    for (const ordered_json& node : originals) {
      if (!node.contains("mesh")) continue;
      ordered_json copy = node;
      copy["name"] = node["name"].get<std::string>() + "_" + std::to_string(t);
      copy["translation"][0] = node["translation"][0].get<double>() + 400.0 * (t % side);
      copy["translation"][2] = node["translation"][2].get<double>() + 400.0 * (t / side);
      doc["scenes"][0]["nodes"].push_back(doc["nodes"].size());
      doc["nodes"].push_back(copy);
    }
  std::ofstream(path) << doc.dump();
  return path;
}

void BM_LoadTiledDemoSite(benchmark::State& state) {
  const fs::path path = tiled_demo_site(static_cast<int>(state.range(0)));
  const std::string gestures = game::presentation_gesture_set_text();
  std::size_t nodes = 0, triangles = 0;
  for (auto _ : state) {
    game::PresentationScene scene = game::load_presentation_scene(path);
    nodes = scene.file_node_count;
    triangles = scene.triangle_count();
    Simulation s = game::make_presentation_simulation(0, std::move(scene), gestures);
    benchmark::DoNotOptimize(s.world().state_hash().combined);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["peak_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
// 1934 tiles: 46,416 mesh nodes over 24 meshes, the size of a large reused-mesh export.
BENCHMARK(BM_LoadTiledDemoSite)->Arg(10)->Arg(100)->Arg(1934)->Unit(benchmark::kMillisecond)->Iterations(3);

// A chain of N empty nodes, each the only child of the one before: a hierarchy as deep as it is
// large. Reading and checking it must stay one pass (walking every node's ancestors took 17 s at
// 100,000); the benchmark fits the time to N.
std::string node_chain(std::int64_t count) {
  std::string text = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)";
  for (std::int64_t i = 0; i < count; ++i)
    text += (i == 0 ? "" : ",") + (i + 1 < count ? R"({"children":[)" + std::to_string(i + 1) + "]}" : std::string("{}"));
  return text + "]}";
}

void BM_LoadNodeChain(benchmark::State& state) {
  const std::string text = node_chain(state.range(0));
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  for (auto _ : state) benchmark::DoNotOptimize(gltf::load_gltf_bytes(bytes, "chain.gltf").nodes.size());
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_LoadNodeChain)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace sks::bench
