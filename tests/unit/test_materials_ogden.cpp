// The Ogden law against closed forms derived by hand: the alpha = 2 one-term law is the decoupled
// neo-Hookean solid; uniaxial stress (lateral stretch solved so that the lateral stress vanishes)
// and simple shear for the seed-000 hepatic vein (alpha1 = 10.3043) and a three-term set; the
// pressure from J_vol; repeated and nearly repeated principal stretches; parameter checks.
// The common checks (stress = energy derivative, objectivity, wave-speed bound) are in
// test_materials_energy.cpp, test_materials_objectivity.cpp and test_materials_wave_speed.cpp.
#include "model/materials/elastic.hpp"
#include "model/materials/ogden.hpp"
#include "model/materials/viscoelastic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace blunt {
namespace {

struct Term {
  real mu, alpha;
};

// Hand-written energy description: terms and bulk modulus K = 2 G0 (1 + nu) / (3 (1 - 2 nu)).
struct OgdenEnergy {
  std::vector<Term> terms;
  real K = 0;
};

OgdenEnergy energy_of(const OgdenLaw::Params& p) {
  OgdenEnergy w;
  real G0 = 0;
  for (const Term t : {Term{p.mu1, p.alpha1}, Term{p.mu2, p.alpha2}, Term{p.mu3, p.alpha3}})
    if (t.mu != 0) {
      w.terms.push_back(t);
      G0 += 0.5 * t.mu * t.alpha;
    }
  w.K = 2 * G0 * (1 + p.nu) / (3 * (1 - 2 * p.nu));
  return w;
}

// Principal Cauchy stresses for principal stretches l1, l2, l3, from
// sigma_a = (lambda_a / J) dW/dlambda_a with lbar_b = J^(-1/3) lambda_b:
//   lambda_a d(lbar_b^alpha)/dlambda_a = alpha lbar_b^alpha (delta_ab - 1/3)
//   => lambda_a dW_dev/dlambda_a = sum_p mu_p (lbar_a^alpha_p - 1/3 sum_b lbar_b^alpha_p)
//   lambda_a d[K (J - 1 - ln J)]/dlambda_a = K (J - 1)  => K (1 - 1/J) after dividing by J.
Vec3 principal_cauchy(const OgdenEnergy& w, real l1, real l2, real l3) {
  const real J = l1 * l2 * l3, s = std::pow(J, -1.0 / 3.0);
  const Vec3 lbar(s * l1, s * l2, s * l3);
  Vec3 sigma = Vec3::Constant(w.K * (1 - 1 / J));
  for (const Term& t : w.terms) {
    const Vec3 L(std::pow(lbar[0], t.alpha), std::pow(lbar[1], t.alpha),
                 std::pow(lbar[2], t.alpha));
    for (int a = 0; a < 3; ++a)
      sigma[a] += t.mu * (L[a] - L.sum() / 3) / J;
  }
  return sigma;
}

real energy(const OgdenEnergy& w, real l1, real l2, real l3) {
  const real J = l1 * l2 * l3, s = std::pow(J, -1.0 / 3.0);
  real W = w.K * ((J - 1) - std::log1p(J - 1));
  for (const Term& t : w.terms)
    W += t.mu / t.alpha *
         (std::pow(s * l1, t.alpha) + std::pow(s * l2, t.alpha) + std::pow(s * l3, t.alpha) - 3);
  return W;
}

// Seed 000 hepatic vein (MPa -> Pa) and a three-term set with a negative exponent.
const OgdenLaw::Params vein{.density = 1100, .nu = 0.4999, .mu1 = 0.0196e6, .alpha1 = 10.3043};
const OgdenLaw::Params three{.density = 1000,
                             .nu = 0.45,
                             .mu1 = 3000,
                             .mu2 = -500,
                             .mu3 = 200,
                             .alpha1 = 3,
                             .alpha2 = -2,
                             .alpha3 = 8};

Mat3 uniaxial_F(const OgdenEnergy& w, real l) {
  const real m0 = 1 / std::sqrt(l);
  const real m = test::bisect([&](real m) { return principal_cauchy(w, l, m, m)[1]; },
                              0.5 * std::min(m0, 1.0), 2 * std::max(m0, 1.0));
  return Vec3(l, m, m).asDiagonal();
}

Mat3 simple_shear_F(real g) {
  Mat3 F = Mat3::Identity();
  F(0, 1) = g;
  return F;
}

// Simple shear F = I + g e1 (x) e2 is isochoric (J = 1, no pressure for any nu). Principal
// stretches l, 1/l, 1 with l - 1/l = g; the Eulerian axis of l makes the angle theta with e1,
// cos 2 theta = g / sqrt(4 + g^2), sin 2 theta = 2 / sqrt(4 + g^2). With
// tau_a = sum_p mu_p (L_a - (L_1 + L_2 + L_3) / 3), L = (l^alpha, l^-alpha, 1):
//   sigma_12 = (tau_1 - tau_2) sin 2theta / 2 = sum_p mu_p (l^alpha - l^-alpha) / (l + 1/l)
//   sigma_11 = tau_1 cos^2 theta + tau_2 sin^2 theta, sigma_22 = tau_1 sin^2 + tau_2 cos^2,
//   sigma_33 = tau_3.
Mat3 simple_shear_cauchy(const OgdenEnergy& w, real g) {
  const real l = 0.5 * g + std::sqrt(1 + 0.25 * g * g);
  const real c2 = g / std::sqrt(4 + g * g);
  const real cos2 = 0.5 * (1 + c2), sin2 = 0.5 * (1 - c2);
  Vec3 tau = Vec3::Zero();
  real s12 = 0;
  for (const Term& t : w.terms) {
    const Vec3 L(std::pow(l, t.alpha), std::pow(l, -t.alpha), 1);
    tau += t.mu * (L - Vec3::Constant(L.sum() / 3));
    s12 += t.mu * (L[0] - L[1]) / (l + 1 / l);
  }
  Mat3 s = Mat3::Zero();
  s(0, 0) = tau[0] * cos2 + tau[1] * sin2;
  s(1, 1) = tau[0] * sin2 + tau[1] * cos2;
  s(2, 2) = tau[2];
  s(0, 1) = s(1, 0) = s12;
  return s;
}

Mat3 deviator_of(const Mat3& A) {
  Mat3 d = A;
  d.diagonal().array() -= A.trace() / 3;
  return d;
}

std::vector<Mat3> general_gradients() {
  Mat3 A, B;
  A << 1.12, 0.21, -0.05, 0.03, 0.93, 0.14, 0.02, -0.11, 1.04;
  B << 0.81, -0.3, 0.1, 0.25, 1.2, 0.0, -0.15, 0.05, 1.1;
  return {A, B, test::rotation(Vec3(1, 2, 3), 0.7) * A, 0.9 * B};
}

TEST(MaterialsOgden, Alpha2IsNeoHookean) {
  // One term, alpha = 2: W_dev = mu/2 (Ibar1 - 3), so dev sigma = (mu / J) dev(bbar),
  // bbar = J^(-2/3) F F^T; the same deviator as ElasticLaw with E = 2 mu (1 + nu).
  const real mu = 4000, nu = 0.45;
  const OgdenLaw law({.density = 1000, .nu = nu, .mu1 = mu, .alpha1 = 2});
  const ElasticLaw elastic({.density = 1000, .E = 2 * mu * (1 + nu), .nu = nu});
  const real K = 2 * mu * (1 + nu) / (3 * (1 - 2 * nu));
  EXPECT_NEAR(law.shear_modulus(), mu, 1e-12 * mu);
  EXPECT_NEAR(law.bulk_modulus(), K, 1e-12 * K);
  for (const Mat3& F : general_gradients()) {
    SCOPED_TRACE(testing::Message() << "F =\n" << F);
    const real J = F.determinant();
    const Mat3 bbar = std::pow(J, -2.0 / 3.0) * F * F.transpose();
    const Mat3 expected = mu / J * deviator_of(bbar);
    const LawOutput out = test::evaluate(law, F);
    const Mat3 dev = deviator_of(out.cauchy);
    EXPECT_LT(test::max_abs(dev - expected), 1e-10 * test::max_abs(expected));
    EXPECT_LT(test::max_abs(dev - deviator_of(test::evaluate(elastic, F).cauchy)),
              1e-10 * test::max_abs(expected));
    EXPECT_NEAR(out.cauchy.trace() / 3, K * (1 - 1 / J), 1e-10 * K);
    EXPECT_NEAR(out.stored_energy, mu / 2 * (bbar.trace() - 3) + K * (J - 1 - std::log(J)),
                1e-10 * std::abs(out.stored_energy));
  }
}

TEST(MaterialsOgden, UniaxialStressHepaticVeinAndThreeTerms) {
  // Tension and compression: the lateral stretches are equal (a repeated pair), the axial one
  // is the distinct stretch, above or below the pair.
  for (const OgdenLaw::Params& p : {vein, three}) {
    const OgdenLaw law(p);
    const OgdenEnergy w = energy_of(p);
    for (real l : {0.7, 0.9, 1.05, 1.3, 1.6}) {
      SCOPED_TRACE(testing::Message() << "alpha1 " << p.alpha1 << ", stretch " << l);
      const Mat3 F = uniaxial_F(w, l);
      const Vec3 expected = principal_cauchy(w, F(0, 0), F(1, 1), F(2, 2));
      const LawOutput out = test::evaluate(law, F);
      const real scale = std::abs(expected[0]);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(out.cauchy(i, i), expected[i], 1e-6 * scale) << "component " << i;
      EXPECT_NEAR(out.cauchy(1, 1), 0, 1e-6 * scale);
      EXPECT_NEAR(out.cauchy(2, 2), 0, 1e-6 * scale);
      EXPECT_NEAR(out.cauchy(0, 1), 0, 1e-12 * scale);
      EXPECT_NEAR(out.cauchy(0, 2), 0, 1e-12 * scale);
      EXPECT_NEAR(out.cauchy(1, 2), 0, 1e-12 * scale);
      const real W = energy(w, F(0, 0), F(1, 1), F(2, 2));
      EXPECT_NEAR(out.stored_energy, W, 1e-8 * W);
    }
  }
}

TEST(MaterialsOgden, UniaxialIncompressibleLimit) {
  // nu -> 1/2: the lateral stretch tends to l^(-1/2) and the axial stress to the incompressible
  // closed form sigma_11 = sum_p mu_p (l^alpha_p - l^(-alpha_p / 2)); the difference is
  // O(sigma / K), here K / G0 = 5e8.
  OgdenLaw::Params p = vein;
  p.nu = 0.5 - 1e-9;
  const OgdenLaw law(p);
  const OgdenEnergy w = energy_of(p);
  for (real l : {0.7, 0.9, 1.05, 1.3, 1.6}) {
    SCOPED_TRACE(testing::Message() << "stretch " << l);
    const Mat3 F = uniaxial_F(w, l);
    EXPECT_NEAR(F(1, 1), 1 / std::sqrt(l), 1e-6 / std::sqrt(l));
    const real s11 = p.mu1 * (std::pow(l, p.alpha1) - std::pow(l, -0.5 * p.alpha1));
    const Mat3 sigma = test::evaluate(law, F).cauchy;
    EXPECT_NEAR(sigma(0, 0), s11, 1e-6 * std::abs(s11));
    EXPECT_NEAR(sigma(1, 1), 0, 1e-6 * std::abs(s11));
  }
}

TEST(MaterialsOgden, SimpleShearClosedForm) {
  for (const OgdenLaw::Params& p : {vein, three}) {
    const OgdenLaw law(p);
    const OgdenEnergy w = energy_of(p);
    for (real g : {0.01, 0.2, 0.6, 1.5}) {
      SCOPED_TRACE(testing::Message() << "alpha1 " << p.alpha1 << ", shear " << g);
      const Mat3 expected = simple_shear_cauchy(w, g);
      const Mat3 sigma = test::evaluate(law, simple_shear_F(g)).cauchy;
      EXPECT_LT(test::max_abs(sigma - expected), 1e-9 * test::max_abs(expected));
    }
  }
  // small strain: sigma_12 = G0 g with G0 = mu1 alpha1 / 2
  const real g = 1e-6, G0 = 0.5 * vein.mu1 * vein.alpha1;
  EXPECT_NEAR(test::evaluate(OgdenLaw(vein), simple_shear_F(g)).cauchy(0, 1), G0 * g,
              1e-5 * G0 * g);
}

TEST(MaterialsOgden, PressureFromJvolDeviatorFromF) {
  // p(J) = K (1 - 1/J) from J_vol; the deviatoric part is exactly traceless and uses F only.
  const OgdenLaw law(three);
  const real K = energy_of(three).K;
  Mat3 F;
  F << 1.1, 0.2, -0.05, 0.03, 0.95, 0.1, 0.0, -0.08, 1.02;
  const real J = F.determinant();
  const LawOutput plain = test::evaluate(law, F);
  for (real Jv : {0.97, 1.0, 1.04}) {
    SCOPED_TRACE(testing::Message() << "J_vol " << Jv);
    EXPECT_NEAR(law.pressure(Jv), K * (1 - 1 / Jv), 1e-12 * K);
    const LawOutput out = test::evaluate(law, F, Jv);
    EXPECT_NEAR(out.cauchy.trace() / 3, K * (1 - 1 / Jv), 1e-12 * K);
    EXPECT_LT(test::max_abs(out.cauchy - plain.cauchy - K * (1 / J - 1 / Jv) * Mat3::Identity()),
              1e-12 * K);
    EXPECT_NEAR(out.stored_energy - plain.stored_energy,
                K * ((Jv - 1 - std::log(Jv)) - (J - 1 - std::log(J))), 1e-12 * K);
  }
}

TEST(MaterialsOgden, RepeatedAndNearlyRepeatedStretches) {
  const OgdenLaw law(vein);
  const OgdenEnergy w = energy_of(vein);
  // two equal stretches above and below the third (with the pair in the x-y plane and in the
  // x-z plane), a nearly repeated pair, all three equal
  const std::vector<Vec3> stretches{
      Vec3(1.2, 1.2, 1 / 1.44),         Vec3(1 / 1.2, 1 / 1.2, 1.44),
      Vec3(1.2, 1 / 1.44, 1.2),         Vec3(1.2, 1.2 * (1 + 1e-9), 1 / 1.44),
      Vec3(1.2, 1.2 * (1 + 1e-5), 0.9), Vec3(1.1, 1.1, 1.1)};
  // a general rotation, and one (Q_01 = 0) that turns the x-z pair so that e_x stays in it:
  // then two rows of b - lambda_distinct I are parallel and only the other row pairs give n
  const std::array<Mat3, 2> rotations{test::rotation(Vec3(1, 2, 3), 0.7),
                                      test::rotation(Vec3(1, 0, 0), 0.5) *
                                          test::rotation(Vec3(0, 1, 0), 0.4)};
  for (const Vec3& l : stretches) {
    SCOPED_TRACE(testing::Message() << "stretches " << l.transpose());
    const Mat3 F0 = l.asDiagonal();
    const Mat3 expected = principal_cauchy(w, l[0], l[1], l[2]).asDiagonal();
    const real scale = std::max(test::max_abs(deviator_of(expected)), real(1));
    const Mat3 sigma = test::evaluate(law, F0).cauchy;
    EXPECT_TRUE(sigma.allFinite());
    EXPECT_LT(test::max_abs(sigma - expected), 1e-12 * scale + 1e-12 * w.K);
    // rotated principal axes, F = Q F0 Q^T (b = Q b0 Q^T) and F = Q F0 (same b as Q F0 Q^T)
    for (const Mat3& Q : rotations)
      for (const Mat3& F : {Mat3(Q * F0 * Q.transpose()), Mat3(Q * F0)}) {
        const Mat3 s = test::evaluate(law, F).cauchy;
        EXPECT_TRUE(s.allFinite());
        EXPECT_LT(test::max_abs(s - Q * expected * Q.transpose()), 1e-12 * scale + 1e-12 * w.K);
      }
  }
  const Mat3 Q = rotations[0];
  // the reference state: no stress, no energy, the reference wave speed
  const LawOutput ref = test::evaluate(law, Mat3::Identity());
  EXPECT_EQ(test::max_abs(ref.cauchy), 0);
  EXPECT_EQ(ref.stored_energy, 0);
  EXPECT_DOUBLE_EQ(ref.wave_speed, law.reference_wave_speed());
  // a rigid rotation: as the reference state, to rounding
  const LawOutput rot = test::evaluate(law, Q);
  EXPECT_LT(test::max_abs(rot.cauchy), 1e-9 * law.shear_modulus());
  EXPECT_NEAR(rot.wave_speed, law.reference_wave_speed(), 1e-12 * law.reference_wave_speed());
}

TEST(MaterialsOgden, ModuliAndReferenceWaveSpeed) {
  // hepatic vein: G0 = mu1 alpha1 / 2, K = 2 G0 (1 + nu) / (3 (1 - 2 nu)), both by hand
  const OgdenLaw law(vein);
  const real G0 = 0.5 * 0.0196e6 * 10.3043, K = 2 * G0 * 1.4999 / (3 * 0.0002);
  EXPECT_NEAR(law.shear_modulus(), G0, 1e-9 * G0);
  EXPECT_NEAR(law.bulk_modulus(), K, 1e-9 * K);
  EXPECT_NEAR(law.reference_wave_speed(), std::sqrt((K + 4 * G0 / 3) / 1100), 1e-9);
  EXPECT_EQ(law.term_count(), 1);
  const OgdenLaw t(three);
  EXPECT_EQ(t.term_count(), 3);
  EXPECT_NEAR(t.shear_modulus(), 0.5 * (3000 * 3 + 500 * 2 + 200 * 8), 1e-9);
  // deformed, the reported speed never drops below the reference one
  for (const Mat3& F : {simple_shear_F(0.8), uniaxial_F(energy_of(vein), 1.5),
                        uniaxial_F(energy_of(vein), 0.6), general_gradients()[1]}) {
    EXPECT_GE(test::evaluate(law, F).wave_speed, law.reference_wave_speed());
    EXPECT_GE(test::evaluate(t, F).wave_speed, t.reference_wave_speed());
  }
  // the viscoelastic wrapper adds its instantaneous moduli to the reference speed
  const std::array<PronyTerm, 2> prony{PronyTerm{3.77e2, 0}, PronyTerm{6.31e2, 0.28e-3}};
  const Viscoelastic<OgdenLaw> v(vein, prony);
  EXPECT_NEAR(v.reference_wave_speed(), std::sqrt((K + 4 * (G0 + 1008) / 3) / 1100), 1e-9);
}

TEST(MaterialsOgden, RejectsBadParameters) {
  OgdenLaw::Params p = vein;
  p.nu = 0.5;
  EXPECT_THROW(OgdenLaw{p}, std::invalid_argument);
  p = vein;
  p.density = 0;
  EXPECT_THROW(OgdenLaw{p}, std::invalid_argument);
  p = vein;
  p.alpha1 = 0; // mu1 / alpha1 undefined
  EXPECT_THROW(OgdenLaw{p}, std::invalid_argument);
  p = vein;
  p.mu1 = -0.0196e6; // G0 < 0
  EXPECT_THROW(OgdenLaw{p}, std::invalid_argument);
  p = vein;
  p.mu2 = -p.mu1 * p.alpha1 / 2; // G0 = 0: mu2 alpha2 = -mu1 alpha1
  p.alpha2 = 2;
  EXPECT_THROW(OgdenLaw{p}, std::invalid_argument);
  p = vein;
  p.alpha2 = 0; // mu2 = 0: the term is dropped, its exponent does not matter
  EXPECT_EQ(OgdenLaw(p).term_count(), 1);
  p.mu1 = -3000; // negative modulus with negative exponent: mu alpha > 0
  p.alpha1 = -4;
  EXPECT_NEAR(OgdenLaw(p).shear_modulus(), 6000, 1e-9);
}

} // namespace
} // namespace blunt
