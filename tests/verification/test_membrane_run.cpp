// Capsules in the solver: a soft ball covered by a membrane and inflated by a fluid pressure
// settles where Laplace's law p = 2 t sigma / r holds; a bar stretched homogeneously stores the
// membrane's closed-form energy, erodes its capsule in the step the strain reaches the failure
// strain, and keeps the energy balance through the erosion.
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

CapsuleCase capsule(const std::string& part, real thickness, real E) {
  CapsuleCase c;
  c.name = "capsule";
  c.part = part;
  c.thickness = thickness;
  c.E = E;
  c.density = 1100;
  c.where.file = "test";
  return c;
}

// Incompressible neo-Hookean sphere of radius r0, thickness t0 at equibiaxial stretch l:
// sigma = mu (l^2 - l^-4), t = t0 / l^2, r = r0 l, so p = 2 t sigma / r
// = 2 mu t0 / r0 (1/l - 1/l^7) (Green & Adkins 1970; the balloon's pressure-stretch curve).
real laplace_pressure(real mu, real t0, real r0, real l) {
  return 2 * mu * t0 / r0 * (1 / l - std::pow(l, -7));
}

TEST(MembraneRun, InflatedCapsuleSettlesAtLaplacesPressure) {
  const real r0 = 0.02, t0 = 2e-4, E = 3e6, mu = E / 3, p = 8000;
  Case c;
  // the ball inside is a nearly empty gel (E = 30 Pa) that only carries the nodes' mass
  c.materials.push_back(material("gel", "elastic", 1000, {{"E", 30}, {"nu", 0.3}}));
  SphereShape ball;
  ball.radius = r0;
  c.parts.push_back(shape_part("ball", "gel", ball, 0.006));
  c.capsules.push_back(capsule("ball", t0, E));
  PerfusionCase fluid;
  fluid.name = "fluid";
  fluid.part = "ball";
  fluid.pressure = p;
  fluid.bulk_modulus = 0; // a prescribed pressure
  fluid.where.file = "test";
  c.perfusions.push_back(fluid);
  c.run.end_time = 0.04;
  c.run.history_interval = 1e-3;
  c.run.mass_damping = 1500; // 1/s: settles the breathing mode (period ~ 5 ms)
  // The pressure, switched on at t = 0, rings the capsule's stiff modes: at dt_safety 0.9 the
  // central difference's energy swings by 1.5e-3 of the stored energy, (omega dt)^2 / 8 of the
  // rung modes; half the step takes it to a quarter.
  c.run.dt_safety = 0.45;
  RecordingObserver rec;
  const auto model = build_model(c);
  const RunStatistics st = run_model(*model, rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const real V0 = model->volumes[0].volume0;
  const real V = rec.series("fluid.volume").back();
  // The faceted ball: its stretch from the volume ratio, against the stretch where the closed
  // form gives p (below the peak of the curve at l = 7^(1/6) = 1.383). A polyhedron scaled
  // uniformly obeys the same law with r0 = 3 V0 / A0 (virtual work: p dV = t0 A0 dW), which is
  // the sphere's radius for a sphere and takes out the faceting of the coarse mesh.
  real A0 = 0;
  for (const membrane::Reference& r : model->membranes[0].reference)
    A0 += r.area;
  const real r_eff = 3 * V0 / A0;
  EXPECT_NEAR(r_eff, r0, 0.1 * r0);
  const real l_measured = std::cbrt(V / V0);
  real lo = 1, hi = 1.38;
  for (int i = 0; i < 100; ++i) {
    const real mid = 0.5 * (lo + hi);
    (laplace_pressure(mu, t0, r_eff, mid) < p ? lo : hi) = mid;
  }
  EXPECT_GT(l_measured, 1.05); // it did inflate
  EXPECT_NEAR(l_measured, lo, 0.02 * (lo - 1)) << "stretch from Laplace " << lo;
  EXPECT_LT(std::abs(rec.series("kinetic_energy").back()),
            1e-6 * std::abs(rec.series("internal_energy").back()));
  for (const real e : rec.series("energy_error"))
    EXPECT_LT(std::abs(e), 1e-3);
}

TEST(MembraneRun, StretchedCapsuleStoresItsEnergyAndErodesAtTheFailureStrain) {
  const real Lx = 0.01, Wy = 0.002, rate = 50, t0 = 5e-5, E = 50e6, mu = E / 3, eps_f = 0.35;
  Case c;
  c.materials.push_back(material("cortex", "elastic", 1000, {{"E", 1e5}, {"nu", 0.3}}));
  constexpr int nx = 10;
  c.parts.push_back(block_part("bar", "cortex", Vec3::Zero(), Vec3(Lx, Wy, Wy), {nx, 2, 2}));
  CapsuleCase cap = capsule("bar", t0, E);
  cap.failure_strain = eps_f;
  c.capsules.push_back(cap);
  // Uniaxial strain along x at a constant rate: every node moves with v = rate * X.
  c.fixes.push_back(fix("lateral", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), {false, true, true}));
  for (int i = 0; i <= nx; ++i) {
    const real X = Lx * i / nx;
    c.prescribed_velocities.push_back(velocity("slice" + std::to_string(i),
                                               box(Vec3(X - 1e-9, -1, -1), Vec3(X + 1e-9, 1, 1)),
                                               Vec3(rate * X, 0, 0), {true, false, false}));
  }
  const real t_fail = eps_f / rate;
  c.run.end_time = 1.3 * t_fail;
  c.run.history_interval = t_fail / 20;
  RecordingObserver rec;
  const auto model = build_model(c);
  const RunStatistics st = run_model(*model, rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  ASSERT_EQ(model->membranes.size(), 1u);
  const real lateral_area = 4 * Lx * Wy; // the four long faces stretch; the two ends do not
  const long lateral_tris = 4 * nx * 2 * 2;
  const auto t = rec.series("time"), energy = rec.series("capsule.energy");
  const auto eroded = rec.series("capsule.eroded"), err = rec.series("energy_error");
  const auto eroded_energy = rec.series("eroded_energy");
  for (size_t i = 0; i < t.size(); ++i) {
    const real l = 1 + rate * t[i];
    // in-plane F = diag(l, 1) on the long faces: W = mu/2 (l^2 + 1 + 1/l^2 - 3)
    const real W = lateral_area * t0 * 0.5 * mu * (l * l + 1 / (l * l) - 2);
    if (l - 1 < eps_f * (1 - 1e-9)) {
      EXPECT_EQ(eroded[i], 0) << "t = " << t[i];
      EXPECT_NEAR(energy[i], W, 1e-9 * W + 1e-15) << "t = " << t[i];
    } else if (t[i] > t_fail + 2 * st.max_dt) {
      EXPECT_EQ(eroded[i], static_cast<real>(lateral_tris)) << "t = " << t[i];
      EXPECT_EQ(energy[i], 0) << "t = " << t[i];
      // the energy at erosion, W(1 + eps_f) up to one step's stretch, left with the triangles
      const real W_f = lateral_area * t0 * 0.5 * mu *
                       ((1 + eps_f) * (1 + eps_f) + 1 / ((1 + eps_f) * (1 + eps_f)) - 2);
      EXPECT_NEAR(eroded_energy[i], W_f, 0.01 * W_f) << "t = " << t[i];
    }
    EXPECT_LT(std::abs(err[i]), 1e-3) << "t = " << t[i];
  }
  EXPECT_EQ(eroded.back(), static_cast<real>(lateral_tris));
}

} // namespace
} // namespace blunt
