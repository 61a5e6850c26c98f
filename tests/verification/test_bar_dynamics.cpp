// Wave propagation and energy conservation in bars.
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

namespace blunt {
namespace {

using namespace blunt::testing;

// Time at which a series first crosses `level`, interpolated linearly between rows.
real crossing_time(const std::vector<real>& t, const std::vector<real>& y, real level) {
  for (size_t i = 1; i < y.size(); ++i)
    if ((y[i - 1] - level) * (y[i] - level) <= 0 && y[i] != y[i - 1])
      return t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]);
  return std::nan("");
}

// A laterally confined steel bar struck at one end: the front (half the imposed velocity)
// travels at the dilatational speed c = sqrt((lambda + 2 mu) / rho).
TEST(BarWave, FrontTravelsAtDilatationalSpeed) {
  const real E = 210e9, nu = 0.3, rho = 7850;
  Case c;
  c.run.end_time = 30e-6;
  c.materials.push_back(material("steel", "elastic", rho, {{"E", E}, {"nu", nu}}));
  c.parts.push_back(block_part("bar", "steel", Vec3::Zero(), Vec3(0.2, 0.002, 0.002), {100, 1, 1}));
  const Vec3 lo(-1, -1, -1), hi(1, 1, 1);
  c.fixes.push_back(fix("lateral", box(lo, hi), {false, true, true}));
  c.prescribed_velocities.push_back(velocity("striker", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)),
                                             Vec3(1, 0, 0), {true, false, false}));
  c.histories = {node_history("a", Vec3(0.05, 0, 0)), node_history("b", Vec3(0.15, 0, 0))};
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;

  const auto t = rec.series("time");
  const real ta = crossing_time(t, rec.series("a.vx"), 0.5);
  const real tb = crossing_time(t, rec.series("b.vx"), 0.5);
  ASSERT_TRUE(std::isfinite(ta) && std::isfinite(tb));
  const real c_measured = 0.1 / (tb - ta);
  const real c_theory = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
  EXPECT_NEAR(c_measured / c_theory, 1.0, 0.02) << "measured " << c_measured << " m/s";
  std::cout << "dilatational wave speed: measured " << c_measured << " m/s, theory " << c_theory
            << " m/s\n";
}

// Free axial vibration of a clamped bar without bulk viscosity: kinetic + internal energy stays
// constant to 0.5 % over 2000 steps while energy swaps between the two.
TEST(BarVibration, TotalEnergyDriftBelowHalfPercentOver2000Steps) {
  Case c;
  c.materials.push_back(material("rubber", "elastic", 1000, {{"E", 1e6}, {"nu", 0.3}}));
  c.parts.push_back(block_part("bar", "rubber", Vec3::Zero(), Vec3(0.1, 0.01, 0.01), {20, 2, 2}));
  c.fixes.push_back(fix("clamp", box(Vec3(-1, -1, -1), Vec3(1e-9, 1, 1)), {true, true, true}));
  VelocityCase v0 =
      velocity("push", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), Vec3(0.5, 0, 0), {true, false, false});
  c.initial_velocities.push_back(v0);
  c.run.bulk_viscosity_linear = 0;
  c.run.bulk_viscosity_quadratic = 0;
  const auto model = build_model(c);
  c.run.end_time = 2000 * model->summary.initial_dt;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;
  EXPECT_GE(st.steps, 1990);

  const auto ke = rec.series("kinetic_energy"), ie = rec.series("internal_energy");
  const auto err = rec.series("energy_error");
  const real e0 = ke.front() + ie.front();
  real ke_min = ke.front(), worst = 0;
  for (size_t i = 0; i < ke.size(); ++i) {
    worst = std::max(worst, std::abs(ke[i] + ie[i] - e0) / e0);
    ke_min = std::min(ke_min, ke[i]);
    EXPECT_LT(std::abs(err[i]), 0.005);
  }
  EXPECT_LT(worst, 0.005);
  std::cout << "free vibration over " << st.steps << " steps: worst |KE + IE - E0| / E0 = " << worst
            << ", lowest KE / KE0 = " << ke_min / ke.front() << "\n";
  EXPECT_LT(ke_min, 0.2 * ke.front()) << "the bar should have swapped kinetic for strain energy";
}

} // namespace
} // namespace blunt
