#pragma once
// What a session window says that is not in the World, on its HUD: the result of a save, time
// the loop had to drop. A notice shows for a few seconds, or until the next one; each is also
// written to stderr, for the terminal and the logs.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

namespace sks::game {

class WindowNotices {
 public:
  static constexpr std::uint64_t shown_us = 5'000'000;

  // Shown from the next frame on.
  void say(std::string text) {
    std::fprintf(stderr, "%s\n", text.c_str());
    pending_ = std::move(text);
  }

  // Shown as say() shows it, for text already written to stderr in other words.
  void show(std::string text) { pending_ = std::move(text); }

  // Said as say() does, then shown whenever no other notice is, until the window closes: what
  // stays true for the rest of the session (recording stopped).
  void keep(std::string text) {
    say(text);
    standing_ = std::move(text);
  }

  bool pending() const { return pending_.has_value(); }

  // The line to show at `now_us` (the window's clock); empty when there is none.
  const std::string& line(std::uint64_t now_us) {
    if (pending_) {
      text_ = std::move(*pending_);
      pending_.reset();
      until_us_ = now_us + shown_us;
    }
    if (now_us >= until_us_) text_.clear();
    return text_.empty() ? standing_ : text_;
  }

 private:
  std::string text_;
  std::string standing_;
  std::optional<std::string> pending_;
  std::uint64_t until_us_ = 0;
};

}  // namespace sks::game
