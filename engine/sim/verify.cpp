#include "engine/sim/verify.hpp"

#include "engine/core/hex.hpp"
#include "engine/sim/track_player.hpp"

namespace sks {

namespace {

std::vector<std::string> differing_parts(const journal::Chunk& chunk, std::uint32_t tick_in_chunk,
                                         const ecs::StateHash& replayed, const ecs::World& world) {
  std::vector<std::string> names;
  const std::size_t n = chunk.part_ids.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint16_t id = chunk.part_ids[i];
    const std::uint16_t recorded = chunk.part_fragments[std::size_t{tick_in_chunk} * n + i];
    const ecs::StateHashPart* found = nullptr;
    for (const ecs::StateHashPart& part : replayed.parts)
      if (part.id == id) found = &part;
    if (found == nullptr) names.push_back(std::string(world.component_name(id)) + " (missing in replay)");
    else if (journal::hash_fragment(found->hash) != recorded) names.push_back(world.component_name(id));
  }
  for (const ecs::StateHashPart& part : replayed.parts) {
    bool recorded = false;
    for (const std::uint16_t id : chunk.part_ids) recorded = recorded || id == part.id;
    if (!recorded) names.push_back(std::string(world.component_name(part.id)) + " (not in the recording)");
  }
  return names;
}

}  // namespace

VerifyReport verify_journal(const journal::JournalContents& journal, Simulation& simulation, const ProgressCallback& progress) {
  VerifyReport report;
  const input::InputTrack track = journal.to_track();
  TrackPlayer player(simulation, track);
  const std::uint32_t total = track.tick_count;
  for (const journal::Chunk& chunk : journal.chunks) {
    for (std::uint32_t i = 0; i < chunk.tick_count; ++i) {
      const std::uint32_t tick = player.step();
      const ecs::StateHash hash = simulation.world().state_hash();
      if (hash.combined != chunk.tick_hashes[i]) {
        report.divergence = Divergence{tick, chunk.tick_hashes[i], hash.combined,
                                       differing_parts(chunk, i, hash, simulation.world())};
        return report;
      }
      report.ticks_verified = tick + 1;
      report.final_hash = hash.combined;
      if (progress && (tick % 600 == 0 || tick + 1 == total)) progress(tick + 1, total);
    }
  }
  return report;
}

std::string describe(const Divergence& d) {
  std::string text = "tick " + std::to_string(d.tick) + " differs: recorded hash " + hex64(d.recorded_hash) +
                     ", replayed " + hex64(d.replayed_hash);
  if (d.differing_parts.empty()) return text + " (no single component's fragment differs)";
  text += "; component";
  if (d.differing_parts.size() > 1) text += "s";
  for (std::size_t i = 0; i < d.differing_parts.size(); ++i) text += (i == 0 ? " " : ", ") + d.differing_parts[i];
  return text;
}

}  // namespace sks
