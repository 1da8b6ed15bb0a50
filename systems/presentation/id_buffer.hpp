#pragma once
// Face of systems/presentation (tests/house_rules_test.cpp lists it): other capabilities may include it.
// A small software rasterisation of the site's buildings from the presentation camera: per pixel,
// which building is nearest and how far it is. Everything on screen that the simulation must know
// (which building a tap or loop picks, through the deformed geometry; how much of a building
// others hide) is read from it, computed on the CPU in double precision so that it is the same on
// every machine and replays bit for bit.
//
// Its pixels are canvas pixels divided by `scale` (4: a 320x180 buffer), sampled at their centres.

#include <cstdint>
#include <span>
#include <vector>

#include "engine/ecs/world.hpp"
#include "systems/presentation/screen_projection.hpp"

namespace sks::presentation {

inline constexpr std::uint32_t no_building = 0xffffffffu;

struct BuildingRaster {
  ecs::Entity entity;
  std::uint64_t covered = 0;  // pixels it covers when drawn alone
  std::uint64_t visible = 0;  // pixels where it is the nearest
};

class IdBuffer {
 public:
  // Every Building with a DeformedMesh (or, without one, its SceneMesh) and the SceneMesh's
  // triangles, in entity order. Needs the PresentationCamera; empty without one.
  // `keep_coverage`: also keep, per building, the pixels it covers when drawn alone, for measuring
  // who hides whom (systems/presentation/occlusion.hpp); off, picking pays nothing for it.
  IdBuffer(const ecs::World& world, int scale = 4, bool keep_coverage = false);

  int width() const { return width_; }
  int height() const { return height_; }
  // Index into buildings() at a buffer pixel, or no_building.
  std::uint32_t at(int x, int y) const;
  // The building under a canvas pixel, if any.
  std::optional<ecs::Entity> building_at(const glm::dvec2& canvas_pixel) const;
  const std::vector<BuildingRaster>& buildings() const { return buildings_; }
  // Row-major buffer pixel indices (y * width + x) that building `index` covers, in the order
  // its triangles first reached them; empty unless built with `keep_coverage`.
  std::span<const std::uint32_t> coverage(std::uint32_t index) const;
  std::uint32_t at_index(std::uint32_t pixel) const { return ids_[pixel]; }

 private:
  int width_ = 0, height_ = 0, scale_ = 1;
  std::vector<std::uint32_t> ids_;
  std::vector<double> depth_;
  std::vector<BuildingRaster> buildings_;
  std::vector<std::uint32_t> coverage_;        // every building's covered pixels, one after another
  std::vector<std::size_t> coverage_starts_;   // where each building's begin in coverage_
};

}  // namespace sks::presentation
