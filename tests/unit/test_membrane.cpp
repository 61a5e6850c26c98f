// The membrane triangle (incompressible neo-Hookean sheet): uniaxial stretch with a free width
// against the plane-stress closed form, forces as the exact derivative of the stored energy,
// rigid motions carry no force.
#include "model/elements/membrane_triangle.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace blunt {
namespace {

constexpr real mu = 1e6, t0 = 2e-4, L = 0.01, H = 0.008;

// A right triangle in a tilted plane: local axes u = (1, 1, 0)/sqrt2, w = z.
const Vec3 u = Vec3(1, 1, 0).normalized(), w = Vec3::UnitZ();
std::array<Vec3, 3> placed(real lx, real ly) {
  return {Vec3::Zero(), Vec3(lx * L * u), Vec3(ly * H * w)};
}

TEST(MembraneTriangle, UniaxialStretchWithFreeWidthMatchesPlaneStress) {
  const auto X = placed(1, 1);
  const membrane::Reference r = membrane::reference(X[0], X[1], X[2]);
  EXPECT_NEAR(r.area, 0.5 * L * H, 1e-18);
  for (const real l : {0.8, 1.1, 1.5, 2.0}) {
    // incompressible sheet, uniaxial in-plane stress: width stretch l^(-1/2) makes S22 = 0
    const membrane::Response out = membrane::neo_hookean(placed(l, 1 / std::sqrt(l)), r, mu, t0);
    // node 1 carries the traction of the edge x = L: f = -(H t0 / 2) P11 u, P11 = mu (l - l^-2)
    const real P11 = mu * (l - 1 / (l * l));
    EXPECT_NEAR(out.force[1].dot(u), -0.5 * H * t0 * P11, 1e-9 * H * t0 * mu) << "stretch " << l;
    EXPECT_NEAR(out.force[2].norm(), 0, 1e-9 * H * t0 * mu) << "stretch " << l; // S22 = 0
    // W = mu/2 (l^2 + 2/l - 3), the 3-D incompressible neo-Hookean energy in uniaxial tension
    EXPECT_NEAR(out.energy, r.area * t0 * 0.5 * mu * (l * l + 2 / l - 3), 1e-9 * r.area * t0 * mu);
    EXPECT_NEAR(out.max_strain, std::max(l, 1 / std::sqrt(l)) - 1, 1e-12);
    EXPECT_LT((out.force[0] + out.force[1] + out.force[2]).norm(), 1e-12 * H * t0 * mu);
  }
}

// Small strain: the sheet is a linear plane-stress membrane with E = 3 mu and nu = 1/2.
// Stretched by eps with its width held (a patch between grips): N11 = E t eps / (1 - nu^2),
// N22 = nu E t eps / (1 - nu^2); stretched equally both ways (an inflated sphere): N = E t eps
// / (1 - nu), N the membrane force per unit length (Timoshenko & Woinowsky-Krieger 1959).
TEST(MembraneTriangle, SmallStrainPatchCarriesTheLinearMembraneForces) {
  const auto X = placed(1, 1);
  const membrane::Reference r = membrane::reference(X[0], X[1], X[2]);
  const real E = 3 * mu, nu = 0.5, eps = 1e-5;
  const real tol = 1e-4; // relative: the neo-Hookean terms of order eps
  // width held: node 1 carries the edge x = L (length H), node 2 the edge y = H (length L)
  const membrane::Response held = membrane::neo_hookean(placed(1 + eps, 1), r, mu, t0);
  const real N11 = E * t0 * eps / (1 - nu * nu), N22 = nu * N11;
  EXPECT_NEAR(-held.force[1].dot(u), 0.5 * H * N11, tol * 0.5 * H * N11);
  EXPECT_NEAR(-held.force[2].dot(w), 0.5 * L * N22, tol * 0.5 * L * N22);
  const membrane::Response both = membrane::neo_hookean(placed(1 + eps, 1 + eps), r, mu, t0);
  const real N = E * t0 * eps / (1 - nu);
  EXPECT_NEAR(-both.force[1].dot(u), 0.5 * H * N, tol * 0.5 * H * N);
  EXPECT_NEAR(-both.force[2].dot(w), 0.5 * L * N, tol * 0.5 * L * N);
  // stored energy: N eps / 2 per unit area, both ways N11 eps / 2 + 0 for the held width
  EXPECT_NEAR(held.energy, r.area * 0.5 * N11 * eps, 1e-4 * r.area * 0.5 * N11 * eps);
  EXPECT_NEAR(both.energy, r.area * N * eps, 1e-4 * r.area * N * eps);
}

TEST(MembraneTriangle, ForcesAreMinusTheEnergyGradient) {
  const auto X = placed(1, 1);
  const membrane::Reference r = membrane::reference(X[0], X[1], X[2]);
  std::array<Vec3, 3> x{Vec3(0.001, -0.0005, 0.0002), Vec3(0.012, 0.009, 0.001),
                        Vec3(-0.001, 0.002, 0.0095)};
  const membrane::Response out = membrane::neo_hookean(x, r, mu, t0);
  for (int a = 0; a < 3; ++a)
    for (int d = 0; d < 3; ++d) {
      const real h = 1e-8;
      auto xp = x, xm = x;
      xp[a][d] += h;
      xm[a][d] -= h;
      const real dE = (membrane::neo_hookean(xp, r, mu, t0).energy -
                       membrane::neo_hookean(xm, r, mu, t0).energy) /
                      (2 * h);
      EXPECT_NEAR(out.force[a][d], -dE, 1e-5 * mu * t0 * L) << "node " << a << " dir " << d;
    }
}

TEST(MembraneTriangle, RigidMotionCarriesNoForce) {
  const auto X = placed(1, 1);
  const membrane::Reference r = membrane::reference(X[0], X[1], X[2]);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(0.3, -1, 2).normalized()).toRotationMatrix();
  std::array<Vec3, 3> x;
  for (int a = 0; a < 3; ++a)
    x[a] = R * X[a] + Vec3(0.1, -0.2, 0.3);
  const membrane::Response out = membrane::neo_hookean(x, r, mu, t0);
  for (int a = 0; a < 3; ++a)
    EXPECT_LT(out.force[a].norm(), 1e-9 * mu * t0 * L);
  EXPECT_NEAR(out.energy, 0, 1e-12 * mu * t0 * L * H);
}

} // namespace
} // namespace blunt
