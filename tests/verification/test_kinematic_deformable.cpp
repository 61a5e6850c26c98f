// Kinematic contact between two deformable parts (model/contact/kinematic_deformable.*): two
// elastic bars of one length meeting end to end, of impedances Z1 = rho c A1 and Z2 = r Z1, touch
// for two wave transits 2 L / c with the force v Z1 r / (1 + r), and part with the striker at
// v (1 - r) / (1 + r) and the struck bar at 2 v / (1 + r) (1D wave theory); momentum is exchanged
// exactly, the ends never pass through each other, and none of this moves with the time step or
// when the striker's mesh is finer than the struck bar's.
#include "model/core/error.hpp"
#include "tests/support/model_cases.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real kLength = 0.05, kSide = 0.01, kGap = 1e-4, kSpeed = 1;
constexpr real kDensity = 1000, kModulus = 1e6;
// The struck bar's section is wider by this on every side, so that the striker's edge nodes lie
// over its end face, not on the planes of its side faces (where they would be on its surface).
constexpr real kOverhang = 2.5e-4;
constexpr real kRatio = (kSide + 2 * kOverhang) * (kSide + 2 * kOverhang) / (kSide * kSide);

// Bar "striker" on [0, L] moving at +v along z into bar "struck" on [L + gap, 2 L + gap], both
// free. nu = 0, so the bars carry plane waves at c = sqrt(E / rho) (31.6 m/s) whatever their
// section. `striker_divisions` across the striker's section (the struck bar has 2 x 2).
Case bars(int striker_divisions, real dt_safety = 0.9) {
  Case c;
  c.run.end_time = 5e-3;
  c.run.history_interval = 0; // every step
  c.run.dt_safety = dt_safety;
  c.materials.push_back(material("gel", "elastic", kDensity, {{"E", kModulus}, {"nu", 0.0}}));
  c.parts.push_back(block_part("striker", "gel", Vec3(0, 0, 0), Vec3(kSide, kSide, kLength),
                               {striker_divisions, striker_divisions, 20}));
  const real wide = kSide + 2 * kOverhang;
  c.parts.push_back(block_part("struck", "gel", Vec3(-kOverhang, -kOverhang, kLength + kGap),
                               Vec3(wide, wide, kLength), {2, 2, 20}));
  c.initial_velocities.push_back(
      velocity("throw", part_nodes("striker"), Vec3(0, 0, kSpeed), {true, true, true}));
  ContactCase pair = contact("striker", "struck");
  pair.method = ContactCase::Method::kinematic;
  c.contacts.push_back(pair);
  c.histories.push_back(target_history(HistoryCase::Kind::part, "striker"));
  c.histories.push_back(target_history(HistoryCase::Kind::part, "struck"));
  c.histories.push_back(node_history("striker_end", Vec3(kSide / 2, kSide / 2, kLength)));
  c.histories.push_back(node_history("struck_end", Vec3(kSide / 2, kSide / 2, kLength + kGap)));
  return c;
}

struct Impact {
  real mean_force = 0;              // N, over the rows in contact
  real duration = 0;                // s, first to last row in contact
  real striker_v = 0, struck_v = 0; // m/s, at the end
  real closest_gap = 0;             // m, between the two ends' corner nodes
};

Impact impact(const Case& c) {
  RunStatistics stats;
  const RecordingObserver rec = run_to_end(c, &stats);
  EXPECT_EQ(stats.contacts.at(0).released_nodes, 0);
  EXPECT_LT(max_abs(rec.series("energy_error")), 0.02);
  const real mass = kDensity * kSide * kSide * kLength;
  expect_momentum_kept(rec, "striker", mass, "struck", kRatio * mass, 1e-12 * mass * kSpeed);
  const auto time = rec.series("time"), force = rec.series("striker_struck.fz");
  const auto u_striker = rec.series("striker_end.uz"), u_struck = rec.series("struck_end.uz");
  Impact out;
  real first = -1, last = -1, impulse = 0;
  out.closest_gap = kGap;
  for (size_t r = 1; r < time.size(); ++r) {
    out.closest_gap = std::min(out.closest_gap, kGap + u_struck[r] - u_striker[r]);
    if (force[r] == 0) continue;
    if (first < 0) first = time[r];
    last = time[r];
    impulse += -force[r] * (time[r] - time[r - 1]); // the force on the striker is along -z
  }
  out.duration = last - first;
  out.mean_force = impulse / out.duration;
  out.striker_v = rec.series("striker.vz").back();
  out.struck_v = rec.series("struck.vz").back();
  return out;
}

// The 1D answer for the bars of bars().
struct WaveTheory {
  real force = 0, duration = 0, striker_v = 0, struck_v = 0;
};
WaveTheory wave_theory() {
  const real wave = std::sqrt(kModulus / kDensity);
  const real z1 = kDensity * wave * kSide * kSide;
  return {kSpeed * z1 * kRatio / (1 + kRatio), 2 * kLength / wave,
          kSpeed * (1 - kRatio) / (1 + kRatio), 2 * kSpeed / (1 + kRatio)};
}

void expect_wave_theory(const Impact& got) {
  const WaveTheory want = wave_theory();
  EXPECT_NEAR(got.mean_force, want.force, 0.05 * want.force);     // 1.66 N
  EXPECT_NEAR(got.duration, want.duration, 0.05 * want.duration); // 3.16 ms
  EXPECT_NEAR(got.striker_v, want.striker_v, 0.05 * kSpeed);      // -0.05 m/s
  EXPECT_NEAR(got.struck_v, want.struck_v, 0.05 * kSpeed);        // 0.95 m/s (blunt: 0.925)
  // The ends close the gap and do not pass through each other (1 um on 2.5 mm elements).
  EXPECT_LT(got.closest_gap, 0.01 * kGap);
  EXPECT_GT(got.closest_gap, -1e-6);
}

TEST(KinematicDeformable, BarsMeetingEndToEndFollowWaveTheory) {
  const Impact base = impact(bars(2));
  expect_wave_theory(base);
  // No stiffness, so only the time step could move it: halved, the force moves by < 1 %.
  const Impact half_step = impact(bars(2, 0.45));
  EXPECT_NEAR(half_step.mean_force, base.mean_force, 0.01 * base.mean_force);
  EXPECT_NEAR(half_step.struck_v, base.struck_v, 0.01 * kSpeed);
}

TEST(KinematicDeformable, AFinerStrikerOnACoarserFaceKeepsTheAnswer) {
  // The striker's section in 4 x 4 elements against the struck bar's 2 x 2: slave nodes lie
  // inside master faces and every master node is shared by several constraints (the
  // Gauss-Seidel sweeps couple them).
  expect_wave_theory(impact(bars(4)));
}

// Friction on the pair (the sliding soft tissue's on its bones) leaves a head-on impact what the
// wave theory says: it acts only on the slip of the faces' Poisson expansion, not along the blow.
TEST(KinematicDeformable, FrictionOnAHeadOnImpactKeepsTheWaveTheory) {
  Case c = bars(2);
  c.contacts.front().friction.static_coefficient = 0.3;
  c.contacts.front().friction.dynamic_coefficient = 0.3;
  expect_wave_theory(impact(c));
}

// The finer striker's contact is held for two wave transits, its master nodes shared by several
// constraints. Each step's Gauss-Seidel starts from the force of the step before, so a held
// contact converges in a few sweeps; run.kinematic_contact_solves counts them.
TEST(KinematicDeformable, AHeldContactConvergesInAFewSweepsFromTheStepBefore) {
  RunStatistics stats;
  run_to_end(bars(4), &stats);
  const KinematicSolveStats& k = stats.kinematic_solves;
  ASSERT_GT(k.solves, 50); // the steps in contact
  EXPECT_EQ(k.at_cap, 0);
  EXPECT_EQ(stats.kinematic_sweep_cap, 500);
  // 7.1 sweeps a step on average, at most 10; started from zero every step, the same solves
  // take 9.3 (measured with the warm start taken out).
  EXPECT_LT(double(k.sweeps) / double(k.solves), 8.0);
  EXPECT_LE(k.most_sweeps, 10);
  EXPECT_EQ(k.constraints / k.solves, 25); // the striker's 5 x 5 end nodes
}

} // namespace
} // namespace blunt
