// sketchstage_soak: a long session replayed headless, as the live loop runs it (each tick stepped,
// hashed and journaled), with the resident memory and the CPU time per tick reported for every
// simulated minute. Fails when memory grows after the warm-up or ticks get slower.
// Usage: sketchstage_soak [--minutes N] [--session draw|present] [--warmup M] [--print-script]

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/input/script.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/recording.hpp"
#include "game/draw/drawing_session.hpp"
#include "tools/soak/soak_scripts.hpp"

namespace {

using namespace sks;

// AddressSanitizer keeps freed memory in quarantine for a while, so resident memory grows under it
// whatever the program does: there the bound is reported, not enforced (LeakSanitizer still checks).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool memory_bound_applies = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool memory_bound_applies = false;
#else
constexpr bool memory_bound_applies = true;
#endif
#else
constexpr bool memory_bound_applies = true;
#endif

// Kilobytes of /proc/self/status's `field` (VmRSS: now, VmHWM: the peak).
long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::strtol(line.c_str() + std::char_traits<char>::length(field), nullptr, 10);
  return -1;
}

double megabytes(long kb) { return static_cast<double>(kb) / 1024.0; }

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

struct Minute {
  long rss_kb = 0;
  double cpu_ms_per_tick = 0.0;
};

struct Options {
  int minutes = 60;
  int warmup = 5;
  std::string session = "present";
  bool print_script = false;  // only print the script (to play it with `sketchstage present --script`)
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--print-script") {
      o.print_script = true;
      continue;
    }
    if (i + 1 >= argc) return false;
    if (a == "--minutes") o.minutes = std::atoi(argv[++i]);
    else if (a == "--warmup") o.warmup = std::atoi(argv[++i]);
    else if (a == "--session") o.session = argv[++i];
    else return false;
  }
  return o.minutes >= 2 && o.warmup >= 1 && o.warmup < o.minutes && (o.session == "draw" || o.session == "present");
}

Simulation make_simulation(const std::string& session) {
  if (session == "draw") return game::make_drawing_simulation(0);
  const std::filesystem::path site = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf";
  return game::make_presentation_simulation(0, game::load_presentation_scene(site), game::presentation_gesture_set_text());
}

double mean_cpu(const std::vector<Minute>& minutes, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += minutes[i].cpu_ms_per_tick;
  return sum / static_cast<double>(to - from);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: sketchstage_soak [--minutes N>=2] [--session draw|present] [--warmup M<N] [--print-script]\n");
    return 2;
  }
  const std::string text = o.session == "draw" ? soak::drawing_script(o.minutes) : soak::presentation_script(o.minutes);
  if (o.print_script) {
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  const input::InputTrack track = input::parse_script(text, o.session + "-soak.txt", game::tick_rate);
  Simulation simulation = make_simulation(o.session);
  const std::filesystem::path journal_path =
      std::filesystem::temp_directory_path() / ("sketchstage-soak-" + std::to_string(::getpid()) + ".ssrec");
  journal::JournalWriter writer(journal_path, game::make_journal_header("soak", 0));
  TrackPlayer player(simulation, track);
  player.attach_recorder(&writer);
  std::vector<Minute> minutes;
  const std::uint32_t ticks_per_minute = 60 * game::tick_rate;
  double minute_start = thread_cpu_seconds();
  std::printf("minute  resident MB  CPU ms per tick\n");
  while (!player.finished()) {
    const std::uint32_t tick = player.step();
    writer.end_tick(tick, simulation.world().state_hash());
    if ((tick + 1) % ticks_per_minute != 0) continue;
    const double now = thread_cpu_seconds();
    minutes.push_back({status_kb("VmRSS:"), (now - minute_start) * 1e3 / ticks_per_minute});
    minute_start = now;
    std::printf("%6zu  %11.1f  %15.3f\n", minutes.size(), megabytes(minutes.back().rss_kb), minutes.back().cpu_ms_per_tick);
    std::fflush(stdout);
  }
  writer.close();
  const auto journal_mb = static_cast<double>(std::filesystem::file_size(journal_path)) / 1048576.0;
  std::filesystem::remove(journal_path);

  const std::size_t w = static_cast<std::size_t>(o.warmup), n = minutes.size();
  const long growth_kb = minutes.back().rss_kb - minutes[w - 1].rss_kb;
  const std::size_t quarter = std::max<std::size_t>((n - w) / 4, 1);
  const double early = mean_cpu(minutes, w, w + quarter), late = mean_cpu(minutes, n - quarter, n);
  std::printf("%s: %d minutes, %u ticks; peak resident %.1f MB; after the %d-minute warm-up resident %+.1f MB; "
              "CPU per tick %.3f ms early, %.3f ms late (x%.2f); journal %.1f MB\n",
              o.session.c_str(), o.minutes, player.tick_count(), megabytes(status_kb("VmHWM:")), o.warmup, megabytes(growth_kb),
              early, late, late / early, journal_mb);
  // Bounds with room for the allocator's own rounding and a loaded machine's noise.
  const bool grows = memory_bound_applies && growth_kb > 4096;
  if (!memory_bound_applies) std::printf("(AddressSanitizer build: its quarantine holds freed memory; the memory bound is not checked)\n");
  const bool slows = late > 1.5 * early + 0.005;
  if (grows) std::fprintf(stderr, "soak: resident memory grew %.1f MB after the warm-up\n", megabytes(growth_kb));
  if (slows) std::fprintf(stderr, "soak: ticks got slower, %.3f ms -> %.3f ms\n", early, late);
  return grows || slows ? 1 : 0;
}
