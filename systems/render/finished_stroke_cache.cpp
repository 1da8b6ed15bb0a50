#include "systems/render/finished_stroke_cache.hpp"

namespace sks::render {

FinishedStrokeCache::Key FinishedStrokeCache::key_of(const Stroke& stroke) {
  Key key;
  key.sequence = stroke.sequence;
  key.point_count = stroke.points.size();
  if (!stroke.points.empty()) {
    key.first = stroke.points.front().position;
    key.last = stroke.points.back().position;
  }
  return key;
}

void FinishedStrokeCache::append(const Stroke& stroke, float max_step) {
  append_capsule_quads(smooth_centre_line(stroke, max_step), feather_, vertices_);
  keys_.push_back(key_of(stroke));
  ++tessellated_;
}

bool FinishedStrokeCache::update(std::span<const Stroke* const> finished, float feather, float max_step) {
  bool prefix_holds = feather == feather_ && max_step == max_step_ && keys_.size() <= finished.size();
  for (std::size_t i = 0; prefix_holds && i < keys_.size(); ++i) prefix_holds = keys_[i] == key_of(*finished[i]);
  if (prefix_holds && keys_.size() == finished.size()) return false;
  if (!prefix_holds) {
    keys_.clear();
    vertices_.clear();
    feather_ = feather;
    max_step_ = max_step;
  }
  for (std::size_t i = keys_.size(); i < finished.size(); ++i) append(*finished[i], max_step);
  return true;
}

}  // namespace sks::render
