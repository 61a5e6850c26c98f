// Erosion: a bar of elastic-plastic material stretched homogeneously erodes in the step where
// the effective plastic strain reaches the failure strain, and its mass and energy are booked.
#include "tests/support/model_cases.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using namespace blunt::testing;

TEST(Erosion, ElementsErodeWhenPlasticStrainReachesFailureStrain) {
  // Isotropic hardening, no rate effect, so that the plastic strain has a closed form.
  const real E = 11.5e9, nu = 0.3, sigma_y = 88e6, E_t = 1.15e9, eps_f = 0.02, rho = 2000;
  const real G = E / (2 * (1 + nu));
  const real E_p = E * E_t / (E - E_t);
  Case c;
  MaterialCase m = material("rib", "plastic_kinematic", rho,
                            {{"E", E},
                             {"nu", nu},
                             {"sigma_y", sigma_y},
                             {"E_t", E_t},
                             {"beta", 1.0},
                             {"C", 0.0},
                             {"P", 1.0}});
  m.failure = FailureCriterion{FailureCriterion::Kind::plastic_strain, eps_f};
  c.materials.push_back(m);
  const real Lx = 0.01;
  c.parts.push_back(block_part("bar", "rib", Vec3::Zero(), Vec3(Lx, 0.002, 0.002), {5, 1, 1}));
  // Uniaxial strain along x at a constant stretch rate: every node moves with v = rate * X.
  // Drive it with a fixed end and every node slice prescribed (a homogeneous motion).
  const real rate = 50; // 1/s
  c.fixes.push_back(fix("lateral", box(Vec3(-1, -1, -1), Vec3(1, 1, 1)), {false, true, true}));
  for (int i = 0; i <= 5; ++i) {
    const real X = Lx * i / 5;
    c.prescribed_velocities.push_back(velocity("slice" + std::to_string(i),
                                               box(Vec3(X - 1e-9, -1, -1), Vec3(X + 1e-9, 1, 1)),
                                               Vec3(rate * X, 0, 0), {true, false, false}));
  }
  // Uniaxial strain: deviatoric equivalent strain is (2/3) ln(stretch); J2 return with linear
  // isotropic hardening gives epbar = (2 G eps - sigma_y) / (3 G + E_p) for eps = ln(stretch).
  const real eps_star = (sigma_y + eps_f * (3 * G + E_p)) / (2 * G);
  const real t_star = (std::exp(eps_star) - 1) / rate;
  c.run.end_time = 1.5 * t_star;
  RecordingObserver rec;
  const RunStatistics st = run_model(*build_model(c), rec);
  ASSERT_TRUE(st.completed) << st.stop_reason;

  const auto t = rec.series("time"), eroded_mass = rec.series("eroded_mass");
  const auto eroded_energy = rec.series("eroded_energy"), err = rec.series("energy_error");
  const real total_mass = rho * Lx * 0.002 * 0.002;
  real t_erode = -1;
  for (size_t i = 0; i < t.size(); ++i)
    if (eroded_mass[i] > 0 && t_erode < 0) {
      t_erode = t[i];
      EXPECT_NEAR(eroded_mass[i], total_mass, 1e-9 * total_mass); // homogeneous: all at once
      EXPECT_GT(eroded_energy[i], 0);
    }
  ASSERT_GT(t_erode, 0) << "no element eroded";
  // Eroded in the first step at or after t_star (one step is t_star / ~20000 here).
  EXPECT_GE(t_erode, t_star * (1 - 1e-3));
  EXPECT_LE(t_erode, t_star + 2 * st.max_dt);
  for (const real e : err)
    EXPECT_LT(std::abs(e), 0.01);
  // The last frame holds each element's own erosion time: the pass that found it failed.
  ASSERT_FALSE(rec.frames.empty());
  const Frame& last = rec.frames.back();
  ASSERT_TRUE(last.element_fields.contains("erosion_time"));
  for (const real when : last.element_fields.at("erosion_time")) {
    EXPECT_GE(when, t_star * (1 - 1e-3));
    EXPECT_LE(when, t_erode);
    EXPECT_GE(when, t_erode - 2 * st.max_dt);
  }
  // While alive, -1.
  for (const real when : rec.frames.front().element_fields.at("erosion_time"))
    EXPECT_EQ(when, -1);
}

} // namespace
} // namespace blunt
