#pragma once
// Undo and redo of whole studio operations: the skeleton before each operation (the contour
// follows from it), in the shape every history has (entries and how many are done). Undo is an input like any other (Ctrl+Z), so it replays.

#include <cstdint>
#include <tuple>
#include <vector>

#include "components/component_ids.hpp"
#include "components/skeleton.hpp"

namespace sks {

struct SkeletonHistory {
  static constexpr std::uint16_t component_id = component_ids::skeleton_history;
  static constexpr const char* component_name = "SkeletonHistory";

  // Oldest first. skeletons[0, applied) are the skeletons done operations started from; the rest
  // are the skeletons undone operations left, for redo (systems/history/undo_list.hpp).
  std::vector<Skeleton> skeletons;
  std::uint32_t applied = 0;

  static constexpr auto fields() { return std::make_tuple(&SkeletonHistory::skeletons, &SkeletonHistory::applied); }
};

}  // namespace sks
