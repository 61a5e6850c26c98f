// Viscoelastic<Base> (Prony series over a hyperelastic base): stress relaxation under a held
// stretch, the exact ramp response of the recursive update, the viscous energy balance, and an
// arm that yields.
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/viscoelastic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <gtest/gtest.h>

namespace blunt {
namespace {

const MooneyRivlinLaw::Params liver{
    .density = 1040, .nu = 0.49, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492};
const std::array<PronyTerm, 2> terms{PronyTerm{3000, 100}, PronyTerm{1200, 1000}};

Mat3 simple_shear_F(real g) {
  Mat3 F = Mat3::Identity();
  F(0, 1) = g;
  return F;
}

// Viscous Cauchy shear stress per unit modulus and per unit history factor in simple shear
// (F S F^T with S = 2 dev E, J = 1): sigma_12 = 2 (g/2 + g^3/3).
real unit_viscous_shear(real g) {
  return 2 * (g / 2 + g * g * g / 3);
}

TEST(MaterialsViscoelastic, RelaxationUnderHeldShearFollowsExponentials) {
  const Viscoelastic<MooneyRivlinLaw> law(liver, terms);
  const MooneyRivlinLaw base(liver);
  const real g = 0.3, dt0 = 1e-9, dt = 2e-5;
  const Mat3 F = simple_shear_F(g);
  Viscoelastic<MooneyRivlinLaw>::State s{};
  // sudden shear (one very short step), then hold
  LawOutput out = test::step(law, s, F, Mat3::Identity(), dt0);
  const real base_shear = test::evaluate(base, F).cauchy(0, 1);
  real t = 0;
  real dissipated = 0;
  for (int k = 1; k <= 1000; ++k) {
    out = test::step(law, s, F, F, dt);
    dissipated += out.dissipation_increment;
    t += dt;
    if (k % 50 != 0) continue;
    real expected = 0;
    for (const PronyTerm& p : terms) {
      const real x = p.beta * dt0;
      expected += p.G * (1 - std::exp(-x)) / x * std::exp(-p.beta * t) * unit_viscous_shear(g);
    }
    const real viscous = out.cauchy(0, 1) - base_shear;
    EXPECT_NEAR(viscous, expected, 0.01 * std::abs(expected) + 1e-9 * base_shear) << "t " << t;
  }
  // after 0.02 s = 2 / beta_1 the slow term has decayed to exp(-2)
  EXPECT_NEAR(out.cauchy(0, 1) - base_shear, 3000 * std::exp(-2.0) * unit_viscous_shear(g),
              0.01 * 3000 * unit_viscous_shear(g));
  // energy balance of the hold: no work in, the springs' energy sum G |h|^2 is dissipated
  // (h_0 = dev E at the step, |dev E|^2 = g^2/2 + g^4/4 - (g^2/2)^2/3)
  const real devE2 = g * g / 2 + std::pow(g, 4) / 4 - std::pow(g * g / 2, 2) / 3;
  real lost = 0;
  for (const PronyTerm& p : terms) {
    const real x = p.beta * dt0, g0 = (1 - std::exp(-x)) / x; // h_0 = g0 dev E
    lost += p.G * g0 * g0 * devE2 * (1 - std::exp(-2 * p.beta * t));
  }
  EXPECT_NEAR(dissipated, lost, 1e-6 * lost);
}

TEST(MaterialsViscoelastic, LongTermStressIsTheBaseStress) {
  const Viscoelastic<MooneyRivlinLaw> law(liver, terms);
  const Mat3 F = Vec3(1.2, 0.92, 0.9).asDiagonal();
  Viscoelastic<MooneyRivlinLaw>::State s{};
  LawOutput out = test::step(law, s, F, Mat3::Identity(), 1e-6);
  for (int k = 0; k < 200; ++k)
    out = test::step(law, s, F, F, 1e-3); // 0.2 s = 20 / beta_1
  const Mat3 base = test::evaluate(MooneyRivlinLaw(liver), F).cauchy;
  EXPECT_LT(test::max_abs(out.cauchy - base), 1e-6 * test::max_abs(base));
}

// A ramp with constant dE/dt: h(t) = dev(dE/dt) (1 - exp(-beta t)) / beta exactly, for any
// step size (the recursive update is exact for a rate constant over each step).
// F(t) = sqrt(I + 2 E(t)) (symmetric), E(t) = t Edot.
TEST(MaterialsViscoelastic, RampResponseIsExactForAnyStep) {
  Mat3 Edot;
  Edot << 4, 1, 0, 1, -2, 0.5, 0, 0.5, 1; // 1/s
  const std::array<PronyTerm, 1> one{PronyTerm{2000, 300}};
  const Viscoelastic<MooneyRivlinLaw> law(liver, one);
  const auto F_at = [&](real t) {
    const Eigen::SelfAdjointEigenSolver<Mat3> es(Mat3::Identity() + 2 * t * Edot);
    return Mat3(es.operatorSqrt());
  };
  const real T = 0.01;
  for (int n : {1, 7, 100, 4000}) { // beta dt from 3 down to 7.5e-4 (series branch)
    Viscoelastic<MooneyRivlinLaw>::State s{};
    LawOutput out;
    for (int k = 1; k <= n; ++k)
      out = test::step(law, s, F_at(T * k / n), F_at(T * (k - 1) / n), T / n);
    const Mat3 F = F_at(T);
    Mat3 devEdot = Edot;
    devEdot.diagonal().array() -= Edot.trace() / 3;
    const Mat3 S = 2 * 2000 * devEdot * (1 - std::exp(-300 * T)) / 300;
    const Mat3 expected =
        test::evaluate(MooneyRivlinLaw(liver), F).cauchy + F * S * F.transpose() / F.determinant();
    EXPECT_LT(test::max_abs(out.cauchy - expected), 1e-9 * test::max_abs(expected))
        << n << " steps";
  }
}

TEST(MaterialsViscoelastic, SlowTermsOfTheSeedDoNotRelaxInAnImpact) {
  // Seed 000: beta = 0.28e-3 and 3e-3 1/s; over 15 ms they keep more than 99.99 % of their stress.
  const std::array<PronyTerm, 2> slow{PronyTerm{631, 0.28e-3}, PronyTerm{711, 3e-3}};
  const Viscoelastic<MooneyRivlinLaw> law(liver, slow);
  const Mat3 F = simple_shear_F(0.2);
  Viscoelastic<MooneyRivlinLaw>::State s{};
  const real first = test::step(law, s, F, Mat3::Identity(), 1e-7).cauchy(0, 1);
  LawOutput out;
  for (int k = 0; k < 150; ++k)
    out = test::step(law, s, F, F, 1e-4);
  EXPECT_NEAR(out.cauchy(0, 1), first, 1e-4 * (631 + 711) * unit_viscous_shear(0.2));
}

// An arm that yields (viscoelastic.hpp: spring 2 G in series with a perfectly plastic slider,
// beta = 0): in simple shear it follows the elastic arm up to its yield stress, then its von
// Mises stress stays on the yield stress; the work done on it is its stored plus its dissipated
// energy; unloaded, it springs back with its elastic modulus, from the yield stress down.
TEST(MaterialsViscoelastic, AYieldingArmLevelsOffAtItsYieldStressAndDissipatesItsSlidersWork) {
  const real G = 50e3, yield = 10e3;
  const std::array<PronyTerm, 1> arm{PronyTerm{G, 0, yield}};
  const Viscoelastic<MooneyRivlinLaw> law(liver, arm);
  const MooneyRivlinLaw base(liver);
  Viscoelastic<MooneyRivlinLaw>::State s{};
  const auto arm_q = [&] { // von Mises value of the arm's stress 2 G h
    return std::sqrt(1.5) * 2 * G * std::sqrt(ddot(s.h[0], s.h[0]));
  };
  // Yield at sqrt(3) G g = yield to first order (dev E ~ the shear g / 2): g = 0.115.
  const int n = 3000;
  const real g_end = 0.3, dg = g_end / n;
  real work = 0, dissipated = 0, shear_prev = 0, g_first_yield = -1;
  for (int k = 1; k <= n; ++k) {
    const real g = k * dg;
    const LawOutput out = test::step(law, s, simple_shear_F(g), simple_shear_F(g - dg), 1e-6);
    const real shear = out.cauchy(0, 1) - test::evaluate(base, simple_shear_F(g)).cauchy(0, 1);
    work += 0.5 * (shear + shear_prev) * dg; // sigma : d = sigma_12 dg/dt for J = 1
    shear_prev = shear;
    dissipated += out.dissipation_increment;
    if (g_first_yield < 0 && arm_q() > yield * (1 - 1e-12)) g_first_yield = g;
    if (g < 0.1) { // elastic: the arm's stress is that of its spring, h = dev E
      EXPECT_NEAR(shear, G * unit_viscous_shear(g), 1e-9 * G * unit_viscous_shear(g)) << g;
      EXPECT_EQ(out.dissipation_increment, 0) << g;
    }
    if (g > 0.12) {
      EXPECT_NEAR(arm_q(), yield, 1e-12 * yield) << g;
    }
  }
  EXPECT_NEAR(g_first_yield, yield / (std::sqrt(3.0) * G), 0.01);
  // Far below what the elastic arm would carry (G unit_viscous_shear(0.3) = 16.8 kPa).
  EXPECT_LT(shear_prev, 0.8 * G * unit_viscous_shear(g_end));
  const real stored = G * ddot(s.h[0], s.h[0]);
  EXPECT_GT(dissipated, stored);
  EXPECT_NEAR(work, stored + dissipated, 1e-3 * work);
  // Unloading by 1 % of the shear: elastic, the arm's stress drops below the yield stress by its
  // spring's modulus, and nothing more is dissipated.
  const LawOutput back =
      test::step(law, s, simple_shear_F(0.99 * g_end), simple_shear_F(g_end), 1e-6);
  EXPECT_LT(arm_q(), yield * 0.99);
  EXPECT_LT(back.dissipation_increment, 1e-12 * yield);
}

} // namespace
} // namespace blunt
