// The Cauchy stress of each hyperelastic law is the derivative of its stored energy:
// sigma = (1/J) dW/dF F^T, with dW/dF from central differences of the law's own stored_energy
// (J_vol = det F) at a general, non-symmetric F (FEBio FETangentDiagnostic style).
#include "model/materials/blatz_ko_foam.hpp"
#include "model/materials/elastic.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/ogden.hpp"
#include "model/materials/plastic_kinematic.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <gtest/gtest.h>
#include <vector>

namespace blunt {
namespace {

template <class Law> Mat3 finite_difference_cauchy(const Law& law, const Mat3& F, real h) {
  Mat3 P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Mat3 Fp = F, Fm = F;
      Fp(i, j) += h;
      Fm(i, j) -= h;
      P(i, j) =
          (test::evaluate(law, Fp).stored_energy - test::evaluate(law, Fm).stored_energy) / (2 * h);
    }
  return P * F.transpose() / F.determinant();
}

std::vector<Mat3> general_gradients() {
  Mat3 A, B, C;
  A << 1.12, 0.21, -0.05, 0.03, 0.93, 0.14, 0.02, -0.11, 1.04;
  B << 0.81, -0.3, 0.1, 0.25, 1.2, 0.0, -0.15, 0.05, 1.1;
  C = test::rotation(Vec3(1, 2, 3), 0.7) * A; // rotated stretch
  return {A, B, C};
}

template <class Law> void check_energy_derivative(const Law& law, real tol) {
  for (const Mat3& F : general_gradients()) {
    const Mat3 sigma = test::evaluate(law, F).cauchy;
    const Mat3 fd = finite_difference_cauchy(law, F, 1e-6);
    EXPECT_LT(test::max_abs(sigma - fd), tol * test::max_abs(sigma)) << "F =\n" << F;
    EXPECT_LT(test::max_abs(sigma - sigma.transpose()), 1e-12 * test::max_abs(sigma));
  }
}

TEST(MaterialsEnergy, BlatzKoFoamStressIsEnergyDerivative) {
  check_energy_derivative(BlatzKoFoamLaw({.density = 200, .mu = 2e3}), 1e-6);
}

TEST(MaterialsEnergy, ElasticStressIsEnergyDerivative) {
  check_energy_derivative(ElasticLaw({.density = 900, .E = 0.5e6, .nu = 0.43}), 1e-6);
  check_energy_derivative(ElasticLaw({.density = 1000, .E = 13e6, .nu = 0.1}), 1e-6);
}

TEST(MaterialsEnergy, MooneyRivlinStressIsEnergyDerivative) {
  check_energy_derivative(MooneyRivlinLaw({.density = 1040,
                                           .nu = 0.49,
                                           .C10 = 6206,
                                           .C01 = 6206,
                                           .C20 = 3492,
                                           .C02 = 3492,
                                           .C11 = 0}),
                          1e-6);
  check_energy_derivative(MooneyRivlinLaw({.density = 1100,
                                           .nu = 0.45,
                                           .C10 = 5000,
                                           .C01 = 1500,
                                           .C20 = 2000,
                                           .C02 = 700,
                                           .C11 = -300}),
                          1e-6);
}

TEST(MaterialsEnergy, OgdenStressIsEnergyDerivative) {
  // seed 000 hepatic vein, then a compressible three-term set where the deviator is not swamped
  // by the pressure
  check_energy_derivative(
      OgdenLaw({.density = 1100, .nu = 0.4999, .mu1 = 0.0196e6, .alpha1 = 10.3043}), 1e-6);
  check_energy_derivative(test::three_term_ogden(0.3), 1e-6);
  check_energy_derivative(OgdenLaw({.density = 1000, .nu = 0.2, .mu1 = 1000, .alpha1 = 10.3043}),
                          1e-6);
}

TEST(MaterialsEnergy, PlasticElasticRangeStressIsHenckyEnergyDerivative) {
  // A yield stress far above the stresses reached keeps the law elastic: Hencky hyperelasticity
  // W = K/2 (ln J)^2 + G |dev ln V|^2 at finite strain.
  check_energy_derivative(
      PlasticKinematicLaw(
          {.density = 2000, .E = 11.5e9, .nu = 0.3, .sigma_y = 1e15, .E_t = 1.15e9}),
      1e-6);
}

TEST(MaterialsEnergy, ElasticClosedCycleReturnsAllEnergy) {
  // Hyperelastic: after any closed path, the stress and stored energy are those of the start.
  const MooneyRivlinLaw law(
      {.density = 1040, .nu = 0.49, .C10 = 6206, .C01 = 6206, .C20 = 3492, .C02 = 3492});
  MooneyRivlinLaw::State s{};
  Mat3 F_prev = Mat3::Identity();
  LawOutput out;
  for (int k = 1; k <= 40; ++k) {
    const real t = 2 * test::pi * k / 40;
    Mat3 F = Mat3::Identity();
    F(0, 1) = 0.4 * std::sin(t);
    F(2, 2) = 1 + 0.2 * std::sin(t);
    out = test::step(law, s, F, F_prev, 1e-5);
    F_prev = F;
  }
  EXPECT_LT(std::abs(out.stored_energy), 1e-9 * 6206);
  EXPECT_LT(test::max_abs(out.cauchy), 1e-9 * 6206);
}

} // namespace
} // namespace blunt
