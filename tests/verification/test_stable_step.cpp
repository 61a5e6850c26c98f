// The assembled critical step (model/solver/assembled_step.hpp) against the dense eigenvalue
// problem of linear elasticity, and the run's use of it under mass scaling.
#include "model/solver/assembled_step.hpp"
#include "tests/support/model_cases.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

// 2 / sqrt(lambda_max(M^-1/2 K M^-1/2)) with K assembled here from the small-strain stiffness
// of each linear tet, K_ab,ij = V [lambda g_ai g_bj + mu (g_aj g_bi + delta_ij g_a . g_b)], g_a
// the gradient of the a-th barycentric coordinate (from the inverse of [1 x y z]), and the
// degrees of freedom in `held` removed.
real dense_critical_step(const Model& m, real E, real nu, const std::vector<bool>& held) {
  const real lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const auto n = static_cast<Eigen::Index>(3 * m.x0.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (const auto& t : m.topology.tets) {
    Eigen::Matrix4d P;
    for (int a = 0; a < 4; ++a)
      P.row(a) << 1, m.x0[t[a]].x(), m.x0[t[a]].y(), m.x0[t[a]].z();
    const real V = std::abs(P.determinant()) / 6;
    const Eigen::Matrix4d C = P.inverse(); // column a: coefficients of barycentric coordinate a
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const Vec3 ga = C.col(a).tail<3>(), gb = C.col(b).tail<3>();
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            K(3 * t[a] + i, 3 * t[b] + j) +=
                V * (lambda * ga[i] * gb[j] + mu * (ga[j] * gb[i] + (i == j ? ga.dot(gb) : 0)));
      }
  }
  std::vector<Eigen::Index> kept;
  for (Eigen::Index d = 0; d < n; ++d)
    if (!held[static_cast<size_t>(d)]) kept.push_back(d);
  const auto k = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd A(k, k);
  for (Eigen::Index r = 0; r < k; ++r)
    for (Eigen::Index c = 0; c < k; ++c)
      A(r, c) = K(kept[r], kept[c]) / std::sqrt(m.mass[static_cast<size_t>(kept[r] / 3)] *
                                                m.mass[static_cast<size_t>(kept[c] / 3)]);
  const real largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff();
  return 2 / std::sqrt(largest);
}

Case bar_case(Vec3 size, std::array<int, 3> divisions) {
  Case c;
  c.run.end_time = 1e-4;
  c.materials.push_back(material("steel", "elastic", 7850, {{"E", 210e9}, {"nu", 0.3}}));
  c.parts.push_back(block_part("bar", "steel", Vec3::Zero(), size, divisions));
  return c;
}

TEST(AssembledStep, FreeBlockMatchesTheDenseEigenvalue) {
  const auto model = build_model(bar_case(Vec3(0.03, 0.01, 0.01), {3, 1, 1}));
  const real exact =
      dense_critical_step(*model, 210e9, 0.3, std::vector<bool>(3 * model->x0.size()));
  const AssembledStep a = estimate_assembled_step(*model, model->summary.initial_dt);
  EXPECT_NEAR(a.critical_dt / exact, 1, 1e-5) << a.critical_dt << " s against " << exact << " s";
  EXPECT_LT(a.ritz_residual, 1e-3);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_NEAR(a.parts[0].share, 1, 1e-12);
}

// A clamped end holds its degrees of freedom: they leave the problem, and the step follows.
TEST(AssembledStep, ClampedBarMatchesTheDenseEigenvalueWithoutItsHeldNodes) {
  Case c = bar_case(Vec3(0.06, 0.01, 0.01), {6, 2, 1});
  c.fixes.push_back(fix("clamp", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), {true, true, true}));
  c.fixes.push_back(fix("roller", box(Vec3(0.059, -1, -1), Vec3(1, 1, 1)), {false, true, false}));
  const auto model = build_model(c);
  std::vector<bool> held(3 * model->x0.size(), false);
  for (const NodeConstraint& nc : model->constraints)
    for (const index_t node : nc.nodes)
      for (int d = 0; d < 3; ++d)
        if (nc.dofs[d]) held[3 * static_cast<size_t>(node) + d] = true;
  const real exact = dense_critical_step(*model, 210e9, 0.3, held);
  const AssembledStep a = estimate_assembled_step(*model, model->summary.initial_dt);
  EXPECT_NEAR(a.critical_dt / exact, 1, 1e-5) << a.critical_dt << " s against " << exact << " s";
}

// The steel bar of cases/examples at dt_safety = 1: the smallest altitude over the wave speed
// overstates this mesh's critical step by 7 %, and the run blows up within a hundred steps.
// Mass-scaled to 1 us (every element lifted to the same step), the check cuts each step to
// the critical one and the run completes; without the check it blows up the same way.
TEST(AssembledStep, MassScaledRunKeepsWithinTheCriticalStep) {
  Case c = bar_case(Vec3(0.1, 0.01, 0.01), {20, 2, 2});
  c.run.end_time = 2e-4;
  c.run.dt_safety = 1;
  c.fixes.push_back(fix("clamp", box(Vec3(-1, -1, -1), Vec3(1e-3, 1, 1)), {true, true, true}));
  c.initial_velocities.push_back(
      velocity("push", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), Vec3(1, 0, 0), {true, false, false}));
  c.run.mass_scaling_dt = 1e-6;
  RecordingObserver checked_run;
  const RunStatistics checked = run_model(*build_model(c), checked_run);
  ASSERT_TRUE(checked.completed) << checked.stop_reason;
  ASSERT_TRUE(checked.assembled_step.has_value());
  EXPECT_LT(checked.step_factor, 0.97);
  EXPECT_LE(checked.max_dt, checked.assembled_step->critical_dt * (1 + 1e-9));
  EXPECT_LT(checked_run.series("energy_error").back(), 1e-2); // unstable: over 0.5

  c.run.assembled_step = false;
  RecordingObserver unchecked_run;
  const RunStatistics unchecked = run_model(*build_model(c), unchecked_run);
  EXPECT_FALSE(unchecked.completed);
  EXPECT_FALSE(unchecked.assembled_step.has_value());
}

} // namespace
} // namespace blunt
