#pragma once
// Face of systems/presentation (tests/house_rules_test.cpp lists it): other capabilities may include it.
// How much of each building the others hide from the presentation camera, from the id buffer
// (seed 001 §6.2; research notes, render.md 1.6): a building's hidden share is 1 - visible /
// covered, and the pairwise occlusion O(i, j) is the share of j's covered pixels (drawn alone)
// where i is the nearest. What the automatic layout pushes against, and what it reports.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/ecs/world.hpp"
#include "systems/presentation/id_buffer.hpp"

namespace sks::presentation {

struct BuildingOcclusion {
  ecs::Entity entity;
  double importance = 0.0;
  std::uint64_t covered = 0;
  std::uint64_t visible = 0;
  double hidden = 0.0;            // 1 - visible / covered; 0 for a building off the screen
  glm::dvec2 centroid{0.0};       // of its covered pixels, canvas pixels; (0, 0) off the screen
};

struct OcclusionMeasure {
  std::vector<BuildingOcclusion> buildings;  // as the id buffer has them: by entity
  std::vector<double> pairwise;              // n x n, [i * n + j] = O(i, j); the diagonal is 0

  double occlusion(std::size_t occluder, std::size_t hidden) const { return pairwise[occluder * buildings.size() + hidden]; }
  double mean_importance() const;
};

// Needs the id buffer made with its coverage kept.
OcclusionMeasure measure_occlusion(const ecs::World& world, const IdBuffer& ids);
OcclusionMeasure measure_occlusion(const ecs::World& world, int scale = 4);

// sum_j importance_j * hidden_j / sum_j importance_j over the buildings on the screen; 0 for none.
double weighted_hidden(const OcclusionMeasure& measure);
// The same over the important buildings only: those above the site's mean importance.
double important_weighted_hidden(const OcclusionMeasure& measure);

}  // namespace sks::presentation
