#pragma once
// Temporary files that an interrupted program must not leave behind. Each is registered while it
// exists; on SIGINT, SIGTERM or SIGHUP the handler unlinks every registered one (unlink is safe
// in a signal handler; nothing else is done there) and ends the process as the signal would have.

#include <filesystem>

namespace sks {

// Installs the handlers, once; later calls do nothing. A command that handles SIGINT itself (hid
// capture stops on it) installs its own handler after this one.
void remove_temporaries_on_signals();

// Registers `path` for the life of the object (at most 32 at once; more are not registered). It
// does not remove the file: whoever made it renames or removes it, and this only covers a signal.
class RegisteredTemporary {
 public:
  explicit RegisteredTemporary(const std::filesystem::path& path);
  ~RegisteredTemporary();
  RegisteredTemporary(const RegisteredTemporary&) = delete;
  RegisteredTemporary& operator=(const RegisteredTemporary&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace sks
