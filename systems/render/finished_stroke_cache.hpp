#pragma once
// The tessellated quads of finished strokes, kept from frame to frame. A finished stroke never
// changes, so a frame tessellates only the strokes finished since the last one, and a long
// session costs no more per frame than a short one. Anything else (an undo, an erase, another
// framebuffer scale, a restored snapshot) rebuilds the whole cache. GL-free, so it is tested alone.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "components/stroke.hpp"
#include "systems/render/stroke_geometry.hpp"

namespace sks::render {

class FinishedStrokeCache {
 public:
  // `finished`: the visible finished ink strokes in ascending sequence. Returns true when
  // vertices() changed (it must be uploaded again).
  bool update(std::span<const Stroke* const> finished, float feather, float max_step);

  const std::vector<ShapeVertex>& vertices() const { return vertices_; }
  std::size_t tessellated_strokes() const { return tessellated_; }

 private:
  // Enough to tell a stroke from any other with the same sequence (after a snapshot restore).
  struct Key {
    std::uint32_t sequence = 0;
    std::size_t point_count = 0;
    glm::vec2 first{0.0f};
    glm::vec2 last{0.0f};
    friend bool operator==(const Key&, const Key&) = default;
  };
  static Key key_of(const Stroke& stroke);
  void append(const Stroke& stroke, float max_step);

  std::vector<Key> keys_;
  std::vector<ShapeVertex> vertices_;
  float feather_ = -1.0f;
  float max_step_ = -1.0f;
  std::size_t tessellated_ = 0;  // strokes tessellated since construction, for tests
};

}  // namespace sks::render
