#pragma once
// Whether a box can be in a view: the test the renderer culls with and the scene check asks of
// each camera, on one view-projection matrix (any GL-style clip space).

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace sks {

// False when the box is wholly beyond one plane of the view (it may still be outside when true).
// Without `test_depth` only the side planes count: a light's window, where whatever lies between
// the sun and the window casts into it.
bool may_be_seen(glm::vec3 centre, glm::vec3 half_size, const glm::mat4& view_projection, bool test_depth = true);

}  // namespace sks
