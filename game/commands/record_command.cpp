#include <cstdio>

#include "engine/core/hex.hpp"
#include "engine/input/script.hpp"
#include "game/commands/commands.hpp"
#include "game/recording.hpp"
#include "game/session.hpp"

namespace sks::game {

int run_record(const RecordOptions& options) {
  const input::InputTrack track = input::load_script(options.script_path, tick_rate);
  const RecordingSummary summary = record_track(track, options.script_path, options.out_path);
  std::printf("recorded %u ticks (%zu events) to %s, %llu bytes, final hash %s\n", summary.ticks, track.events.size(),
              options.out_path.c_str(), static_cast<unsigned long long>(summary.bytes), hex64(summary.final_hash).c_str());
  return 0;
}

}  // namespace sks::game
