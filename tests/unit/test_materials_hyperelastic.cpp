// Single-element drivers for the hyperelastic laws (FEBio FEMaterialTest style): uniaxial stress
// (lateral stretch solved so that the lateral stress vanishes), equibiaxial stress and simple
// shear, against closed forms derived by hand; reference wave speeds; the pressure taken from
// J_vol and the deviator from F.
#include "model/materials/elastic.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/viscoelastic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <algorithm>
#include <array>
#include <gtest/gtest.h>

namespace blunt {
namespace {

using test::PolynomialEnergy;
using test::principal_cauchy;

constexpr real rel_tol = 1e-6;

// Liver (seed 001), kidney cortex (seed 000, MPa -> Pa) and a set with every term distinct.
const MooneyRivlinLaw::Params liver{
    .density = 1040, .nu = 0.49, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492, .C11 = 0};
const MooneyRivlinLaw::Params kidney{.density = 1000,
                                     .nu = 0.49999,
                                     .C10 = 28240,
                                     .C01 = 28860,
                                     .C20 = 231,
                                     .C02 = 231,
                                     .C11 = 2131};
const MooneyRivlinLaw::Params mixed{
    .density = 1100, .nu = 0.45, .C10 = 5000, .C01 = 1500, .C20 = 2000, .C02 = 700, .C11 = -300};

PolynomialEnergy energy_of(const MooneyRivlinLaw::Params& p) {
  const real G0 = 2 * (p.C10 + p.C01);
  return {p.C10, p.C01, p.C20, p.C02, p.C11, 2 * G0 * (1 + p.nu) / (3 * (1 - 2 * p.nu))};
}

PolynomialEnergy energy_of(const ElasticLaw::Params& p) {
  const real mu = p.E / (2 * (1 + p.nu));
  return {.C10 = mu / 2, .K = p.E / (3 * (1 - 2 * p.nu))};
}

// Uniaxial stress: F = diag(l, m, m) with sigma_22(l, m, m) = 0 from the hand formula.
Mat3 uniaxial_F(const PolynomialEnergy& w, real l) {
  const real m0 = 1 / std::sqrt(l); // incompressible value; m = 1 when nu = 0
  const real m = test::bisect([&](real m) { return principal_cauchy(w, l, m, m)[1]; },
                              0.5 * std::min(m0, 1.0), 2 * std::max(m0, 1.0));
  return Vec3(l, m, m).asDiagonal();
}

// Equibiaxial stress: F = diag(l, l, m) with sigma_33 = 0.
Mat3 equibiaxial_F(const PolynomialEnergy& w, real l) {
  const real m0 = 1 / (l * l);
  const real m = test::bisect([&](real m) { return principal_cauchy(w, l, l, m)[2]; },
                              0.5 * std::min(m0, 1.0), 2 * std::max(m0, 1.0));
  return Vec3(l, l, m).asDiagonal();
}

// Simple shear F = I + g e1 (x) e2 (J = 1, Ibar1 = Ibar2 = 3 + g^2):
//   sigma_12 = 2 g (W1 + W2)
//   sigma_ii = 2 (A_ii - tr A / 3), A = W1 b + W2 (I1 b - b^2) with
//   A_11 = W1 (1 + g^2) + W2 (2 + g^2), A_22 = W1 + 2 W2, A_33 = W1 + W2 (2 + g^2)
Mat3 simple_shear_cauchy(const PolynomialEnergy& w, real g) {
  const real d = g * g; // Ibar1 - 3 = Ibar2 - 3
  const real W1 = w.C10 + 2 * w.C20 * d + w.C11 * d;
  const real W2 = w.C01 + 2 * w.C02 * d + w.C11 * d;
  const Vec3 A(W1 * (1 + d) + W2 * (2 + d), W1 + 2 * W2, W1 + W2 * (2 + d));
  const real mean = A.sum() / 3;
  Mat3 s = Mat3::Zero();
  for (int i = 0; i < 3; ++i)
    s(i, i) = 2 * (A[i] - mean);
  s(0, 1) = s(1, 0) = 2 * g * (W1 + W2);
  return s;
}

Mat3 simple_shear_F(real g) {
  Mat3 F = Mat3::Identity();
  F(0, 1) = g;
  return F;
}

void expect_principal(const Mat3& sigma, const Vec3& expected, real scale) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(sigma(i, i), expected[i], rel_tol * scale) << "component " << i;
  EXPECT_NEAR(sigma(0, 1), 0, rel_tol * scale);
  EXPECT_NEAR(sigma(1, 2), 0, rel_tol * scale);
  EXPECT_NEAR(sigma(0, 2), 0, rel_tol * scale);
}

template <class Law> void check_uniaxial_and_biaxial(const Law& law, const PolynomialEnergy& w) {
  for (real l : {0.7, 0.9, 1.05, 1.3, 1.8}) {
    SCOPED_TRACE(testing::Message() << "stretch " << l);
    const Mat3 F = uniaxial_F(w, l);
    const Vec3 expected = principal_cauchy(w, F(0, 0), F(1, 1), F(2, 2));
    const Mat3 sigma = test::evaluate(law, F).cauchy;
    expect_principal(sigma, expected, std::abs(expected[0]));
    EXPECT_NEAR(sigma(1, 1), 0, rel_tol * std::abs(expected[0])); // uniaxial stress

    const Mat3 Fb = equibiaxial_F(w, l);
    const Vec3 eb = principal_cauchy(w, Fb(0, 0), Fb(1, 1), Fb(2, 2));
    const Mat3 sb = test::evaluate(law, Fb).cauchy;
    expect_principal(sb, eb, std::abs(eb[0]));
    EXPECT_NEAR(sb(0, 0), sb(1, 1), rel_tol * std::abs(eb[0]));
    EXPECT_NEAR(sb(2, 2), 0, rel_tol * std::abs(eb[0]));
  }
}

template <class Law> void check_simple_shear(const Law& law, const PolynomialEnergy& w) {
  for (real g : {0.01, 0.2, 0.6, 1.5}) {
    SCOPED_TRACE(testing::Message() << "shear " << g);
    const Mat3 expected = simple_shear_cauchy(w, g);
    const Mat3 sigma = test::evaluate(law, simple_shear_F(g)).cauchy;
    EXPECT_LT(test::max_abs(sigma - expected), rel_tol * test::max_abs(expected));
  }
}

TEST(MaterialsHyperelastic, ElasticUniaxialBiaxialShear) {
  for (const ElasticLaw::Params p : {ElasticLaw::Params{.density = 900, .E = 0.5e6, .nu = 0.43},
                                     ElasticLaw::Params{.density = 1000, .E = 13e6, .nu = 0.0},
                                     ElasticLaw::Params{.density = 1100, .E = 3e6, .nu = 0.4999}}) {
    SCOPED_TRACE(testing::Message() << "nu " << p.nu);
    const ElasticLaw law(p);
    check_uniaxial_and_biaxial(law, energy_of(p));
    check_simple_shear(law, energy_of(p));
  }
}

TEST(MaterialsHyperelastic, ElasticSmallStrainIsHookean) {
  // At small strain the law is MAT_001: uniaxial stress E eps with lateral strain -nu eps.
  const ElasticLaw::Params p{.density = 900, .E = 0.5e6, .nu = 0.43};
  const ElasticLaw law(p);
  const real eps = 1e-6;
  const Mat3 F = uniaxial_F(energy_of(p), 1 + eps);
  const Mat3 sigma = test::evaluate(law, F).cauchy;
  EXPECT_NEAR(sigma(0, 0), p.E * eps, 1e-5 * p.E * eps);
  EXPECT_NEAR(F(1, 1) - 1, -p.nu * eps, 1e-5 * eps);
}

TEST(MaterialsHyperelastic, MooneyRivlinUniaxialBiaxialShear) {
  for (const auto& p : {liver, kidney, mixed}) {
    SCOPED_TRACE(testing::Message() << "C10 " << p.C10);
    const MooneyRivlinLaw law(p);
    check_uniaxial_and_biaxial(law, energy_of(p));
    check_simple_shear(law, energy_of(p));
  }
}

TEST(MaterialsHyperelastic, MooneyRivlinIncompressibleShearModulus) {
  // Small-strain simple shear: sigma_12 = 2 (C10 + C01) gamma.
  const MooneyRivlinLaw law(liver);
  const real g = 1e-5;
  EXPECT_NEAR(test::evaluate(law, simple_shear_F(g)).cauchy(0, 1), 2 * (6206.0 + 6206.0) * g,
              1e-6 * 24824 * g);
}

// A Prony term with beta = 0 is a permanent spring: h = dev E exactly, so
// sigma = sigma_base + F (2 G dev E) F^T / J. In simple shear (E_12 = g/2, E_22 = g^2/2):
//   F S F^T = 2 G [[5 g^2/6 + g^4/3, g/2 + g^3/3, 0], [., g^2/3, 0], [0, 0, -g^2/6]].
TEST(MaterialsHyperelastic, ViscoelasticPermanentSpringSimpleShear) {
  const real G = 4000;
  const std::array<PronyTerm, 2> terms{PronyTerm{0.75 * G, 0}, PronyTerm{0.25 * G, 0}};
  const Viscoelastic<MooneyRivlinLaw> law(mixed, terms);
  for (real g : {0.05, 0.5, 1.2}) {
    SCOPED_TRACE(testing::Message() << "shear " << g);
    Mat3 v;
    v << 5 * g * g / 6 + std::pow(g, 4) / 3, g / 2 + std::pow(g, 3) / 3, 0,
        g / 2 + std::pow(g, 3) / 3, g * g / 3, 0, 0, 0, -g * g / 6;
    const Mat3 expected = simple_shear_cauchy(energy_of(mixed), g) + 2 * G * v;
    // reach the state in several steps: with beta = 0 the history is exact for any path
    Viscoelastic<MooneyRivlinLaw>::State s{};
    Mat3 F_prev = Mat3::Identity();
    LawOutput out;
    for (int k = 1; k <= 7; ++k) {
      const Mat3 F = simple_shear_F(g * k / 7.0);
      out = test::step(law, s, F, F_prev, 1e-4);
      F_prev = F;
    }
    EXPECT_LT(test::max_abs(out.cauchy - expected), rel_tol * test::max_abs(expected));
  }
}

// Uniaxial with a permanent spring: principal viscous stress lambda_i^2 2 G devE_i / J with
// devE = (l^2 - m^2)/6 diag(2, -1, -1); the lateral stretch solves sigma_22 = 0 including it.
TEST(MaterialsHyperelastic, ViscoelasticPermanentSpringUniaxial) {
  const ElasticLaw::Params base{.density = 1000, .E = 30e3, .nu = 0.45};
  const real G = 2500;
  const std::array<PronyTerm, 1> terms{PronyTerm{G, 0}};
  const Viscoelastic<ElasticLaw> law(base, terms);
  const PolynomialEnergy w = energy_of(base);
  const auto total = [&](real l, real m) {
    const Vec3 s = principal_cauchy(w, l, m, m);
    const real d = (l * l - m * m) / 6, J = l * m * m;
    return Vec3(s[0] + l * l * 2 * G * 2 * d / J, s[1] - m * m * 2 * G * d / J,
                s[2] - m * m * 2 * G * d / J);
  };
  for (real l : {0.8, 1.2, 1.6}) {
    const real m0 = 1 / std::sqrt(l);
    const real m = test::bisect([&](real m) { return total(l, m)[1]; }, 0.5 * std::min(m0, 1.0),
                                2 * std::max(m0, 1.0));
    const Vec3 expected = total(l, m);
    Viscoelastic<ElasticLaw>::State s{};
    const Mat3 F = Vec3(l, m, m).asDiagonal();
    const LawOutput out = test::step(law, s, F, Mat3::Identity(), 1e-3);
    expect_principal(out.cauchy, expected, std::abs(expected[0]));
  }
}

TEST(MaterialsHyperelastic, ReferenceWaveSpeeds) {
  // c0 = sqrt((K + 4/3 G) / rho), with the moduli computed by hand from the inputs.
  const ElasticLaw soft({.density = 900, .E = 0.5e6, .nu = 0.43});
  const real G = 0.5e6 / 2.86, K = 0.5e6 / (3 * 0.14);
  EXPECT_NEAR(soft.reference_wave_speed(), std::sqrt((K + 4 * G / 3) / 900), 1e-9);
  const MooneyRivlinLaw lv(liver);
  const real G0 = 4 * 6206.0, K0 = 2 * G0 * 1.49 / (3 * 0.02);
  EXPECT_NEAR(lv.reference_wave_speed(), std::sqrt((K0 + 4 * G0 / 3) / 1040), 1e-9);
  const std::array<PronyTerm, 2> terms{PronyTerm{1000, 10}, PronyTerm{500, 100}};
  const Viscoelastic<MooneyRivlinLaw> v(liver, terms);
  EXPECT_NEAR(v.reference_wave_speed(), std::sqrt((K0 + 4 * (G0 + 1500) / 3) / 1040), 1e-9);

  // At the reference state the update reports the reference speed; deformed, never less.
  for (const Mat3& F : {Mat3(Mat3::Identity()), simple_shear_F(0.8),
                        uniaxial_F(energy_of(liver), 1.5), uniaxial_F(energy_of(liver), 0.6)}) {
    const bool ref = F.isIdentity();
    const LawOutput e = test::evaluate(soft, F), m = test::evaluate(lv, F);
    if (ref) {
      EXPECT_DOUBLE_EQ(e.wave_speed, soft.reference_wave_speed());
      EXPECT_DOUBLE_EQ(m.wave_speed, lv.reference_wave_speed());
    }
    EXPECT_GE(e.wave_speed, soft.reference_wave_speed());
    EXPECT_GE(m.wave_speed, lv.reference_wave_speed());
    Viscoelastic<MooneyRivlinLaw>::State s{};
    EXPECT_GE(test::step(v, s, F, Mat3::Identity(), 1e-4).wave_speed, v.reference_wave_speed());
  }
}

// The pressure comes from J_vol and the deviator from F: changing J_vol shifts the stress by
// [p(J_vol) - p(det F)] I and nothing else, and p(J) is K (J - 1) for both laws.
TEST(MaterialsHyperelastic, PressureFromJvolDeviatorFromF) {
  Mat3 F;
  F << 1.1, 0.2, -0.05, 0.03, 0.95, 0.1, 0.0, -0.08, 1.02;
  const ElasticLaw e({.density = 900, .E = 0.5e6, .nu = 0.45});
  const MooneyRivlinLaw m(liver);
  const real K_e = 0.5e6 / (3 * 0.1), K_m = 2 * 4 * 6206.0 * 1.49 / (3 * 0.02);
  for (real Jv : {0.97, 1.0, 1.04}) {
    EXPECT_NEAR(e.pressure(Jv), K_e * (Jv - 1), 1e-9 * K_e);
    EXPECT_NEAR(m.pressure(Jv), K_m * (Jv - 1), 1e-9 * K_m);
    const Mat3 de = test::evaluate(e, F, Jv).cauchy - test::evaluate(e, F).cauchy;
    const Mat3 dm = test::evaluate(m, F, Jv).cauchy - test::evaluate(m, F).cauchy;
    const real J = F.determinant();
    EXPECT_LT(test::max_abs(de - K_e * (Jv - J) * Mat3::Identity()), 1e-9 * K_e);
    EXPECT_LT(test::max_abs(dm - K_m * (Jv - J) * Mat3::Identity()), 1e-9 * K_m);
  }
}

TEST(MaterialsHyperelastic, RejectsBadParameters) {
  EXPECT_THROW(ElasticLaw({.density = 900, .E = 1e6, .nu = 0.5}), std::invalid_argument);
  EXPECT_THROW(ElasticLaw({.density = 0, .E = 1e6, .nu = 0.3}), std::invalid_argument);
  EXPECT_THROW(MooneyRivlinLaw({.density = 1000, .nu = 0.49, .C10 = -10, .C01 = 5}),
               std::invalid_argument);
  const std::array<PronyTerm, 1> bad{PronyTerm{-1, 1}};
  EXPECT_THROW((Viscoelastic<ElasticLaw>({.density = 900, .E = 1e6, .nu = 0.3}, bad)),
               std::invalid_argument);
}

} // namespace
} // namespace blunt
