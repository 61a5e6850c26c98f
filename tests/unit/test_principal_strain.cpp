// Principal log strains (the implementation injury/ shares with the solver) against closed
// forms: uniaxial stretch, simple shear, rigid rotations; and the per-tet strain of a frame.
#include "injury/principal_strain.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace blunt {
namespace {

Mat3 rotation(real angle, const Vec3& axis) {
  return Eigen::AngleAxis<real>(angle, axis.normalized()).toRotationMatrix();
}

Mat3 simple_shear(real gamma) {
  Mat3 F = Mat3::Identity();
  F(0, 1) = gamma;
  return F;
}

TEST(PrincipalStrain, UniaxialStretch) {
  const Mat3 F = Vec3(1.3, 1.0, 1.0).asDiagonal();
  EXPECT_NEAR(max_principal_log_strain(F), std::log(1.3), 1e-12);
  const auto e = principal_log_strains(F);
  EXPECT_NEAR(e[1], 0.0, 1e-15);
  EXPECT_NEAR(e[2], 0.0, 1e-15);
}

TEST(PrincipalStrain, SortedLargestFirst) {
  const auto e = principal_log_strains(Vec3(0.8, 1.2, 1.1).asDiagonal());
  EXPECT_NEAR(e[0], std::log(1.2), 1e-14);
  EXPECT_NEAR(e[1], std::log(1.1), 1e-14);
  EXPECT_NEAR(e[2], std::log(0.8), 1e-14);
}

TEST(PrincipalStrain, SuperposedRotationChangesNothing) {
  const Mat3 F = Vec3(1.3, 0.9, 1.05).asDiagonal() * simple_shear(0.2);
  const Mat3 R = rotation(0.7, Vec3(1, -2, 0.5));
  const auto e = principal_log_strains(F);
  const auto spatial = principal_log_strains(R * F);  // rotate the current configuration
  const auto material = principal_log_strains(F * R); // rotate the reference configuration
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(spatial[i], e[i], 1e-12);
    EXPECT_NEAR(material[i], e[i], 1e-12);
  }
}

TEST(PrincipalStrain, RigidRotationIsStrainFree) {
  for (real e : principal_log_strains(rotation(2.0, Vec3(0.3, 0.4, 1.0))))
    EXPECT_NEAR(e, 0.0, 1e-15);
}

TEST(PrincipalStrain, SimpleShearMatchesClosedForm) {
  for (real gamma : {0.1, 0.5, 2.0}) {
    const real lambda = gamma / 2 + std::sqrt(1 + gamma * gamma / 4);
    const auto e = principal_log_strains(simple_shear(gamma));
    EXPECT_NEAR(e[0], std::log(lambda), 1e-13) << "gamma " << gamma;
    EXPECT_NEAR(e[1], 0.0, 1e-13) << "gamma " << gamma;               // out-of-plane direction
    EXPECT_NEAR(e[2], -std::log(lambda), 1e-13) << "gamma " << gamma; // isochoric: 1/lambda
  }
}

TEST(PrincipalStrain, SmallStrainIsAccurate) {
  // An elastic-wave-sized strain; the reference uses the stretch F actually holds (1 + 1e-6 is
  // not a double), and F(0,0) - 1 is exact (Sterbenz).
  const Mat3 F = Vec3(1 + 1e-6, 1, 1).asDiagonal();
  const real exact = std::log1p(F(0, 0) - 1);
  EXPECT_NEAR(max_principal_log_strain(F), exact, 1e-9 * exact);
}

TEST(PrincipalStrain, PerTetFromFramePositions) {
  // Two tets stretched 1.3 along x and then rigidly rotated; the second tet's nodes are in a
  // different order, which must not matter.
  FrameTopology topo;
  topo.reference_positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  topo.tets = {{0, 1, 2, 3}, {2, 1, 4, 3}};
  topo.tet_part = {0, 0};
  const Mat3 R = rotation(1.1, Vec3(0.2, 1, -0.4));
  const Mat3 F = R * Vec3(1.3, 1, 1).asDiagonal();
  Frame frame;
  for (const Vec3& X : topo.reference_positions)
    frame.positions.push_back(F * X + Vec3(5, 0, 0));
  const auto strain = max_principal_strain_per_tet(topo, frame);
  ASSERT_EQ(strain.size(), 2u);
  EXPECT_NEAR(strain[0], std::log(1.3), 1e-12);
  EXPECT_NEAR(strain[1], std::log(1.3), 1e-12);

  frame.positions.pop_back();
  EXPECT_THROW(max_principal_strain_per_tet(topo, frame), std::invalid_argument);
}

} // namespace
} // namespace blunt
