#include "game/session_view.hpp"

#include "game/presentation_session.hpp"
#include "systems/render/presentation_view.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

std::unique_ptr<render::View> make_session_view(const SessionInput& input, const gl::Api& api) {
  if (input.journal && input.journal->header.mode == presentation_mode) return std::make_unique<render::PresentationView>(api);
  return std::make_unique<render::StrokeRenderer>(api);
}

}  // namespace sks::game
