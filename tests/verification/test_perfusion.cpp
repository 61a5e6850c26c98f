// Perfusion (a closed fluid volume on a part's boundary, p = p0 + K (V0 - V) / V0): a cube
// compressed uniformly carries the law's pressure and stores the fluid's energy in the balance;
// the pressure's forces are the exact gradient of the enclosed volume and sum to zero; a cube
// inflated by p0 oscillates with a closed balance and no net momentum.
#include "model/solver/step_phases.hpp"
#include "model/solver/surface_forces.hpp"
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace blunt {
namespace {

using namespace blunt::testing;

constexpr real side = 0.02, E = 3e3, nu = 0.3, rho = 1000;

Case perfused_cube(real p0, real K) {
  Case c;
  c.materials.push_back(material("tissue", "elastic", rho, {{"E", E}, {"nu", nu}}));
  c.parts.push_back(block_part("cube", "tissue", Vec3::Zero(), Vec3(side, side, side), {3, 3, 3}));
  PerfusionCase p;
  p.name = "blood";
  p.part = "cube";
  p.pressure = p0;
  p.bulk_modulus = K;
  p.where.file = "test";
  c.perfusions.push_back(p);
  return c;
}

TEST(Perfusion, UniformCompressionGivesTheLawsPressureAndStoresItsEnergy) {
  const real K = 2e5, rate = 20; // 1/s: every node moves with v = -rate (X - centre)
  Case c = perfused_cube(0, K);
  const Vec3 centre = Vec3::Constant(side / 2);
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; j <= 3; ++j)
      for (int k = 0; k <= 3; ++k) {
        const Vec3 X = Vec3(i, j, k) * (side / 3);
        c.prescribed_velocities.push_back(
            velocity("n" + std::to_string(i) + std::to_string(j) + std::to_string(k),
                     box(X - Vec3::Constant(1e-9), X + Vec3::Constant(1e-9)), -rate * (X - centre),
                     {true, true, true}));
      }
  c.run.end_time = 0.01; // to a linear stretch of 0.8, J = 0.512
  c.run.dt_safety = 0.2; // the fluid dominates (K = 80 K_tissue): resolve its mode, as below
  c.run.history_interval = 5e-4;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const auto t = rec.series("time"), p = rec.series("blood.pressure");
  const auto V = rec.series("blood.volume"), internal = rec.series("internal_energy");
  const auto err = rec.series("energy_error");
  const real V0 = side * side * side, Kt = E / (3 * (1 - 2 * nu));
  ASSERT_GE(t.size(), 15u);
  for (size_t i = 0; i < t.size(); ++i) {
    const real l = 1 - rate * t[i], J = l * l * l;
    EXPECT_NEAR(V[i], V0 * J, 1e-12 * V0);
    EXPECT_NEAR(p[i], K * (1 - J), 1e-9 * K) << "t = " << t[i];
    // Internal energy: the tissue's K_t/2 (J - 1)^2 (no shape change) plus the fluid's
    // U = K / (2 V0) (V0 - V)^2; the fluid's part is 67 times the tissue's here.
    const real stored = V0 * (0.5 * Kt * (J - 1) * (J - 1) + 0.5 * K * (1 - J) * (1 - J));
    EXPECT_NEAR(internal[i], stored, 2e-3 * stored + 1e-12) << "t = " << t[i];
    EXPECT_LT(std::abs(err[i]), 1e-3) << "t = " << t[i];
  }
}

TEST(Perfusion, ForcesAreThePressureTimesTheVolumeGradientAndSumToZero) {
  const real p0 = 1500, K = 1e5;
  const auto model = build_model(perfused_cube(p0, K));
  ASSERT_EQ(model->volumes.size(), 1u);
  const PressurisedVolume& v = model->volumes[0];
  EXPECT_NEAR(v.volume0, side * side * side, 1e-15);
  SolverState s = initial_state(*model);
  std::mt19937 gen(7);
  std::uniform_real_distribution<real> jitter(-0.1 * side / 3, 0.1 * side / 3);
  for (Vec3& x : s.x)
    x += Vec3(jitter(gen), jitter(gen), jitter(gen));
  (void)compute_surface_forces(*model, s);
  const VolumeState& vs = s.volumes[0];
  // the enclosed volume of the jittered surface equals the sum of the tetrahedra's volumes
  real tets = 0;
  for (const auto& e : model->blocks[0].nodes)
    tets += tet4::signed_volume(s.x[e[0]], s.x[e[1]], s.x[e[2]], s.x[e[3]]);
  EXPECT_NEAR(vs.volume, tets, 1e-12 * tets);
  EXPECT_NEAR(vs.pressure, p0 + K * (v.volume0 - vs.volume) / v.volume0, 1e-9 * K);
  Vec3 total = Vec3::Zero();
  real magnitude = 0;
  std::vector<Vec3> node_force(model->x0.size(), Vec3::Zero());
  for (size_t f = 0; f < v.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3& slot = s.corner_force[static_cast<size_t>(v.first_corner) + 3 * f + k];
      total += slot;
      magnitude += slot.norm();
      node_force[v.nodes[v.faces[f][k]]] += slot;
    }
  EXPECT_LT(total.norm(), 1e-12 * magnitude);
  // f_a = p dV/dx_a, with dV/dx_a by central differences of the enclosed volume
  const auto enclosed = [&](const std::vector<Vec3>& x) {
    real six = 0;
    for (const auto& f : v.faces)
      six += x[v.nodes[f[0]]].dot(x[v.nodes[f[1]]].cross(x[v.nodes[f[2]]]));
    return six / 6;
  };
  for (const size_t a : {size_t(0), v.nodes.size() / 2, v.nodes.size() - 1}) {
    const index_t n = v.nodes[a];
    for (int d = 0; d < 3; ++d) {
      std::vector<Vec3> x = s.x;
      const real h = 1e-7;
      x[n][d] += h;
      const real up = enclosed(x);
      x[n][d] -= 2 * h;
      const real down = enclosed(x);
      const real dV = (up - down) / (2 * h);
      EXPECT_NEAR(node_force[n][d], vs.pressure * dV, 1e-6 * std::abs(vs.pressure) * side * side)
          << "node " << n << " direction " << d;
    }
  }
}

TEST(Perfusion, InflatedCubeKeepsTheBalanceAndItsMomentum) {
  Case c = perfused_cube(300, 2e4); // p0 = 300 Pa inflates the soft cube, K resists
  c.run.end_time = 0.05;
  // Here the fluid is 8 times stiffer than the tissue's bulk, so its breathing mode is the
  // highest of the model and holds all the energy: at the stable step (omega dt near 1.5) the
  // central difference's energy would swing by some (omega dt)^2 / 8 (measured: 0.5 at
  // dt_safety 0.9, 1.5e-3 at 0.05). A step 30 times smaller resolves it (docs/effects.md: where
  // the fluid dominates, lower dt_safety).
  c.run.dt_safety = 0.03;
  c.run.history_interval = 1e-3;
  c.histories.push_back(target_history(HistoryCase::Kind::part, "cube"));
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  const auto V = rec.series("blood.volume"), ke = rec.series("kinetic_energy");
  const auto vx = rec.series("cube.vx"), vy = rec.series("cube.vy"), vz = rec.series("cube.vz");
  const real V0 = side * side * side;
  real V_max = 0, ke_max = 0;
  for (size_t i = 0; i < V.size(); ++i) {
    V_max = std::max(V_max, V[i]);
    ke_max = std::max(ke_max, ke[i]);
    EXPECT_LT(std::abs(rec.series("energy_error")[i]), 1e-3);
    EXPECT_LT(std::abs(vx[i]) + std::abs(vy[i]) + std::abs(vz[i]), 1e-9);
  }
  EXPECT_GT(V_max, 1.005 * V0); // it did inflate
  EXPECT_GT(ke_max, 0);
}

} // namespace
} // namespace blunt
