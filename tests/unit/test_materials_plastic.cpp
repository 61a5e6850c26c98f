// PlasticKinematicLaw (LS-DYNA MAT_003) in uniaxial stress, driven by the axial log strain
// eps = ln(lambda) with the lateral stretch solved so that the lateral stress vanishes.
// With Hencky elasticity and plastic incompressibility the uniaxial Kirchhoff stress
// tau = J sigma_11 follows small-strain linear plasticity in eps exactly:
//   elastic: tau = E (eps - eps_p); yield radius R = sigma_y + beta E_p epbar,
//   back stress a = (1 - beta) E_p eps_p, |tau - a| = R on yield, E_p = E E_t / (E - E_t),
// so the slope after yield is E E_p / (E + E_p) = E_t, and after loading to tau_max the reverse
// yield is at tau_max - 2 R_max (Bauschinger), then again with slope E_t.
#include "model/materials/plastic_kinematic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <gtest/gtest.h>
#include <vector>

namespace blunt {
namespace {

struct UniaxialPoint {
  real eps; // axial log strain
  real tau; // axial Kirchhoff stress J sigma_11
  LawOutput out;
};

// One step to the axial stretch exp(eps), with the lateral stretch found by bisection on the
// law itself (each trial starts from a copy of the state; the converged step is then taken).
UniaxialPoint uniaxial_step(const PlasticKinematicLaw& law, PlasticKinematicLaw::State& s, real eps,
                            const Mat3& F_prev, real dt) {
  const real l = std::exp(eps);
  const auto F_of = [&](real m) { return Mat3(Vec3(l, m, m).asDiagonal()); };
  const auto lateral = [&](real m) {
    PlasticKinematicLaw::State trial = s;
    return test::step(law, trial, F_of(m), F_prev, dt).cauchy(1, 1);
  };
  // the lateral log strain lies within |eps| of zero (|eps_22| <= |eps| / 2 + elastic part)
  const real m =
      test::bisect(lateral, std::exp(-std::abs(eps) - 0.01), std::exp(std::abs(eps) + 0.01));
  const Mat3 F = F_of(m);
  const LawOutput out = test::step(law, s, F, F_prev, dt);
  // (the closed-form 3x3 eigen solve resolves a repeated stretch to ~1e-8 of the deviator)
  EXPECT_NEAR(out.cauchy(1, 1), 0, 1e-7 * law.params().sigma_y);
  EXPECT_NEAR(out.cauchy(2, 2), 0, 1e-7 * law.params().sigma_y);
  return {eps, out.cauchy(0, 0) * F.determinant(), out};
}

std::vector<UniaxialPoint> uniaxial_path(const PlasticKinematicLaw& law,
                                         const std::vector<real>& eps, real dt = 1e-5) {
  PlasticKinematicLaw::State s{};
  std::vector<UniaxialPoint> pts;
  Mat3 F_prev = Mat3::Identity();
  for (real e : eps) {
    pts.push_back(uniaxial_step(law, s, e, F_prev, dt));
    F_prev = Mat3(Vec3(std::exp(e), 1, 1).asDiagonal()); // not used by this law
  }
  return pts;
}

std::vector<real> linspace(real a, real b, int n) { // n steps after a, ending at b
  std::vector<real> v;
  for (int i = 1; i <= n; ++i)
    v.push_back(a + (b - a) * i / n);
  return v;
}

// Rib cortical bone (seed 001) without its rate effect.
PlasticKinematicLaw::Params cortical(real beta) {
  return {.density = 2000, .E = 11.5e9, .nu = 0.3, .sigma_y = 88e6, .E_t = 1.15e9, .beta = beta};
}

// Rib cortical bone (seed 001) with its Cowper-Symonds rate effect and no hardening (E_t = 0);
// VP = 1: the viscoplastic form.
PlasticKinematicLaw::Params rate_dependent_cortical(real VP) {
  return {.density = 2000,
          .E = 11.5e9,
          .nu = 0.3,
          .sigma_y = 88e6,
          .E_t = 0,
          .beta = 0.1,
          .C = 2.5,
          .P = 7,
          .VP = VP};
}

// The isochoric extension F = diag(e^a, e^-a/2, e^-a/2): J = 1, R = I, effective strain a.
Mat3 isochoric_extension(real a) {
  return Vec3(std::exp(a), std::exp(-a / 2), std::exp(-a / 2)).asDiagonal();
}

// The isochoric extension at a constant effective strain rate, in `steps` steps of da each, from
// rest; the output of the last step.
LawOutput at_constant_rate(const PlasticKinematicLaw& law, real rate, real da, int steps) {
  PlasticKinematicLaw::State s{};
  LawOutput out;
  for (int k = 1; k <= steps; ++k)
    out = test::step(law, s, isochoric_extension(k * da), Mat3::Identity(), da / rate);
  return out;
}

// Closed-form uniaxial Kirchhoff stress for monotone loading.
real monotone_tau(const PlasticKinematicLaw::Params& p, real eps) {
  const real eps_y = p.sigma_y / p.E;
  return eps <= eps_y ? p.E * eps : p.sigma_y + p.E_t * (eps - eps_y);
}

TEST(MaterialsPlastic, YieldAtSigmaYThenSlopeEt) {
  for (real beta : {0.0, 1.0}) {
    SCOPED_TRACE(testing::Message() << "beta " << beta);
    const auto p = cortical(beta);
    const PlasticKinematicLaw law(p);
    const real eps_y = p.sigma_y / p.E;
    const auto pts = uniaxial_path(law, linspace(0, 4 * eps_y, 37));
    for (const auto& q : pts) {
      EXPECT_NEAR(q.tau, monotone_tau(p, q.eps), 1e-6 * p.sigma_y) << "eps " << q.eps;
      if (q.eps < eps_y * (1 - 1e-9)) {
        EXPECT_EQ(q.out.plastic_strain, 0) << "eps " << q.eps;
      }
      if (q.eps > eps_y * (1 + 1e-6)) {
        EXPECT_GT(q.out.plastic_strain, 0) << "eps " << q.eps;
      }
    }
    // hardening slope between two plastic points, and the plastic strain eps - tau / E
    const auto &a = pts[20], &b = pts.back();
    EXPECT_NEAR((b.tau - a.tau) / (b.eps - a.eps), p.E_t, 1e-6 * p.E_t);
    EXPECT_NEAR(b.out.plastic_strain, b.eps - b.tau / p.E, 1e-9);
  }
}

TEST(MaterialsPlastic, SoftBoneYieldAndSlope) {
  // Rib trabecular bone (seed 001): E = 40 MPa, sigma_y = 2.2 MPa (yield strain 5.5 %), E_t = 1
  // MPa.
  const PlasticKinematicLaw::Params p{
      .density = 1000, .E = 40e6, .nu = 0.45, .sigma_y = 2.2e6, .E_t = 1e6, .beta = 0.1};
  const PlasticKinematicLaw law(p);
  for (const auto& q : uniaxial_path(law, linspace(0, 0.3, 60)))
    EXPECT_NEAR(q.tau, monotone_tau(p, q.eps), 1e-6 * p.sigma_y) << "eps " << q.eps;
}

// Tension to eps_max, then compression to -eps_max: compare with the closed form of the header.
void check_bauschinger(real beta) {
  SCOPED_TRACE(testing::Message() << "beta " << beta);
  const auto p = cortical(beta);
  const PlasticKinematicLaw law(p);
  const real E_p = p.E * p.E_t / (p.E - p.E_t);
  const real eps_max = 0.03;
  const real tau_max = monotone_tau(p, eps_max);
  const real epbar_max = eps_max - tau_max / p.E;
  const real R_max = p.sigma_y + beta * E_p * epbar_max;
  const real tau_r = tau_max - 2 * R_max;       // reverse yield stress
  const real eps_r = eps_max - 2 * R_max / p.E; // reverse yield strain
  const auto reverse_tau = [&](real eps) {
    return eps >= eps_r ? tau_max - p.E * (eps_max - eps) : tau_r - p.E_t * (eps_r - eps);
  };
  std::vector<real> eps = linspace(0, eps_max, 40);
  const std::vector<real> back = linspace(eps_max, -eps_max, 80);
  eps.insert(eps.end(), back.begin(), back.end());
  const auto pts = uniaxial_path(law, eps);

  real epbar_prev = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& q = pts[i];
    const real expected = i < 40 ? monotone_tau(p, q.eps) : reverse_tau(q.eps);
    EXPECT_NEAR(q.tau, expected, 1e-6 * p.sigma_y) << "point " << i << " eps " << q.eps;
    EXPECT_GE(q.out.plastic_strain, epbar_prev) << "epbar must not decrease";
    epbar_prev = q.out.plastic_strain;
  }
  // epbar at the end: tension plastic strain plus the reverse plastic strain magnitude
  const real tau_end = reverse_tau(-eps_max);
  const real eps_p_end = -eps_max - tau_end / p.E;
  const real eps_p_max = epbar_max;
  EXPECT_NEAR(pts.back().out.plastic_strain, eps_p_max + (eps_p_max - eps_p_end), 1e-9);
}

TEST(MaterialsPlastic, BauschingerKinematic) {
  check_bauschinger(0.0);
}
TEST(MaterialsPlastic, BauschingerIsotropic) {
  check_bauschinger(1.0);
}
TEST(MaterialsPlastic, BauschingerMixedSeedBeta) {
  check_bauschinger(0.1);
}

TEST(MaterialsPlastic, IsotropicReverseYieldAtMinusTauMax) {
  // beta = 1: the elastic range grows symmetrically, reverse yield at -tau_max.
  const auto p = cortical(1.0);
  const real tau_max = monotone_tau(p, 0.03);
  const PlasticKinematicLaw law(p);
  std::vector<real> eps = linspace(0, 0.03, 30);
  const real eps_r = 0.03 - 2 * tau_max / p.E;
  eps.push_back(eps_r + 1e-6); // just before reverse yield: still elastic
  eps.push_back(eps_r - 1e-4); // just after
  const auto pts = uniaxial_path(law, eps);
  const auto &before = pts[pts.size() - 2], &after = pts.back();
  EXPECT_NEAR(before.tau, -tau_max + p.E * 1e-6, 1e-6 * p.sigma_y);
  EXPECT_EQ(before.out.plastic_strain, pts[29].out.plastic_strain);
  EXPECT_GT(after.out.plastic_strain, pts[29].out.plastic_strain);
  EXPECT_NEAR(after.tau, -tau_max - p.E_t * 1e-4, 1e-6 * p.sigma_y);
}

// Cowper-Symonds: an isochoric extension F = diag(e^a, e^-a/2, e^-a/2) (J = 1, R = I) applied
// in one step of length dt has effective strain rate a / dt; with E_t = 0 the stress returns to
// sigma_11 - sigma_22 = [1 + (rate / C)^(1/P)] sigma_y.
TEST(MaterialsPlastic, CowperSymondsFactorAtTwoRates) {
  const PlasticKinematicLaw::Params p = rate_dependent_cortical(0);
  const PlasticKinematicLaw law(p);
  const real a = 0.05;
  for (real rate : {25.0, 2500.0}) {
    const real factor = 1 + std::pow(rate / p.C, 1 / p.P);
    PlasticKinematicLaw::State s{};
    const LawOutput out = test::step(law, s, isochoric_extension(a), Mat3::Identity(), a / rate);
    EXPECT_NEAR(out.cauchy(0, 0) - out.cauchy(1, 1), factor * p.sigma_y, 1e-9 * p.sigma_y)
        << "rate " << rate;
    EXPECT_NEAR(out.cauchy.trace(), 0, 1e-6 * p.sigma_y);
  }
  // the same at a constant rate over many steps: the factor follows the current rate
  const real rate = 100, da = 2e-3;
  const real factor = 1 + std::pow(rate / p.C, 1 / p.P);
  const LawOutput out = at_constant_rate(law, rate, da, 30);
  EXPECT_NEAR(out.cauchy(0, 0) - out.cauchy(1, 1), factor * p.sigma_y, 1e-9 * p.sigma_y);
  // without C the same path is rate-independent
  auto q = p;
  q.C = 0;
  PlasticKinematicLaw::State s0{};
  const LawOutput slow =
      test::step(PlasticKinematicLaw(q), s0, isochoric_extension(a), Mat3::Identity(), 1e-6);
  EXPECT_NEAR(slow.cauchy(0, 0) - slow.cauchy(1, 1), p.sigma_y, 1e-9 * p.sigma_y);
}

// Viscoplastic (VP = 1): the rate in the Cowper-Symonds factor is that of plastic strain, solved
// within the step. At a constant rate of total strain, once the flow is steady (E_t = 0: the
// elastic strain stops changing) the plastic rate equals the total rate, so the flow stress is
// the same [1 + (rate / C)^(1/P)] sigma_y as with VP = 0; in a single step from rest, part of the
// step's strain is elastic, the plastic rate is lower and so is the stress.
TEST(MaterialsPlastic, ViscoplasticFlowStressAtSteadyRateAndBelowItInOneStep) {
  const PlasticKinematicLaw::Params p = rate_dependent_cortical(1);
  const PlasticKinematicLaw law(p);
  const real rate = 100, da = 2e-3;
  const real factor = 1 + std::pow(rate / p.C, 1 / p.P);
  const LawOutput out = at_constant_rate(law, rate, da, 30);
  // The start's elastic overshoot decays step by step: 3e-9 of sigma_y is left after 30 steps.
  EXPECT_NEAR(out.cauchy(0, 0) - out.cauchy(1, 1), factor * p.sigma_y, 1e-7 * p.sigma_y);
  EXPECT_NEAR(out.cauchy.trace(), 0, 1e-6 * p.sigma_y);

  const real a = 0.05; // one step: the plastic part a - q / E' of the strain at rate a / dt
  PlasticKinematicLaw::State s1{};
  const real dt = a / 2500;
  const LawOutput one = test::step(law, s1, isochoric_extension(a), Mat3::Identity(), dt);
  const real q = one.cauchy(0, 0) - one.cauchy(1, 1);
  const real plastic_rate = s1.epbar / dt;
  EXPECT_NEAR(q, (1 + std::pow(plastic_rate / p.C, 1 / p.P)) * p.sigma_y, 1e-9 * p.sigma_y)
      << "the stress and the plastic rate of the step satisfy the rate law together";
  EXPECT_LT(plastic_rate, a / dt);
  EXPECT_LT(q, (1 + std::pow(2500 / p.C, 1 / p.P)) * p.sigma_y);
  // VP must be 0 or 1
  auto bad = p;
  bad.VP = 0.5;
  EXPECT_THROW(PlasticKinematicLaw{bad}, std::invalid_argument);
}

// The rate factor scales the hardened yield stress, sigma_Y = phi (sigma_y + beta E_p epbar),
// and not the kinematic part. For the isochoric one-step extension of amplitude a, the final
// state must satisfy (equivalent stress q = sigma_11 - sigma_22, epbar from the law):
//   elasticity:  q = 3 G (a - epbar)
//   yield:       q = phi (sigma_y + beta E_p epbar) + (1 - beta) E_p epbar
TEST(MaterialsPlastic, CowperSymondsScalesTheHardenedYieldStress) {
  for (real beta : {1.0, 0.1}) {
    const PlasticKinematicLaw::Params p{.density = 1000,
                                        .E = 40e6,
                                        .nu = 0.45,
                                        .sigma_y = 2.2e6,
                                        .E_t = 4e6,
                                        .beta = beta,
                                        .C = 2.5,
                                        .P = 7};
    const PlasticKinematicLaw law(p);
    const real G = p.E / (2 * (1 + p.nu)), E_p = p.E * p.E_t / (p.E - p.E_t);
    const real a = 0.4, rate = 400;
    const real phi = 1 + std::pow(rate / p.C, 1 / p.P);
    PlasticKinematicLaw::State s{};
    const LawOutput out = test::step(law, s, isochoric_extension(a), Mat3::Identity(), a / rate);
    const real q = out.cauchy(0, 0) - out.cauchy(1, 1), e = out.plastic_strain;
    EXPECT_GT(e, 0.1);
    EXPECT_NEAR(q, 3 * G * (a - e), 1e-9 * p.sigma_y) << "beta " << beta;
    EXPECT_NEAR(q, phi * (p.sigma_y + beta * E_p * e) + (1 - beta) * E_p * e, 1e-9 * p.sigma_y)
        << "beta " << beta;
  }
}

TEST(MaterialsPlastic, PlasticWorkIsBooked) {
  // beta = 1, monotone: dissipation = int tau d eps_p = sigma_y epbar + E_p epbar^2 / 2
  // (the law books tau_{n+1} Delta eps_p per step, first order in the step: 1 % tolerance).
  const auto p = cortical(1.0);
  const PlasticKinematicLaw law(p);
  const real E_p = p.E * p.E_t / (p.E - p.E_t);
  real dissipated = 0;
  const auto pts = uniaxial_path(law, linspace(0, 0.03, 120));
  for (const auto& q : pts)
    dissipated += q.out.dissipation_increment;
  const real e = pts.back().out.plastic_strain;
  EXPECT_NEAR(dissipated, p.sigma_y * e + 0.5 * E_p * e * e, 0.01 * p.sigma_y * e);
  // elastic energy at the end: K/2 (ln J)^2 + G |dev eps_e|^2 = tau^2 / (2 E) in uniaxial stress
  const real tau = pts.back().tau;
  EXPECT_NEAR(pts.back().out.stored_energy, tau * tau / (2 * p.E), 1e-6 * tau * tau / (2 * p.E));
}

TEST(MaterialsPlastic, PressureAndWaveSpeed) {
  const auto p = cortical(0.1);
  const PlasticKinematicLaw law(p);
  const real K = p.E / (3 * (1 - 2 * p.nu)), G = p.E / (2 * (1 + p.nu));
  EXPECT_NEAR(law.pressure(0.99), K * std::log(0.99) / 0.99, 1e-9 * K);
  EXPECT_NEAR(law.reference_wave_speed(), std::sqrt((K + 4 * G / 3) / p.density), 1e-9);
  // hydrostatic F: no deviator, pressure from J_vol
  const Mat3 F = 1.001 * Mat3::Identity();
  const LawOutput out = test::evaluate(law, F, 0.998);
  EXPECT_LT(test::max_abs(out.cauchy - law.pressure(0.998) * Mat3::Identity()), 1e-6 * K * 1e-3);
  EXPECT_DOUBLE_EQ(test::evaluate(law, Mat3::Identity()).wave_speed, law.reference_wave_speed());
}

TEST(MaterialsPlastic, RejectsTangentModulusNotBelowE) {
  auto p = cortical(0.1);
  p.E_t = p.E;
  try {
    PlasticKinematicLaw law(p);
    FAIL() << "E_t = E accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("E_t"), std::string::npos) << e.what();
  }
  p.E_t = 0;
  p.beta = 1.5;
  EXPECT_THROW(PlasticKinematicLaw law(p), std::invalid_argument);
}

} // namespace
} // namespace blunt
