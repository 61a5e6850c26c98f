// Damage<Base> (continuum damage softening, Simo 1987): the uniaxial loading-unloading-reloading
// curve against its closed form, no damage below the onset, the dissipation against the closed
// integral of Psi0 dd, and the work identity with a viscoelastic base.
#include "model/materials/damage.hpp"
#include "model/materials/elastic.hpp"
#include "model/materials/law_registry.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/viscoelastic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <array>
#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

const DamageTerm softening{.onset_strain = 0.1, .max_damage = 0.6, .saturation_strain = 0.15};

// Isochoric uniaxial stretch (J = 1).
Mat3 uniaxial(real l) {
  return Vec3(l, 1 / std::sqrt(l), 1 / std::sqrt(l)).asDiagonal();
}

// xi = sqrt((Ibar1 - 3) / 3) with Ibar1 = l^2 + 2 / l (J = 1), written out by hand.
real xi_of(real l) {
  return std::sqrt((l * l + 2 / l - 3) / 3);
}

// d of Simo 1987 eq. 2.9 with an onset, written out again (not damage_of).
real d_of(real alpha) {
  const DamageTerm& t = softening;
  return alpha <= t.onset_strain
             ? 0
             : t.max_damage * (1 - std::exp(-(alpha - t.onset_strain) / t.saturation_strain));
}

// Closed form of int Psi0 dd along virgin loading of a neo-Hookean solid, Psi0 = 3/2 mu xi^2:
//   int_{xi0}^{a} 3/2 mu xi^2 (d_inf / xi_s) exp(-(xi - xi0) / xi_s) dxi
//   = 3/2 mu d_inf [h(xi0) - h(a)],  h(x) = exp(-(x - xi0) / xi_s) (x^2 + 2 xi_s x + 2 xi_s^2).
real dissipation_closed_form(real mu, real alpha) {
  const DamageTerm& t = softening;
  const auto h = [&](real x) {
    const real s = t.saturation_strain;
    return std::exp(-(x - t.onset_strain) / s) * (x * x + 2 * s * x + 2 * s * s);
  };
  return alpha <= t.onset_strain ? 0 : 1.5 * mu * t.max_damage * (h(t.onset_strain) - h(alpha));
}

TEST(Damage, UniaxialLoadUnloadReloadFollowsTheClosedForm) {
  const real E = 30e3, nu = 0.45, mu = E / (2 * (1 + nu));
  const ElasticLaw base({.density = 1000, .E = E, .nu = nu});
  const Damage<ElasticLaw> law(base, softening);
  Damage<ElasticLaw>::State s{};
  // load to 1.5, unload to 1.05, reload to 1.7 (J = 1: the pressure is zero)
  std::vector<real> path;
  for (int k = 0; k <= 500; ++k)
    path.push_back(1 + 0.5 * k / 500.0);
  for (int k = 1; k <= 450; ++k)
    path.push_back(1.5 - 0.45 * k / 450.0);
  for (int k = 1; k <= 650; ++k)
    path.push_back(1.05 + 0.65 * k / 650.0);
  real alpha = 0;
  int checked_unloading = 0;
  for (const real l : path) {
    const LawOutput out = test::step(law, s, uniaxial(l), Mat3::Identity(), 1e-6);
    alpha = std::max(alpha, xi_of(l));
    // sigma_11 - sigma_22 of the neo-Hookean solid: mu (l^2 - 1/l), scaled by 1 - d(alpha)
    const real expected = (1 - d_of(alpha)) * mu * (l * l - 1 / l);
    const real got = out.cauchy(0, 0) - out.cauchy(1, 1);
    ASSERT_NEAR(got, expected, 1e-9 * mu) << "stretch " << l << " alpha " << alpha;
    if (xi_of(l) < alpha - 1e-3) ++checked_unloading;
  }
  EXPECT_GT(checked_unloading, 500); // the unloading and the early reloading were checked
  EXPECT_NEAR(s.d, d_of(xi_of(1.7)), 1e-12);
  // On unloading the stress is below the virgin curve at the same stretch by the factor 1 - d:
  // at 1.3 after reaching 1.5, 1 - d(xi(1.5)) of the undamaged neo-Hookean stress.
  Damage<ElasticLaw>::State fresh{};
  (void)test::step(law, fresh, uniaxial(1.5), Mat3::Identity(), 1e-6);
  const LawOutput back = test::step(law, fresh, uniaxial(1.3), uniaxial(1.5), 1e-6);
  const LawOutput virgin = test::evaluate(base, uniaxial(1.3));
  EXPECT_NEAR(back.cauchy(0, 0) - back.cauchy(1, 1),
              (1 - d_of(xi_of(1.5))) * (virgin.cauchy(0, 0) - virgin.cauchy(1, 1)), 1e-9 * mu);
}

TEST(Damage, NothingChangesBelowTheOnset) {
  const MooneyRivlinLaw::Params liver{
      .density = 1040, .nu = 0.49, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492};
  const MooneyRivlinLaw base(liver);
  const Damage<MooneyRivlinLaw> law(base, softening);
  Damage<MooneyRivlinLaw>::State s{};
  // A compressible stretch and shear that keep xi below 0.1 (checked), J_vol apart from det F.
  for (int k = 1; k <= 100; ++k) {
    Mat3 F = uniaxial(1 + 0.08 * k / 100.0) * (1 + 0.01 * k / 100.0);
    F(0, 1) = 0.05 * k / 100.0;
    ASSERT_LT(equivalent_strain(F), softening.onset_strain);
    const real J_vol = 0.99 * F.determinant();
    const LawOutput out = test::step(law, s, F, Mat3::Identity(), 1e-6, J_vol);
    const LawOutput ref = test::evaluate(base, F, J_vol);
    EXPECT_EQ(out.cauchy, ref.cauchy);
    EXPECT_EQ(out.stored_energy, ref.stored_energy);
    EXPECT_EQ(out.dissipation_increment, 0);
  }
  EXPECT_EQ(s.d, 0);
}

TEST(Damage, DissipationEqualsTheIntegralOfPsi0OverDamage) {
  const real E = 30e3, nu = 0.3, mu = E / (2 * (1 + nu));
  const ElasticLaw base({.density = 1000, .E = E, .nu = nu});
  const Damage<ElasticLaw> law(base, softening);
  Damage<ElasticLaw>::State s{};
  real dissipated = 0;
  const int n = 20000;
  for (int k = 1; k <= n; ++k) {
    const LawOutput out = test::step(law, s, uniaxial(1 + 0.8 * k / n), Mat3::Identity(), 1e-6);
    dissipated += out.dissipation_increment;
    EXPECT_GE(out.dissipation_increment, 0);
  }
  const real expected = dissipation_closed_form(mu, xi_of(1.8));
  EXPECT_NEAR(dissipated, expected, 1e-6 * expected);
  // unloading dissipates nothing
  for (int k = 1; k <= 100; ++k) {
    const LawOutput out = test::step(law, s, uniaxial(1.8 - 0.7 * k / 100), Mat3::Identity(), 1e-6);
    EXPECT_EQ(out.dissipation_increment, 0);
  }
}

// First Piola stress P = J sigma F^-T.
Mat3 piola(const LawOutput& out, const Mat3& F) {
  return F.determinant() * out.cauchy * F.inverse().transpose();
}

TEST(Damage, WorkEqualsStoredPlusDissipatedWithAViscoelasticBase) {
  const MooneyRivlinLaw::Params liver{
      .density = 1040, .nu = 0.45, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492};
  const std::array<PronyTerm, 2> terms{PronyTerm{3000, 100}, PronyTerm{1200, 1000}};
  using Law = Damage<Viscoelastic<MooneyRivlinLaw>>;
  const Law law(Viscoelastic<MooneyRivlinLaw>(liver, terms), softening);
  Law::State s{};
  // Load and shear, unload, reload at 1 ms per cycle: damage grows, the arms dissipate. The path
  // starts at F = I (a jump at the first step would escape the trapezoid rule of the work), and
  // its volume changes (the pressure is not damaged).
  const auto F_at = [](real t) {
    const real a = std::sin(3.14159265358979 * t / 1e-3); // 0 -> 1 -> 0 -> -1 ...
    Mat3 F = Vec3(1 + 0.4 * std::abs(a) + 0.1 * t / 1e-3, 1 - 0.1 * t / 3e-3, 1 - 0.05 * t / 3e-3)
                 .asDiagonal();
    F(0, 2) = 0.3 * a;
    return F;
  };
  const int n = 40000;
  const real dt = 3e-3 / n;
  Mat3 F_prev = Mat3::Identity(), P_prev = Mat3::Zero();
  real work = 0, dissipated = 0, stored = 0;
  for (int k = 1; k <= n; ++k) {
    const Mat3 F = F_at(k * dt);
    const LawOutput out = test::step(law, s, F, F_prev, dt);
    const Mat3 P = piola(out, F);
    work += 0.5 * (P + P_prev).cwiseProduct(F - F_prev).sum();
    dissipated += out.dissipation_increment;
    stored = out.stored_energy;
    F_prev = F;
    P_prev = P;
  }
  ASSERT_GT(s.d, 0.3); // damage did grow
  EXPECT_GT(dissipated, 0.1 * work);
  EXPECT_NEAR(work, stored + dissipated, 1e-5 * work);
}

TEST(Damage, RegistryWrapsHyperelasticLawsAndRejectsOthers) {
  const ParamValues mr{{"nu", 0.49}, {"C10", 6206}, {"C01", 6206}};
  const std::array<PronyTerm, 1> prony{PronyTerm{3000, 100}};
  EXPECT_TRUE((std::holds_alternative<Damage<MooneyRivlinLaw>>(
      make_law("mooney_rivlin", 1040, mr, {}, softening))));
  EXPECT_TRUE((std::holds_alternative<Damage<Viscoelastic<MooneyRivlinLaw>>>(
      make_law("mooney_rivlin", 1040, mr, prony, softening))));
  // max_damage = 0 softens nothing: the plain law (and its batch kernel)
  EXPECT_TRUE((std::holds_alternative<MooneyRivlinLaw>(
      make_law("mooney_rivlin", 1040, mr, {},
               DamageTerm{.onset_strain = 0.1, .max_damage = 0, .saturation_strain = 0.1}))));
  EXPECT_THROW(
      (void)make_law("mooney_rivlin", 1040, mr, {},
                     DamageTerm{.onset_strain = 0.1, .max_damage = 1.0, .saturation_strain = 0.1}),
      ParamRangeError);
  const ParamValues steel{{"E", 200e9}, {"nu", 0.3}, {"sigma_y", 250e6}, {"E_t", 1e9}, {"beta", 1},
                          {"C", 0},     {"P", 1}};
  EXPECT_THROW((void)make_law("plastic_kinematic", 7800, steel, {}, softening),
               std::invalid_argument);
}

} // namespace
} // namespace blunt
