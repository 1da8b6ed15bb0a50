#pragma once
// Driving a live `sketchstage` window from a test: starting it, shell commands (xdotool), waiting
// for them and for the program's exit.

#include <cstdlib>
#include <string>
#include <vector>

#include <sys/wait.h>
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

// A left-button drag straight up or down at screen x from from_y to to_y, in `steps` moves with
// `pause` seconds between them, as a hand would make it.
inline bool drag_vertically(int x, int from_y, int to_y, int steps, double pause) {
  const std::string wait = "sleep " + std::to_string(pause) + " && ";
  if (!run(wait + "xdotool mousemove --sync " + std::to_string(x) + " " + std::to_string(from_y) + " && " + wait + "xdotool mousedown 1"))
    return false;
  for (int i = 1; i <= steps; ++i)
    if (!run(wait + "xdotool mousemove --sync " + std::to_string(x) + " " + std::to_string(from_y + (to_y - from_y) * i / steps)))
      return false;
  return run(wait + "xdotool mouseup 1");
}

// Window tests need a display (ctest starts Xvfb) and xdotool to send it real X events.
inline bool skip_without_display() { return std::getenv("DISPLAY") == nullptr || !run("command -v xdotool > /dev/null"); }

// `sketchstage ARGS...` (the binary the test names in SKETCHSTAGE_BINARY), with its user data in
// `data_home` when one is given.
inline pid_t start_sketchstage(const char* binary, const std::vector<std::string>& args, const std::string& data_home = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!data_home.empty()) ::setenv("XDG_DATA_HOME", data_home.c_str(), 1);
    std::vector<char*> argv{const_cast<char*>("sketchstage")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(binary, argv.data());
    ::_exit(127);
  }
  return pid;
}

// The exit status, or 128 + the signal that ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace sks::test
