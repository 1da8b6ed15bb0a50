#include "engine/core/temporary_files.hpp"

#include <atomic>
#include <csignal>
#include <cstring>

#include <unistd.h>

namespace sks {

namespace {

constexpr int slot_count = 32;
constexpr std::size_t path_bytes = 4096;

// Written only while a slot is free (claimed by compare-exchange), read by the handler only while
// it is in use: a path is complete before its slot says so.
char paths[slot_count][path_bytes];
std::atomic<int> states[slot_count];  // 0 free, 1 claimed and being written, 2 in use

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads these");

extern "C" void remove_and_reraise(int signal_number) {
  for (int i = 0; i < slot_count; ++i)
    if (states[i].load(std::memory_order_acquire) == 2) ::unlink(paths[i]);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void remove_temporaries_on_signals() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = remove_and_reraise;
    sigemptyset(&action.sa_mask);
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal_number, &action, nullptr);
    return true;
  }();
  (void)installed;
}

RegisteredTemporary::RegisteredTemporary(const std::filesystem::path& path) {
  const std::string& text = path.native();
  if (text.size() >= path_bytes) return;
  for (int i = 0; i < slot_count; ++i) {
    int free_state = 0;
    if (!states[i].compare_exchange_strong(free_state, 1, std::memory_order_acquire)) continue;
    std::memcpy(paths[i], text.c_str(), text.size() + 1);
    states[i].store(2, std::memory_order_release);
    slot_ = i;
    return;
  }
}

RegisteredTemporary::~RegisteredTemporary() {
  if (slot_ >= 0) states[slot_].store(0, std::memory_order_release);
}

}  // namespace sks
