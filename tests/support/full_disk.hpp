#pragma once
// A full disk for the test's own process: while a FullDisk lives, no file may grow past `bytes`
// (RLIMIT_FSIZE), so a write that needs more fails with EFBIG as it would with ENOSPC, at whatever
// point of the file the limit falls (SIGXFSZ is ignored, so the write returns the error).

#include <sys/resource.h>

#include <csignal>
#include <cstddef>
#include <stdexcept>

namespace sks::test {

class FullDisk {
 public:
  explicit FullDisk(std::size_t bytes) {
    previous_signal_ = std::signal(SIGXFSZ, SIG_IGN);
    if (getrlimit(RLIMIT_FSIZE, &saved_) != 0) throw std::runtime_error("getrlimit failed");
    rlimit small = saved_;
    small.rlim_cur = static_cast<rlim_t>(bytes);
    if (setrlimit(RLIMIT_FSIZE, &small) != 0) throw std::runtime_error("setrlimit failed");
  }
  ~FullDisk() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_signal_);
  }
  FullDisk(const FullDisk&) = delete;
  FullDisk& operator=(const FullDisk&) = delete;

 private:
  rlimit saved_{};
  void (*previous_signal_)(int) = SIG_DFL;
};

}  // namespace sks::test
