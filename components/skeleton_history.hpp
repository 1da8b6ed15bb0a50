#pragma once
// Undo and redo of whole studio operations: the skeleton before each operation (the contour
// follows from it). Undo is an input like any other (Ctrl+Z), so it replays.

#include <cstdint>
#include <tuple>
#include <vector>

#include "components/component_ids.hpp"
#include "components/skeleton.hpp"

namespace sks {

struct SkeletonHistory {
  static constexpr std::uint16_t component_id = component_ids::skeleton_history;
  static constexpr const char* component_name = "SkeletonHistory";

  std::vector<Skeleton> undo;  // oldest first
  std::vector<Skeleton> redo;  // most recently undone last

  static constexpr auto fields() { return std::make_tuple(&SkeletonHistory::undo, &SkeletonHistory::redo); }
};

}  // namespace sks
