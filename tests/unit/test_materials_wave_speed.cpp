// The wave speed each law reports bounds the true dilatational speed from above (so the stable
// time step is safe) without being far above it: the true speed is the largest eigenvalue of the
// current acoustic tensor, q_ik(n) = A_iJkL (F^T n)_J (F^T n)_L with A = dP/dF from central
// differences of the first Piola stress P = J sigma F^-T, over many directions n:
// rho0 c^2 = max_n lambda_max(q(n)), for 40 random F with |F - I|_ij <= 0.3.
#include "model/materials/blatz_ko_foam.hpp"
#include "model/materials/elastic.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/ogden.hpp"
#include "model/materials/plastic_kinematic.hpp"
#include "model/materials/viscoelastic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <gtest/gtest.h>
#include <random>

namespace blunt {
namespace {

template <class Law> Mat3 first_piola(const Law& law, const Mat3& F) {
  typename Law::State s{};
  const LawOutput out = test::step(law, s, F, Mat3::Identity(), 1e-8);
  return F.determinant() * out.cauchy * F.inverse().transpose();
}

template <class Law> real true_wave_speed(const Law& law, const Mat3& F) {
  std::array<Mat3, 9> dP; // dP / dF_kL, index 3 k + L
  const real h = 1e-7;
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      Mat3 Fp = F, Fm = F;
      Fp(k, L) += h;
      Fm(k, L) -= h;
      dP[3 * k + L] = (first_piola(law, Fp) - first_piola(law, Fm)) / (2 * h);
    }
  real c2 = 0;
  const int n_dir = 300;
  for (int d = 0; d < n_dir; ++d) { // Fibonacci sphere
    const real z = 1 - (2 * d + 1.0) / n_dir, r = std::sqrt(1 - z * z), phi = 2.399963 * d;
    const Vec3 m = F.transpose() * Vec3(r * std::cos(phi), r * std::sin(phi), z);
    Mat3 q = Mat3::Zero();
    for (int k = 0; k < 3; ++k)
      for (int L = 0; L < 3; ++L)
        q.col(k) += dP[3 * k + L] * m * m[L];
    c2 = std::max(
        c2,
        Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (q + q.transpose())).eigenvalues().maxCoeff());
  }
  return std::sqrt(c2 / law.density());
}

template <class Law> void check_wave_speed(const Law& law, real amplitude) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<real> u(-amplitude, amplitude);
  int checked = 0;
  while (checked < 40) {
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 9; ++i)
      F(i / 3, i % 3) += u(rng);
    if (F.determinant() < 0.5) continue;
    ++checked;
    const real c_true = true_wave_speed(law, F);
    typename Law::State s{};
    const real c = test::step(law, s, F, Mat3::Identity(), 1e-8).wave_speed;
    EXPECT_GE(c, c_true * (1 - 1e-6)) << "F =\n" << F;
    // not far above it either, unless held at the reference speed (the hyperelastic laws never
    // report less, though a strongly compressed compressible solid is slower)
    EXPECT_LT(c, std::max(1.5 * c_true, law.reference_wave_speed() * (1 + 1e-12))) << "F =\n" << F;
  }
  EXPECT_NEAR(true_wave_speed(law, Mat3::Identity()), law.reference_wave_speed(),
              1e-5 * law.reference_wave_speed());
}

TEST(MaterialsWaveSpeed, BlatzKoFoamBoundsTheAcousticSpeed) {
  check_wave_speed(BlatzKoFoamLaw({.density = 200, .mu = 2e3}), 0.3);
}

TEST(MaterialsWaveSpeed, ElasticBoundsTheAcousticSpeed) {
  check_wave_speed(ElasticLaw({.density = 900, .E = 0.5e6, .nu = 0.43}), 0.3);
  check_wave_speed(ElasticLaw({.density = 1000, .E = 13e6, .nu = 0.0}), 0.3);
}

TEST(MaterialsWaveSpeed, MooneyRivlinBoundsTheAcousticSpeed) {
  check_wave_speed(
      MooneyRivlinLaw(
          {.density = 1040, .nu = 0.49, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492}),
      0.3);
  // a compressible set where the shear part matters, with every coefficient non-zero
  check_wave_speed(MooneyRivlinLaw({.density = 1100,
                                    .nu = 0.2,
                                    .C10 = 5000,
                                    .C01 = 1500,
                                    .C20 = 2000,
                                    .C02 = 700,
                                    .C11 = -300}),
                   0.3);
}

TEST(MaterialsWaveSpeed, OgdenBoundsTheAcousticSpeed) {
  // seed 000 hepatic vein, and compressible sets where the shear part matters: the steep
  // one-term law and three terms with a negative exponent
  check_wave_speed(OgdenLaw({.density = 1100, .nu = 0.4999, .mu1 = 0.0196e6, .alpha1 = 10.3043}),
                   0.3);
  check_wave_speed(OgdenLaw({.density = 1100, .nu = 0.2, .mu1 = 0.0196e6, .alpha1 = 10.3043}), 0.3);
  check_wave_speed(test::three_term_ogden(0.2), 0.3);
}

TEST(MaterialsWaveSpeed, ViscoelasticBoundsTheInstantaneousAcousticSpeed) {
  // dt = 1e-8 s: the Prony arms respond with their full instantaneous modulus
  const std::array<PronyTerm, 2> terms{PronyTerm{3000, 100}, PronyTerm{1200, 1000}};
  check_wave_speed(
      Viscoelastic<MooneyRivlinLaw>(
          {.density = 1040, .nu = 0.3, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492}, terms),
      0.3);
}

TEST(MaterialsWaveSpeed, PlasticBoundsTheElasticAcousticSpeed) {
  // far below yield: the Hencky elastic response, whose stress terms the bound must cover
  check_wave_speed(PlasticKinematicLaw({.density = 2000, .E = 11.5e9, .nu = 0.3, .sigma_y = 1e20}),
                   0.3);
}

} // namespace
} // namespace blunt
