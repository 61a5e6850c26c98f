// Damage softening in the solver: a bar stretched homogeneously (every node slice prescribed)
// dissipates exactly the closed-form integral of Psi0 dd, books it as the balance's dissipated
// term, keeps the rest as internal energy, and gives the same bits on one and two threads, with
// a perfusion volume and an eroding capsule on it too.
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real E = 1e6, nu = 0.3, rho = 1000, Lx = 0.01, A = 0.002 * 0.002, rate = 50;
const DamageTerm softening{.onset_strain = 0.1, .max_damage = 0.6, .saturation_strain = 0.15};

Case stretched_bar(real end_time, int threads) {
  Case c;
  MaterialCase m = material("gel", "elastic", rho, {{"E", E}, {"nu", nu}});
  m.damage = softening;
  c.materials.push_back(m);
  // 600 tets: two element chunks, so that two threads share the pass
  constexpr int nx = 25;
  c.parts.push_back(block_part("bar", "gel", Vec3::Zero(), Vec3(Lx, 0.002, 0.002), {nx, 2, 2}));
  // Uniaxial strain along x at a constant stretch rate: every node moves with v = rate * X.
  c.fixes.push_back(fix("lateral", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), {false, true, true}));
  for (int i = 0; i <= nx; ++i) {
    const real X = Lx * i / nx;
    c.prescribed_velocities.push_back(velocity("slice" + std::to_string(i),
                                               box(Vec3(X - 1e-9, -1, -1), Vec3(X + 1e-9, 1, 1)),
                                               Vec3(rate * X, 0, 0), {true, false, false}));
  }
  c.run.end_time = end_time;
  c.run.history_interval = end_time / 20;
  c.run.threads = threads;
  return c;
}

// Uniaxial strain F = diag(l, 1, 1): Ibar1 = l^(-2/3) (l^2 + 2), xi = sqrt((Ibar1 - 3) / 3).
real xi_of(real l) {
  return std::sqrt((std::pow(l, -2.0 / 3.0) * (l * l + 2) - 3) / 3);
}

TEST(DamageEnergy, DissipatedTermIsTheClosedFormAndTheBalanceCloses) {
  const real l_end = 1.4, t_end = (l_end - 1) / rate;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(stretched_bar(t_end, 1)), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const real mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu)), V0 = Lx * A;
  const DamageTerm& t = softening;
  const auto d_of = [&](real a) {
    return a <= t.onset_strain
               ? 0
               : t.max_damage * (1 - std::exp(-(a - t.onset_strain) / t.saturation_strain));
  };
  // int Psi0 dd with Psi0 = 3/2 mu xi^2 (neo-Hookean), closed form (see tests/unit/test_damage)
  const auto h = [&](real x) {
    const real s = t.saturation_strain;
    return std::exp(-(x - t.onset_strain) / s) * (x * x + 2 * s * x + 2 * s * s);
  };
  const auto time = rec.series("time"), dissipated = rec.series("dissipated_work");
  const auto internal = rec.series("internal_energy"), err = rec.series("energy_error");
  ASSERT_GE(time.size(), 10u);
  for (size_t i = 0; i < time.size(); ++i) {
    const real l = 1 + rate * time[i], xi = xi_of(l);
    const real D = xi <= t.onset_strain ? 0 : 1.5 * mu * t.max_damage * (h(t.onset_strain) - h(xi));
    const real psi = 1.5 * mu * xi * xi, U = 0.5 * K * (l - 1) * (l - 1);
    const real stored = (1 - d_of(xi)) * psi + U;
    EXPECT_NEAR(dissipated[i], V0 * D, 2e-3 * V0 * (D + stored)) << "t = " << time[i];
    EXPECT_NEAR(internal[i], V0 * stored, 2e-3 * V0 * (D + stored)) << "t = " << time[i];
    EXPECT_LT(std::abs(err[i]), 1e-3) << "t = " << time[i];
  }
  // damage took a real share of the shear energy (uniaxial strain: the volumetric U, which
  // damage leaves alone, is most of the internal energy here)
  const real xi_end = xi_of(1 + rate * time.back());
  EXPECT_GT(dissipated.back(), 0.1 * V0 * 1.5 * mu * xi_end * xi_end); // 17 % here
}

// With every candidate effect on the bar at once: damage, a perfusion volume and a capsule that
// erodes on the way (the surface effects run serially, the elements in two chunks).
Case bar_with_every_effect(real t_end, int threads) {
  Case c = stretched_bar(t_end, threads);
  PerfusionCase fluid;
  fluid.name = "fluid";
  fluid.part = "bar";
  fluid.pressure = 500;
  fluid.bulk_modulus = 2e5;
  fluid.where.file = "test";
  c.perfusions.push_back(fluid);
  CapsuleCase skin;
  skin.name = "skin";
  skin.part = "bar";
  skin.thickness = 5e-5;
  skin.E = 1e6;
  skin.density = 1100;
  skin.failure_strain = 0.2;
  skin.where.file = "test";
  c.capsules.push_back(skin);
  return c;
}

TEST(DamageEnergy, OneAndTwoThreadsGiveTheSameBits) {
  const real t_end = 0.3 / rate;
  RecordingObserver one, two;
  ASSERT_TRUE(run_model(*build_model(bar_with_every_effect(t_end, 1)), one).completed);
  ASSERT_TRUE(run_model(*build_model(bar_with_every_effect(t_end, 2)), two).completed);
  ASSERT_FALSE(one.series("skin.eroded").empty());
  EXPECT_GT(one.series("skin.eroded").back(), 0);    // the capsule tore on the way
  EXPECT_LT(one.series("fluid.pressure").back(), 0); // the bar's volume grew by 30 %

  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (size_t i = 0; i < one.rows.size(); ++i)
    EXPECT_EQ(one.rows[i], two.rows[i]) << "row " << i;
}

} // namespace
} // namespace blunt
