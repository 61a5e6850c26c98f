// Mass damping (used to settle organs before an impact): a free block coasting with damping
// alpha slows as exp(-alpha t), and the work the damping removed closes the energy balance.
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

TEST(MassDamping, CoastingBlockDecaysExponentiallyAndTheBalanceCloses) {
  Case c;
  c.run.end_time = 0.02;
  c.run.history_interval = 1e-3;
  c.run.mass_damping = 100; // 1/s
  c.materials.push_back(material("gel", "elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}));
  c.parts.push_back(block_part("block", "gel", Vec3::Zero(), Vec3(0.02, 0.02, 0.02), {2, 2, 2}));
  c.initial_velocities.push_back(
      velocity("push", part_nodes("block"), Vec3(2, 0, 0), {true, true, true}));
  c.histories.push_back(target_history(HistoryCase::Kind::part, "block"));
  RecordingObserver rec;
  ASSERT_TRUE(run_model(*build_model(c), rec).completed);
  const auto t = rec.series("time"), vx = rec.series("block.vx");
  for (size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(vx[i], 2 * std::exp(-100 * t[i]), 2e-4) << "t = " << t[i];
  const real ke0 = 0.5 * 1000 * 8e-6 * 4;
  EXPECT_NEAR(rec.series("damping_work").back(), ke0 * (1 - std::exp(-2 * 100 * 0.02)), 1e-3 * ke0);
  for (const real e : rec.series("energy_error"))
    EXPECT_LT(std::abs(e), 1e-3);
}

} // namespace
} // namespace blunt
