// The fixed-sweep Jacobi eigen decomposition and the Hencky kinematics built on it
// (model/materials/symmetric_eigen3.hpp): against deformations of known stretches and axes, and
// the sweep count against the convergence it is chosen for.
#include "model/materials/scalar_ops.hpp"
#include "model/materials/symmetric_eigen3.hpp"
#include "tests/unit/test_materials_support.hpp"

#include <gtest/gtest.h>
#include <random>

namespace blunt {
namespace {

Full9<real> full9(const Mat3& F) {
  return {F(0, 0), F(0, 1), F(0, 2), F(1, 0), F(1, 1), F(1, 2), F(2, 0), F(2, 1), F(2, 2)};
}
Mat3 mat3(const Sym6T<real>& s) {
  Mat3 m;
  m << s[0], s[5], s[4], s[5], s[1], s[3], s[4], s[3], s[2];
  return m;
}
Mat3 mat3(const Full9<real>& f) {
  Mat3 m;
  m << f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8];
  return m;
}

// F = Q P diag(l) P^T: U = P diag(l) P^T, ln U = P diag(ln l) P^T, R = Q, to rounding, also
// where two or three stretches coincide (a closed-form solve loses half the digits there).
TEST(SymmetricEigen3, HenckyKinematicsOfRotatedStretchesToRounding) {
  const Mat3 Q = test::rotation(Vec3(1, -2, 0.5), 0.9), P = test::rotation(Vec3(0, 1, 1), 0.4);
  for (const Vec3& l : {Vec3(1.3, 0.8, 1.05), Vec3(1.2, 0.9, 0.9), Vec3(1, 1, 1),
                        Vec3(1.001, 1.001, 0.999), Vec3(3.0, 0.3, 1.1)}) {
    const Mat3 U = P * l.asDiagonal() * P.transpose();
    const HenckyKinematics9<ScalarOps> k = hencky_kinematics9<ScalarOps>(full9(Q * U));
    const Mat3 log_U = P * Vec3(l.array().log()).asDiagonal() * P.transpose();
    EXPECT_LT(test::max_abs(mat3(k.log_U) - log_U), 2e-15) << l.transpose();
    EXPECT_LT(test::max_abs(mat3(k.R) - Q), 2e-15) << l.transpose();
  }
}

// Four sweeps bring the off-diagonal to rounding on random right Cauchy-Green tensors of every
// kind the laws meet; three do not (so four is the least that serves, not a guess).
TEST(SymmetricEigen3, FourSweepsReachRoundingThreeDoNot) {
  std::mt19937 rng(5);
  std::normal_distribution<real> n(0, 1);
  real worst3 = 0, worst4 = 0, worst_reconstruction = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Mat3 F;
    if (trial % 2 == 0) { // F = I + N(0, 0.5)
      for (int i = 0; i < 9; ++i)
        F(i / 3, i % 3) = (i % 4 == 0 ? 1.0 : 0.0) + 0.5 * n(rng);
      if (F.determinant() < 0.05) continue;
    } else { // a rotated stretch of e^N(0, 1) along random axes
      const Mat3 P = test::rotation(Vec3(n(rng), n(rng), n(rng)), n(rng));
      F = P * Vec3(std::exp(n(rng)), std::exp(n(rng)), std::exp(n(rng))).asDiagonal() *
          P.transpose();
    }
    const Mat3 C = F.transpose() * F;
    const Sym6T<real> c{C(0, 0), C(1, 1), C(2, 2), C(1, 2), C(0, 2), C(0, 1)};
    for (const int sweeps : {3, 4}) {
      const SymmetricEigen3<ScalarOps> e = symmetric_eigen3<ScalarOps>(c, sweeps);
      const Mat3 V = mat3(e.vector);
      const Mat3 D = V.transpose() * C * V;
      const real off = std::sqrt(D(0, 1) * D(0, 1) + D(0, 2) * D(0, 2) + D(1, 2) * D(1, 2));
      (sweeps == 3 ? worst3 : worst4) = std::max(sweeps == 3 ? worst3 : worst4, off / C.norm());
      if (sweeps == 4) {
        const Mat3 rebuilt =
            V * Vec3(e.value[0], e.value[1], e.value[2]).asDiagonal() * V.transpose();
        worst_reconstruction =
            std::max(worst_reconstruction, test::max_abs(rebuilt - C) / C.norm());
        EXPECT_LT(test::max_abs(V.transpose() * V - Mat3::Identity()), 1e-14);
      }
    }
  }
  EXPECT_LT(worst4, 2e-15);
  EXPECT_LT(worst_reconstruction, 5e-15);
  EXPECT_GT(worst3, 1e-9);
  EXPECT_EQ(kJacobiSweeps, 4);
}

} // namespace
} // namespace blunt
