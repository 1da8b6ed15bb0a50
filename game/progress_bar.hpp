#pragma once
// A one-line progress bar on stderr for long work (replays, renders). On a terminal it redraws in
// place; otherwise it prints a line at each quarter, so logs stay short.

#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace sks::game {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label) : label_(std::move(label)), terminal_(::isatty(STDERR_FILENO) != 0) {}

  void update(std::uint64_t done, std::uint64_t total) {
    if (total == 0) return;
    const int percent = static_cast<int>(done * 100 / total);
    if (percent == last_percent_) return;
    if (!terminal_ && percent % 25 != 0 && done != total) return;
    last_percent_ = percent;
    const int filled = percent * width / 100;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '-');
    std::fprintf(stderr, "%s%s [%s] %3d%% %llu/%llu%s", terminal_ ? "\r" : "", label_.c_str(), bar.c_str(), percent,
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), terminal_ ? "" : "\n");
    if (terminal_ && done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  static constexpr int width = 30;
  std::string label_;
  bool terminal_;
  int last_percent_ = -1;
};

}  // namespace sks::game
