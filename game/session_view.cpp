#include "game/session_view.hpp"

#include "game/session_modes.hpp"
#include "systems/render/presentation_view.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::game {

std::unique_ptr<render::View> make_session_view(const SessionInput& input, const gl::Api& api, DrawingStyle style) {
  const SessionView kind = input.journal ? session_mode(input.journal->header.mode, input.path).view : SessionView::canvas;
  if (kind == SessionView::site) {
    auto view = std::make_unique<render::PresentationView>(api);
    view->set_initial_style(style);
    return view;
  }
  return std::make_unique<render::StrokeRenderer>(api);
}

}  // namespace sks::game
