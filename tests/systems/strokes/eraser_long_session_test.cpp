// A long drawing session with the eraser costs no more per eraser sample at its end than at its
// start: counted in strokes looked at point by point, not in time.
#include <gtest/gtest.h>

#include <string>

#include "tests/systems/system_test_support.hpp"

namespace sks::systems {
namespace {

// Stroke k is a short line at x = 30 k (the drawing runs on to the right, as notes on a long
// page do); after every eighth, an eraser rubs across the newest one.
std::string session(int strokes, int first, int last) {
  std::string script;
  int tick = 1;
  for (int k = 0; k < strokes; ++k) {
    const int x = 30 * k;
    script += "at " + std::to_string(tick++) + " pen down " + std::to_string(x) + " 100 pressure 0.8\n";
    for (int y = 110; y <= 150; y += 10) script += "at " + std::to_string(tick++) + " pen move " + std::to_string(x) + " " + std::to_string(y) + "\n";
    script += "at " + std::to_string(tick++) + " pen up " + std::to_string(x) + " 150\n";
    if (k % 8 == 7 && k >= first && k <= last) {
      script += "at " + std::to_string(tick++) + " pen down " + std::to_string(x - 10) + " 125 eraser\n";
      script += "at " + std::to_string(tick++) + " pen move " + std::to_string(x + 10) + " 125 eraser\n";
      script += "at " + std::to_string(tick++) + " pen up " + std::to_string(x + 10) + " 125 eraser\n";
    }
  }
  return script;
}

// The strokes the eraser looked at while it rubbed in strokes [first, last] of a session of `strokes`.
std::uint64_t looked_at(int strokes, int first, int last) {
  Simulation sim = test::drawing_systems();
  const std::uint64_t before = strokes_the_eraser_looked_at();
  test::run_script(sim, session(strokes, first, last));
  return strokes_the_eraser_looked_at() - before;
}

TEST(EraserLongSession, TheLastQuartersErasingCostsNoMoreThanTheFirsts) {
  const int strokes = 800;
  const std::uint64_t first_quarter = looked_at(strokes, 0, strokes / 4 - 1);
  const std::uint64_t last_quarter = looked_at(strokes, 3 * strokes / 4, strokes - 1);
  ASSERT_GT(first_quarter, 0u) << "the eraser looked at the strokes it rubbed";
  EXPECT_LE(static_cast<double>(last_quarter), 1.2 * static_cast<double>(first_quarter))
      << "first quarter " << first_quarter << ", last " << last_quarter << " strokes looked at";
}

TEST(EraserLongSession, ItStillErasesWhatItTouches) {
  Simulation sim = test::drawing_systems();
  test::run_script(sim, session(16, 0, 15));
  std::size_t hidden = 0;
  sim.world().view<const Stroke>().each([&](const Stroke& s) { hidden += s.hidden ? 1 : 0; });
  EXPECT_EQ(hidden, 2u) << "strokes 7 and 15, each under its eraser";
}

}  // namespace
}  // namespace sks::systems
