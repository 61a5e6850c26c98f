// A collapsing step is an event: a bar crushed homogeneously along z (every node slice driven at
// v = -rate Z, so every element flattens alike) stops at the first step below a tenth of the
// first one, naming the part and the place of the crushed element; with step_collapse = "erode"
// the crushed elements erode instead, their energy booked, and the run completes balanced.
#include "tests/support/model_cases.hpp"

#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real kHeight = 0.01, kRate = 200; // m, 1/s: the bar is flat after 5 ms

Case crushed_bar(RunCase::StepCollapse action) {
  Case c;
  c.materials.push_back(material("tissue", "elastic", 1000, {{"E", 1e5}, {"nu", 0.3}}));
  c.parts.push_back(
      block_part("bar", "tissue", Vec3::Zero(), Vec3(0.004, 0.004, kHeight), {2, 2, 5}));
  c.fixes.push_back(fix("lateral", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), {true, true, false}));
  for (int i = 0; i <= 5; ++i) {
    const real Z = kHeight * i / 5;
    c.prescribed_velocities.push_back(velocity("slice" + std::to_string(i),
                                               box(Vec3(-1, -1, Z - 1e-9), Vec3(1, 1, Z + 1e-9)),
                                               Vec3(0, 0, -kRate * Z), {false, false, true}));
  }
  c.run.end_time = 0.95 / kRate; // down to 5 % of the height
  c.run.step_collapse = action;
  return c;
}

TEST(StepCollapse, ACrushedBarStopsAtTheFirstStepBelowATenthOfTheFirstNamingPartAndPlace) {
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(crushed_bar(RunCase::StepCollapse::stop)), rec);
  ASSERT_FALSE(st.completed) << "the run went on at a collapsed step";
  EXPECT_NE(st.stop_reason.find("time step collapsed"), std::string::npos) << st.stop_reason;
  EXPECT_NE(st.stop_reason.find("part 'bar'"), std::string::npos) << st.stop_reason;
  EXPECT_NE(st.stop_reason.find(" at ("), std::string::npos) << st.stop_reason;
  const std::vector<real> dt = rec.series("dt");
  ASSERT_GT(dt.size(), 10u);
  // Every step taken was at least a tenth of the first; the last row is the stop's, the first
  // step below it, and only just below: the run stopped at the crossing, not after a slow-down
  // (the step shrinks by about 1 % a step here).
  for (size_t i = 0; i + 1 < dt.size(); ++i)
    EXPECT_GE(dt[i], 0.1 * dt.front()) << "row " << i;
  EXPECT_LT(dt.back(), 0.1 * dt.front());
  EXPECT_GT(dt.back(), 0.095 * dt.front());
  // Stopped before the end, at a stretch where the elements are flattened (a tenfold step
  // needs the altitude down by more than half at least, whatever the wave speed does).
  EXPECT_LT(st.end_time, 0.95 / kRate);
  EXPECT_GT(st.end_time, 0.5 / kRate);
  // report.json's run.min_stable_dt and most_crushed_element: the stable step that stopped it,
  // at the stop, and an element of the bar flattened along z as the whole bar is: a tetrahedron
  // in a layer of the bar's 5 has an altitude at most the layer's height, (1 - rate t) H / 5.
  EXPECT_LT(st.min_stable_dt, 0.1 * dt.front());
  EXPECT_NEAR(st.min_stable_dt_time, st.end_time, 2 * dt.front());
  ASSERT_GE(st.most_crushed.element, 0);
  EXPECT_EQ(st.most_crushed.part, "bar");
  EXPECT_LE(st.most_crushed.altitude, (1 - kRate * st.end_time) * kHeight / 5 * (1 + 1e-6));
  EXPECT_LT(st.most_crushed.altitude / st.most_crushed.initial_altitude, 0.5);
}

TEST(StepCollapse, WithErosionTheCrushedElementsGoTheirEnergyBookedAndTheRunCompletesBalanced) {
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(crushed_bar(RunCase::StepCollapse::erode)), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const std::vector<real> eroded_mass = rec.series("eroded_mass");
  const std::vector<real> eroded_energy = rec.series("eroded_energy");
  const std::vector<real> err = rec.series("energy_error");
  const real total_mass = 1000 * 0.004 * 0.004 * kHeight;
  // Every element flattens alike, so all of them erode by the end, and not before their step
  // has fallen to a tenth: the eroded energy is the strain energy they held.
  EXPECT_NEAR(eroded_mass.back(), total_mass, 1e-9 * total_mass);
  EXPECT_GT(eroded_energy.back(), 0);
  EXPECT_EQ(st.most_crushed.element, -1); // none left alive to name
  for (const real e : err)
    EXPECT_LT(std::abs(e), 1e-3);
}

// An element driven through zero volume within one step (a corner at 5 km/s, 13 times the pad's
// wave speed, so it crosses the 10 mm pad in under one stable step) never shows a collapsing
// step: it inverts.
// With step_collapse = "stop" that stops the run (InvertedElement.*); with "erode" it erodes as a
// crushed element does, and the run goes on, saying so.
TEST(StepCollapse, WithErosionAnElementThatInvertsWithinAStepErodesAndTheRunSaysSo) {
  Case c = spiked_pad(5000);
  c.run.step_collapse = RunCase::StepCollapse::erode;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  EXPECT_GT(rec.series("eroded_mass").back(), 0);
  ASSERT_FALSE(st.warnings.empty());
  EXPECT_NE(st.warnings.back().find("inverted within a step and eroded"), std::string::npos)
      << st.warnings.back();
  EXPECT_NE(st.warnings.back().find("part 'pad'"), std::string::npos) << st.warnings.back();
}

} // namespace
} // namespace blunt
