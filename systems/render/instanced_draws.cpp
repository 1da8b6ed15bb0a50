#include "systems/render/instanced_draws.hpp"

#include <algorithm>
#include <cstdint>

#include <glm/gtc/type_ptr.hpp>

namespace sks::render {

namespace {
constexpr GLsizei model_stride = 16 * sizeof(float);

bool same_run(const PartDraw& a, const PartDraw& b) { return &a.mesh->drawn() == &b.mesh->drawn() && a.part == b.part; }
}  // namespace

std::vector<DrawRun> draw_runs(std::span<const PartDraw> draws, std::span<const float> tints) {
  std::vector<DrawRun> runs;
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const bool continues = !runs.empty() && same_run(draws[runs.back().first], draws[i]) &&
                           (tints.empty() || tints[runs.back().first] == tints[i]);
    if (continues) ++runs.back().count;
    else runs.push_back({i, 1});
  }
  return runs;
}

void InstanceStream::upload(std::span<const PartDraw> draws) {
  staging_.resize(draws.size() * 16);
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const float* m = glm::value_ptr(draws[i].mesh->model);
    std::copy(m, m + 16, staging_.begin() + static_cast<std::ptrdiff_t>(i * 16));
  }
  api_.BindBuffer(GL_ARRAY_BUFFER, buffer_.id());
  api_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(staging_.size() * sizeof(float)), staging_.data(), GL_STREAM_DRAW);
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
}

void InstanceStream::draw(std::span<const PartDraw> draws, DrawRun run) {
  const PartDraw& first = draws[run.first];
  api_.BindVertexArray(first.mesh->drawn().array.id());
  api_.BindBuffer(GL_ARRAY_BUFFER, buffer_.id());
  const std::uintptr_t base = run.first * std::uintptr_t{model_stride};
  for (GLuint column = 0; column < 4; ++column)
    api_.VertexAttribPointer(model_attribute + column, 4, GL_FLOAT, GL_FALSE, model_stride,
                             reinterpret_cast<const void*>(base + column * 4 * sizeof(float)));
  api_.BindBuffer(GL_ARRAY_BUFFER, 0);
  const std::uintptr_t offset = std::uintptr_t{first.part->first_index} * sizeof(std::uint32_t);
  api_.DrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(first.part->index_count), GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(offset), static_cast<GLsizei>(run.count));
}

}  // namespace sks::render
