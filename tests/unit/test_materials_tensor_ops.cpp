// The small tensor helpers the laws are built on: the fast inverse cube root, the invariant
// eigenvalue bound, and the symmetric (Sym6) products (the Hencky polar decomposition:
// test_symmetric_eigen3.cpp).
#include "model/materials/tensor_ops.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <random>

namespace blunt {
namespace {

TEST(MaterialsTensorOps, InverseCubeRootMatchesCbrtOnBothBranches) {
  real worst = 0;
  for (real J = 1e-6; J < 1e6; J *= 1.0007)
    worst = std::max(worst, std::abs(inverse_cube_root(J) * std::cbrt(J) - 1));
  for (real J = 0.85; J < 1.15; J += 1e-5)
    worst = std::max(worst, std::abs(inverse_cube_root(J) * std::cbrt(J) - 1));
  EXPECT_LT(worst, 2e-15);
  EXPECT_NEAR(isochoric_factor(8.0), 0.25, 1e-16);
  EXPECT_EQ(inverse_cube_root(1.0), 1.0);
}

TEST(MaterialsTensorOps, EigenvalueBoundIsAnInvariantUpperBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<real> u(-0.6, 0.6);
  for (int t = 0; t < 500; ++t) {
    Mat3 F;
    for (int i = 0; i < 9; ++i)
      F(i / 3, i % 3) = (i % 4 == 0 ? 1 : 0) + u(rng);
    if (F.determinant() <= 0.05) continue;
    const Mat3 b = F * F.transpose();
    const real lmax = Eigen::SelfAdjointEigenSolver<Mat3>(b).eigenvalues().maxCoeff();
    EXPECT_GE(max_eigenvalue_bound(b), lmax * (1 - 1e-14));
    const Mat3 Q = test::rotation(Vec3(u(rng), u(rng), 1), 2.0);
    EXPECT_NEAR(max_eigenvalue_bound(Q * b * Q.transpose()), max_eigenvalue_bound(b), 1e-12);
  }
  // equality when two eigenvalues coincide (uniaxial stretch), and at the identity
  EXPECT_NEAR(max_eigenvalue_bound(Vec3(4, 0.5, 0.5).asDiagonal()), 4, 1e-14);
  EXPECT_NEAR(max_eigenvalue_bound(Mat3::Identity()), 1, 1e-15);
}

TEST(MaterialsTensorOps, Sym6ProductsMatchFullMatrices) {
  Mat3 F;
  F << 1.2, -0.3, 0.1, 0.25, 0.9, -0.2, 0.05, 0.4, 1.1;
  const Mat3 b = F * F.transpose(), C = F.transpose() * F;
  EXPECT_LT(test::max_abs(to_mat3(left_cauchy_green(F)) - b), 1e-15);
  EXPECT_LT(test::max_abs(to_mat3(right_cauchy_green(F)) - C), 1e-15);
  EXPECT_LT(test::max_abs(to_mat3(square(to_sym6(b))) - b * b), 1e-14);
  EXPECT_NEAR(ddot(to_sym6(b), to_sym6(C)), ddot(b, C), 1e-14);
  EXPECT_NEAR(trace(to_sym6(b)), b.trace(), 1e-15);
  Mat3 out;
  assign_scaled_deviator_plus_pressure(to_sym6(b), 2.5, -3.0, out);
  EXPECT_LT(test::max_abs(out - (2.5 * deviator(b) - 3.0 * Mat3::Identity())), 1e-14);
}

} // namespace
} // namespace blunt
