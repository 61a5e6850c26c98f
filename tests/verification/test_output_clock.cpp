// The history clock: rows fall at the first step past each multiple of history_interval, and an
// interval far below the step gives one row per step at no cost per multiple passed (a clock
// that stepped through every multiple would take 1e13 iterations here and never finish).
#include "model/build/build_model.hpp"
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

Case gliding_block(real history_interval) {
  Case c;
  c.run.end_time = 0.01;
  c.run.history_interval = history_interval;
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(block_part("glider", "steel", Vec3::Zero(), Vec3(0.02, 0.02, 0.01), {1, 1, 1}));
  c.parts.back().rigid.velocity = Vec3(0, 0, -2);
  c.histories.push_back(target_history(HistoryCase::Kind::part, "glider"));
  return c;
}

TEST(OutputClock, AnIntervalFarBelowTheStepGivesOneRowPerStep) {
  RunStatistics stats;
  const RecordingObserver rec = run_to_end(gliding_block(1e-15), &stats);
  ASSERT_TRUE(stats.completed);
  ASSERT_GT(stats.steps, 10);
  EXPECT_EQ(static_cast<long>(rec.rows.size()), stats.steps + 1); // the start and every step
}

TEST(OutputClock, RowsFallAtTheFirstStepPastEachMultipleOfTheInterval) {
  const real interval = 1e-3;
  RunStatistics stats;
  const RecordingObserver rec = run_to_end(gliding_block(interval), &stats);
  ASSERT_TRUE(stats.completed);
  ASSERT_LT(stats.max_dt, interval / 4); // several steps between rows
  const auto time = rec.series("time");
  ASSERT_EQ(time.size(), 11u); // t = 0 and the ten multiples up to the end at 10 ms
  for (size_t k = 0; k < time.size(); ++k) {
    EXPECT_GE(time[k], k * interval * (1 - 1e-12)) << "row " << k;
    EXPECT_LT(time[k], k * interval + stats.max_dt) << "row " << k;
  }
}

} // namespace
} // namespace blunt
