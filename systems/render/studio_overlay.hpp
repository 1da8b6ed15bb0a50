#pragma once
// The contour studio's overlays: always a posturing drag's ghost and the tool's circle
// (components/tool.hpp); then what the
// World's StudioView asks for. D shows the skeleton:
// edges coloured by rank (most predominant blue), each node's disc of radius = weight with the
// weight written by it, and each edge's rank at its middle. W shows each contour loop's curvature
// extrema, coloured and labelled by codon (M+ m- m+ M-), and the loops' words in the top-left
// corner (the paper's Fig. 3b). CPU only: the renderer draws the batches.

#include <vector>

#include "engine/ecs/world.hpp"
#include "systems/render/render_style.hpp"
#include "systems/render/stroke_geometry.hpp"

namespace sks::render {

struct OverlayBatch {
  bool rings = false;  // ring quads (drawn over, alpha-blended); otherwise capsules (GL_MIN ink)
  style::Rgba colour{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<ShapeVertex> vertices;
};

std::vector<OverlayBatch> build_studio_overlay(const ecs::World& world, float feather);

}  // namespace sks::render
