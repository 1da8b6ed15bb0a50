#pragma once
// Driving a live `sketchstage` window from a test: shell commands (xdotool) and waiting for them.

#include <cstdlib>
#include <string>

#include <unistd.h>

namespace sks::test {

inline bool run(const std::string& command) { return std::system(command.c_str()) == 0; }

// Waits up to `seconds` for `command` to succeed.
inline bool wait_for(const std::string& command, int seconds) {
  for (int i = 0; i < seconds * 10; ++i) {
    if (run(command)) return true;
    ::usleep(100000);
  }
  return false;
}

}  // namespace sks::test
