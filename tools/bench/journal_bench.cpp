#include <filesystem>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "engine/journal/journal_reader.hpp"
#include "engine/journal/journal_writer.hpp"
#include "tests/support/synthetic_pen_session.hpp"

namespace sks::bench {
namespace {

constexpr std::uint32_t minute_of_ticks = 60 * 60;

ecs::StateHash hash_for(std::uint32_t tick) {
  ecs::StateHash h;
  h.combined = tick * 0x9E3779B97F4A7C15ull;
  for (const int id : {0, 1, 16, 17, 18, 20, 21, 22})
    h.parts.push_back({static_cast<std::uint16_t>(id), h.combined ^ static_cast<std::uint64_t>(id)});
  return h;
}

std::filesystem::path scratch_path() {
  return std::filesystem::temp_directory_path() / ("sks-bench-" + std::to_string(::getpid()) + ".ssrec");
}

void write_minute(const std::filesystem::path& path, const std::vector<std::vector<input::InputEvent>>& per_tick) {
  std::filesystem::remove(path);
  journal::JournalWriter writer(path, journal::JournalHeader{}, {60, false});
  for (std::uint32_t t = 0; t < per_tick.size(); ++t) {
    writer.record_events(t, per_tick[t]);
    writer.end_tick(t, hash_for(t));
  }
  writer.close();
}

// A minute of 266 Hz pen input with a state hash per tick, written chunk by chunk.
void BM_JournalWriteMinuteOfPen(benchmark::State& state) {
  const auto per_tick = test::synthetic_pen_session(minute_of_ticks, 266.0);
  const auto path = scratch_path();
  for (auto _ : state) write_minute(path, per_tick);
  const auto bytes = std::filesystem::file_size(path);
  state.counters["bytes_per_hour"] = static_cast<double>(bytes) * 60.0;
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
  std::filesystem::remove(path);
}
BENCHMARK(BM_JournalWriteMinuteOfPen)->Unit(benchmark::kMillisecond);

void BM_JournalReadMinuteOfPen(benchmark::State& state) {
  const auto per_tick = test::synthetic_pen_session(minute_of_ticks, 266.0);
  const auto path = scratch_path();
  write_minute(path, per_tick);
  for (auto _ : state) benchmark::DoNotOptimize(journal::load_journal(path).chunks.size());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(std::filesystem::file_size(path)));
  std::filesystem::remove(path);
}
BENCHMARK(BM_JournalReadMinuteOfPen)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench
