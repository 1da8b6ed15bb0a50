#pragma once
// What the contour studio shows besides the contour. Part of the simulation, so a replay shows
// what the user saw when they pressed the keys.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"

namespace sks {

struct StudioView {
  static constexpr std::uint16_t component_id = component_ids::studio_view;
  static constexpr const char* component_name = "StudioView";

  bool show_skeleton = false;  // D: skeleton edges by rank, node discs and weights
  bool show_codons = false;    // W: curvature extrema and the codon word

  static constexpr auto fields() { return std::make_tuple(&StudioView::show_skeleton, &StudioView::show_codons); }
};

}  // namespace sks
