// [[added_mass]]: mass without stiffness, shared by the selected nodes in proportion to their
// own mass. The model's mass rises by exactly the mass added, the selected region's density
// uniformly; and a column with a heavy added mass on its top vibrates as a spring-mass system,
// omega = sqrt(k / (M + m/3)) with k = E A / L (Rayleigh's correction for the column's own mass).
#include "tests/support/model_cases.hpp"

#include <gtest/gtest.h>
#include <numbers>
#include <numeric>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real kE = 1e6, kRho = 1000, kSide = 0.02, kLength = 0.2, kAdded = 0.8; // SI

// A column of nu = 0 (so k = E A / L exactly), base fixed, lateral motion free, with kAdded kg
// on its top face (the top layer of nodes).
Case column_with_top_mass() {
  Case c;
  c.materials.push_back(material("rubber", "elastic", kRho, {{"E", kE}, {"nu", 0.0}}));
  c.parts.push_back(
      block_part("column", "rubber", Vec3::Zero(), Vec3(kSide, kSide, kLength), {2, 2, 10}));
  c.fixes.push_back(fix("base", box(Vec3(-1, -1, -1e-9), Vec3(1, 1, 1e-9)), {true, true, true}));
  AddedMassCase top;
  top.name = "head";
  top.nodes = box(Vec3(-1, -1, kLength - 1e-9), Vec3(1, 1, kLength + 1e-9));
  top.mass = kAdded;
  c.added_masses.push_back(top);
  c.histories.push_back(node_history("top", Vec3(kSide / 2, kSide / 2, kLength)));
  return c;
}

TEST(AddedMass, TheModelGainsExactlyTheMassAddedSharedInProportionToEachNodesOwnMass) {
  Case bare = column_with_top_mass();
  bare.added_masses.clear();
  const auto without = build_model(bare, nullptr);
  const auto with = build_model(column_with_top_mass(), nullptr);
  const real m0 = std::accumulate(without->mass.begin(), without->mass.end(), 0.0);
  const real m1 = std::accumulate(with->mass.begin(), with->mass.end(), 0.0);
  EXPECT_NEAR(m0, kRho * kSide * kSide * kLength, 1e-12);
  EXPECT_NEAR(m1 - m0, kAdded, 1e-12);
  // One factor for every selected node (a uniform rise in density), none elsewhere.
  real selected = 0;
  for (size_t n = 0; n < with->x0.size(); ++n)
    if (std::abs(with->x0[n].z() - kLength) < 1e-9) selected += without->mass[n];
  const real factor = 1 + kAdded / selected;
  for (size_t n = 0; n < with->x0.size(); ++n) {
    const bool on_top = std::abs(with->x0[n].z() - kLength) < 1e-9;
    EXPECT_NEAR(with->mass[n], without->mass[n] * (on_top ? factor : 1), 1e-12) << "node " << n;
  }
  ASSERT_EQ(with->summary.added_masses.size(), 1u);
  EXPECT_EQ(with->summary.added_masses[0].nodes, 9);
}

// skip_parts: two columns side by side under one band; the skipped one's nodes gain nothing,
// and the other carries the whole mass, its band's density rising uniformly.
TEST(AddedMass, ASkippedPartCarriesNoneOfTheMassAndTheOthersCarryAllOfIt) {
  Case c = column_with_top_mass();
  c.parts.push_back(block_part("organ", "rubber", Vec3(2 * kSide, 0, 0),
                               Vec3(3 * kSide, kSide, kLength), {2, 2, 10}));
  Case bare = c;
  bare.added_masses.clear();
  c.added_masses[0].skip_parts = {"organ"};
  const auto without = build_model(bare, nullptr);
  const auto with = build_model(c, nullptr);
  const real m0 = std::accumulate(without->mass.begin(), without->mass.end(), 0.0);
  const real m1 = std::accumulate(with->mass.begin(), with->mass.end(), 0.0);
  EXPECT_NEAR(m1 - m0, kAdded, 1e-12);
  real column_top = 0;
  for (size_t n = 0; n < with->x0.size(); ++n)
    if (std::abs(with->x0[n].z() - kLength) < 1e-9 && with->x0[n].x() < 1.5 * kSide)
      column_top += without->mass[n];
  const real factor = 1 + kAdded / column_top;
  for (size_t n = 0; n < with->x0.size(); ++n) {
    const bool on_top = std::abs(with->x0[n].z() - kLength) < 1e-9;
    const bool in_column = with->x0[n].x() < 1.5 * kSide;
    EXPECT_NEAR(with->mass[n], without->mass[n] * (on_top && in_column ? factor : 1), 1e-12)
        << "node " << n;
  }
  EXPECT_EQ(with->summary.added_masses[0].nodes, 9);
}

TEST(AddedMass, AColumnUnderAHeavyTopMassVibratesAtTheSpringMassFrequency) {
  Case c = column_with_top_mass();
  const real v0 = 0.01; // m/s, a small push of the top: 0.2 mm amplitude, 0.1 % strain
  c.initial_velocities.push_back(
      velocity("push", box(Vec3(-1, -1, kLength - 1e-9), Vec3(1, 1, kLength + 1e-9)),
               Vec3(0, 0, v0), {false, false, true}));
  const real k = kE * kSide * kSide / kLength;
  const real m = kRho * kSide * kSide * kLength;
  const real omega = std::sqrt(k / (kAdded + m / 3));
  const real period = 2 * std::numbers::pi / omega;
  c.run.end_time = 1.2 * period;
  c.run.history_interval = period / 2000;
  const RecordingObserver rec = run_to_end(c);
  // The period from the top's zero crossings, down after half a period and up after a whole one
  // (its first peak comes early: the push at the top sets the column's higher modes going too).
  const std::vector<real> t = rec.series("time"), uz = rec.series("top.uz");
  real down = 0, up = 0;
  for (size_t i = 1; i < uz.size(); ++i) {
    if (down == 0 && uz[i - 1] > 0 && uz[i] <= 0) down = t[i];
    if (down > 0 && up == 0 && uz[i - 1] < 0 && uz[i] >= 0) up = t[i];
  }
  EXPECT_NEAR(down, period / 2, 0.015 * period / 2);
  EXPECT_NEAR(up, period, 0.015 * period);
  const auto peak = std::max_element(uz.begin(), uz.end()) - uz.begin();
  // As high as the first mode's share of the push predicts: modal velocity (M + m_top) v0 /
  // (M + m/3) for a linear mode shape, m_top = m/20 the top layer's lumped mass.
  EXPECT_NEAR(uz[static_cast<size_t>(peak)], (kAdded + m / 20) * v0 / ((kAdded + m / 3) * omega),
              0.02 * v0 / omega);
}

} // namespace
} // namespace blunt
