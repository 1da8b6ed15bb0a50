#pragma once
// What the contour says as a shape, a singleton beside the Contour: each loop's curvature extrema
// in order along it, which are its word in Leyton's codon alphabet (M+ a protrusion's tip, m- an
// indentation, m+ a flattening, M- a concave maximum). The studio reads it once per contour
// (systems/contour/contour_reading_system.hpp) and the overlay shows it, so drawing computes no
// curvature.

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "components/component_ids.hpp"

namespace sks {

struct CurvatureCodon {
  std::uint32_t index = 0;  // the loop's sample it lies on
  double curvature = 0.0;   // smoothed, 1/pixels: positive where the loop turns towards its inside
  bool maximum = false;

  static constexpr auto fields() { return std::make_tuple(&CurvatureCodon::index, &CurvatureCodon::curvature, &CurvatureCodon::maximum); }
};

// "M+", "m-", ...
inline std::string codon_name(const CurvatureCodon& c) { return std::string(1, c.maximum ? 'M' : 'm') + (c.curvature > 0.0 ? '+' : '-'); }

struct LoopReading {
  std::vector<CurvatureCodon> codons;  // none for a loop of fewer than three samples

  static constexpr auto fields() { return std::make_tuple(&LoopReading::codons); }
};

struct ContourReading {
  static constexpr std::uint16_t component_id = component_ids::contour_reading;
  static constexpr const char* component_name = "ContourReading";

  std::vector<LoopReading> loops;      // one per Contour loop, in its order
  std::uint32_t skeleton_revision = 0; // the Contour's, when it was read

  static constexpr auto fields() { return std::make_tuple(&ContourReading::loops, &ContourReading::skeleton_revision); }
};

}  // namespace sks
