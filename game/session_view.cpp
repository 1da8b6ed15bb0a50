#include "game/session_view.hpp"

#include "game/presentation_session.hpp"
#include "systems/render/presentation_view.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

std::unique_ptr<render::View> make_session_view(const SessionInput& input, const gl::Api& api, DrawingStyle style) {
  if (input.journal && input.journal->header.mode == presentation_mode) {
    auto view = std::make_unique<render::PresentationView>(api);
    view->set_initial_style(style);
    return view;
  }
  return std::make_unique<render::StrokeRenderer>(api);
}

}  // namespace sks::game
