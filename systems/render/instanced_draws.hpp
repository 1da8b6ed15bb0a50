#pragma once
// Consecutive draws of one shape's part, at many places, as one instanced draw: a pass streams
// the model matrix of each draw, in draw order, into one buffer, and each run of draws that share
// a vertex array and part reads its stretch of it (OpenGL 3.3 has no base instance, so the
// attribute's offset moves instead). A site of ten thousand copies of a few trees then costs a
// few draws, not ten thousand.

#include <cstddef>
#include <span>
#include <vector>

#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"
#include "systems/render/surface_draws.hpp"

namespace sks::render {

struct DrawRun {
  std::size_t first = 0;  // into the pass's draws
  std::size_t count = 0;
};

// Runs of draws with the same vertex array and part, also cut where `tints` (one per draw, or
// empty) differ: what a per-draw uniform sets cannot change within a run.
std::vector<DrawRun> draw_runs(std::span<const PartDraw> draws, std::span<const float> tints = {});

class InstanceStream {
 public:
  explicit InstanceStream(const gl::Api& api) : api_(api), buffer_(api) {}

  // The model matrices of `draws`, in order, for the runs drawn until the next upload.
  void upload(std::span<const PartDraw> draws);
  // Run `run` of the uploaded draws, each instance where its draw's mesh is.
  void draw(std::span<const PartDraw> draws, DrawRun run);

 private:
  const gl::Api& api_;
  gfx::Buffer buffer_;
  std::vector<float> staging_;
};

}  // namespace sks::render
