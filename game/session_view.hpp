#pragma once
// The view a session is drawn with, as its mode's row says (game/session_modes.hpp): a
// presentation shows its site in 3D, every other session (drawing, studio) its canvas.

#include <memory>

#include "components/presentation_style.hpp"
#include "engine/gfx/gl.hpp"
#include "game/session_input.hpp"
#include "systems/render/view.hpp"

namespace sks::game {

// Needs the context of `api` current, like the view's every later call. `style`: a
// presentation's starting drawing style.
std::unique_ptr<render::View> make_session_view(const SessionInput& input, const gl::Api& api,
                                                DrawingStyle style = DrawingStyle::shaded);

}  // namespace sks::game
