#pragma once
// Where the overlay's labels go (node weights, edge ranks, codons) so that no two overlap: each
// label tries its own place first, then places around what it labels, further and further out,
// and is left out when every one is taken (where joins crowd, a label that cannot be read helps
// nobody). Canvas pixels; labels are placed in the order they are asked for.

#include <optional>
#include <vector>

#include <glm/vec2.hpp>

namespace sks::render {

class LabelPlacer {
 public:
  // The top-left corner for a label of `size` that would go at `preferred` and labels `anchor`.
  std::optional<glm::vec2> place(glm::vec2 preferred, glm::vec2 size, glm::vec2 anchor);

 private:
  struct Box {
    glm::vec2 low;
    glm::vec2 high;
  };
  bool free(const Box& box) const;

  std::vector<Box> placed_;
};

}  // namespace sks::render
