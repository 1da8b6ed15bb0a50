#pragma once
// Which of this thread's contexts, window or headless, is current. GLX (behind GLFW) and OSMesa
// both keep their current context in Mesa's one shared per-thread slot, yet neither knows of the
// other: making an OSMesa context current behind GLX's back leaves GLX (and glvnd) believing its
// context is still bound, so a later glXMakeCurrent of it is skipped and the window's GL calls
// reach the OSMesa context. So every switch between two contexts first releases the previous
// one through its own API, then binds the next, and installs the next one's GL table.

#include "engine/gfx/gl.hpp"

namespace sks::platform {

class ContextHandle {
 public:
  virtual ~ContextHandle() = default;
  // Unbinds this context from the calling thread through its own API.
  virtual void release_current() = 0;
};

// Call just before binding `next`: releases the previous context if it is another one.
void release_other_context(const ContextHandle& next);
// Call once `next` is bound: records it and installs its table as gl::current().
void record_current_context(ContextHandle& next, const gl::Api& api);
// Call from a context's destructor: forgets it if it is current, without unbinding anything.
void forget_context(const ContextHandle& context);
bool is_current_context(const ContextHandle& context);

}  // namespace sks::platform
