// Without a display, opening a window must fail with a message naming the cause, not crash.
// This runs in the plain (display-less) test binary, with DISPLAY removed even where one exists.

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/platform/glfw_window.hpp"

namespace sks::platform {
namespace {

class WithoutDisplay {
 public:
  WithoutDisplay() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
      if (const char* value = std::getenv(name)) saved_[index(name)] = value;
      ::unsetenv(name);
    }
  }
  ~WithoutDisplay() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
      if (saved_[index(name)]) ::setenv(name, saved_[index(name)]->c_str(), 1);
  }
  WithoutDisplay(const WithoutDisplay&) = delete;
  WithoutDisplay& operator=(const WithoutDisplay&) = delete;

 private:
  static int index(const std::string& name) { return name == "DISPLAY" ? 0 : 1; }
  std::optional<std::string> saved_[2];
};

TEST(GlfwWindow, NoDisplayThrowsNamingTheCause) {
  const WithoutDisplay no_display;
  try {
    GlfwWindow window;
    FAIL() << "a window opened with no display";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cannot start GLFW"), std::string::npos) << message;
    EXPECT_NE(message.find("DISPLAY"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace sks::platform
