// A stop on a rigid body's travel (rigid = { stop = ... }, LS-DYNA's rigid-body stoppers): a
// body in free flight is arrested exactly at its travel, the stop takes its kinetic energy as
// (negative) external work, and a plate stopped at a set compression of the block it strikes
// compresses it no further and then rebounds freely.
#include "app/case/case_file.hpp"
#include "model/build/build_model.hpp"
#include "model/core/error.hpp"
#include "tests/support/crushed_block_set.hpp"
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

Case sliding_block(real travel) {
  Case c;
  c.run.end_time = 0.02;
  c.run.history_interval = 1e-6; // under the step: a row at every step
  c.materials.push_back(material("steel", "rigid", 7800, {}));
  c.parts.push_back(block_part("slider", "steel", Vec3::Zero(), Vec3(0.02, 0.02, 0.01), {1, 1, 1}));
  RigidCase& r = c.parts.back().rigid;
  r.velocity = Vec3(0, 0, -2);
  r.free_translation = {false, false, true};
  r.free_rotation = {false, false, false};
  r.stop = RigidStopCase{travel, std::nullopt, "", std::nullopt, {}};
  c.histories.push_back(target_history(HistoryCase::Kind::part, "slider"));
  return c;
}

TEST(RigidStop, ArrestsAFreeBodyExactlyAtItsTravelAndBooksItsKineticEnergyAsWork) {
  const Case c = sliding_block(0.01);
  const auto model = build_model(c);
  ASSERT_TRUE(model->rigid_bodies.at(0).stop);
  EXPECT_NEAR(model->rigid_bodies[0].stop->direction.z(), -1, 1e-15); // from the velocity
  RecordingObserver rec;
  ASSERT_TRUE(run_model(*model, rec).completed);
  const real mass = 7800 * 0.02 * 0.02 * 0.01;
  const auto uz = rec.series("slider.uz");
  const auto& last = rec.rows.back();
  // Free flight at 2 m/s until 5 ms, then at rest on the stop, never past it.
  for (size_t i = 0; i < rec.rows.size(); ++i) {
    const real t = rec.rows[i][rec.column("time")];
    EXPECT_GE(uz[i], -0.01 - 1e-15) << "t " << t;
    if (t < 0.0049) {
      EXPECT_NEAR(uz[i], -2 * t, 1e-12) << "t " << t;
    }
  }
  EXPECT_NEAR(last[rec.column("slider.uz")], -0.01, 1e-15);
  EXPECT_NEAR(last[rec.column("slider.vz")], 0, 1e-15);
  EXPECT_NEAR(last[rec.column("kinetic_energy")], 0, 1e-15);
  // The stop's reaction (its history column, a row at every step here) is one impulse of m v
  // against the motion, and nothing once the body rests on the stop.
  const auto stop_fz = rec.series("slider.stop_fz");
  const auto dt = rec.series("dt");
  real impulse = 0;
  for (size_t i = 1; i < rec.rows.size(); ++i) // the reaction spans half the step on each side
    impulse += stop_fz[i] * 0.5 * (dt[i - 1] + dt[i]);
  EXPECT_NEAR(impulse, mass * 2, 1e-9 * mass * 2);
  EXPECT_EQ(stop_fz.back(), 0);
  // The stop's work is minus the kinetic energy it took: the balance closes.
  EXPECT_NEAR(last[rec.column("external_work")], -0.5 * mass * 4, 1e-12);
}

TEST(RigidStop, ADirectionTheBodyCannotMoveAlongIsRefusedWithItsFix) {
  Case c = sliding_block(0.01);
  c.parts.back().rigid.stop->direction = Vec3(1, 0, 0); // x is held
  try {
    build_model(c);
    FAIL() << "a stop along a held axis was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("points along x, which the part cannot move along"), std::string::npos)
        << what;
    EXPECT_NE(what.find("free that translation"), std::string::npos) << what;
  }
}

TEST(RigidStop, AStopWithoutADirectionOnABodyAtRestIsRefused) {
  Case c = sliding_block(0.01);
  c.parts.back().rigid.velocity = Vec3::Zero();
  try {
    build_model(c);
    FAIL() << "a stop with no direction was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("has no direction"), std::string::npos) << what;
    EXPECT_NE(what.find("direction = [0, 0, -1]"), std::string::npos) << what;
  }
}

TEST(RigidStop, StopsAPlateAtAFractionOfTheStruckBlocksHeightThenLetsItRebound) {
  std::string text = crushed_block_template;
  const auto fill = [&](const std::string& key, const std::string& value) {
    for (size_t at; (at = text.find(key)) != std::string::npos;)
      text.replace(at, key.size(), value);
  };
  fill("{{id}}", "stopped");
  fill("{{velocity}}", "-1.2");
  const Case free = parse_case_text(text, "block.case.toml");
  const std::string rigid_end = "free_rotation = [false, false, false] }";
  text.replace(text.find(rigid_end), rigid_end.size(),
               "free_rotation = [false, false, false], stop = { compression = 0.2, of = "
               "\"block\" } }");
  const Case stopped = parse_case_text(text, "block.case.toml");
  ASSERT_TRUE(stopped.parts.back().rigid.stop);
  const auto model = build_model(stopped);
  // The 0.2 mm gap of the placement, then 20 % of the block's 10 mm.
  EXPECT_NEAR(model->rigid_bodies.back().stop->travel, 0.0002 + 0.2 * 0.01, 1e-12);

  const RecordingObserver a = run_to_end(free), b = run_to_end(stopped);
  const auto lowest = [](const RecordingObserver& r) {
    const auto uz = r.series("plate.uz");
    return *std::min_element(uz.begin(), uz.end());
  };
  // Unstopped, the plate compresses the block further than 20 %; stopped, exactly 20 %.
  EXPECT_LT(lowest(a), -0.0027);
  EXPECT_NEAR(lowest(b), -0.0022, 1e-9);
  // The block's force at the stop is less than the free impact's peak, and the plate rebounds
  // (the run ends on it, before the end time).
  const real peak_free = max_abs(a.series("plate_block.fz"));
  const real peak_stopped = max_abs(b.series("plate_block.fz"));
  EXPECT_GT(peak_stopped, 0.1 * peak_free);
  EXPECT_LT(peak_stopped, 0.9 * peak_free);
  EXPECT_LT(b.rows.back()[b.column("time")], 0.04);
  EXPECT_GT(b.rows.back()[b.column("plate.vz")], 0);
}

} // namespace
} // namespace blunt
