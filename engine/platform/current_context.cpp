#include "engine/platform/current_context.hpp"

namespace sks::platform {

namespace {
thread_local ContextHandle* current_context = nullptr;
}  // namespace

void release_other_context(const ContextHandle& next) {
  if (current_context == nullptr || current_context == &next) return;
  ContextHandle* previous = current_context;
  current_context = nullptr;
  gl::set_current(nullptr);
  previous->release_current();
}

void record_current_context(ContextHandle& next, const gl::Api& api) {
  current_context = &next;
  gl::set_current(&api);
}

void forget_context(const ContextHandle& context) {
  if (current_context != &context) return;
  current_context = nullptr;
  gl::set_current(nullptr);
}

bool is_current_context(const ContextHandle& context) { return current_context == &context; }

}  // namespace sks::platform
