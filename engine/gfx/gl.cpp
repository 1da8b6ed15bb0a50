#include "engine/gfx/gl.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace sks::gl {

namespace {
thread_local const Api* current_api = nullptr;

template <class Pointer>
void load_one(Pointer& slot, const char* name, GetProcAddress get_proc_address, std::string& missing) {
  void* address = get_proc_address(name);
  if (address == nullptr) {
    missing += missing.empty() ? "" : ", ";
    missing += name;
    return;
  }
  slot = reinterpret_cast<Pointer>(address);
}
}  // namespace

Api load(GetProcAddress get_proc_address) {
  if (get_proc_address == nullptr) throw std::runtime_error("OpenGL loader: no get-proc-address function given");
  Api api;
  std::string missing;
#define SKS_GL_LOAD(type, name) load_one(api.name, "gl" #name, get_proc_address, missing);
  SKS_GL_FUNCTIONS(SKS_GL_LOAD)
#undef SKS_GL_LOAD
  if (!missing.empty())
    throw std::runtime_error("OpenGL loader: the context does not provide " + missing +
                             " (an OpenGL 3.3 core context is required)");
  return api;
}

void set_current(const Api* api) { current_api = api; }

const Api& current() {
  if (current_api == nullptr)
    throw std::logic_error("OpenGL: no context is current on this thread; call make_current() on a window or "
                           "headless context first");
  return *current_api;
}

const Api* current_if_any() { return current_api; }

void check_error(const Api& api, const char* what) {
  const GLenum error = api.GetError();
  if (error == GL_NO_ERROR) return;
  // GL queues one flag per kind of error; drain them so the next check reports only new ones.
  for (int i = 0; i < 16 && api.GetError() != GL_NO_ERROR; ++i) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(error));
  throw std::runtime_error(std::string("OpenGL error ") + code + " in " + what);
}

}  // namespace sks::gl
