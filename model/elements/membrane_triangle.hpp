// A three-node membrane triangle (constant strain, total Lagrangian) with an incompressible
// neo-Hookean sheet: the capsule element (Glisson's or the renal capsule, seed 000).
//
// Kinematics: in the triangle's reference plane (orthonormal axes e1, e2) the linear shape
// functions have constant gradients G_a (2-vectors, sum_a G_a = 0), and the 3 x 2 surface
// deformation gradient is F = sum_a x_a G_a^T; C = F^T F (2 x 2).
// Law (plane stress, incompressible: the thickness stretch is lambda3 = 1 / sqrt(det C); Holzapfel
// 2000, sec. 6.5, the membrane form of the neo-Hookean solid; Green & Adkins 1970):
//   W = mu/2 (tr C + 1/det C - 3)   per reference volume,  E = 3 mu at small strain
//   S = 2 dW/dC = mu (I - C^-1 / det C)   (second Piola-Kirchhoff, in-plane)
// Nodal forces: f_a = -A0 t0 F S G_a (the derivative of -A0 t0 W with respect to x_a). The
// sheet keeps its volume (J = 1), so its in-plane Cauchy stress is sigma = F S F^T.
// Under equibiaxial stretch lambda: sigma = mu (lambda^2 - lambda^-4), t = t0 / lambda^2.
// Under uniaxial stretch with free width: P11 = mu (lambda - lambda^-2), width stretch
// lambda^-1/2.
#pragma once

#include "model/core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace blunt::membrane {

using Vec2 = Eigen::Matrix<real, 2, 1>;

struct Reference {
  std::array<Vec2, 3> G{}; // reference in-plane gradients of the shape functions, 1/m
  real area = 0;           // m^2
  real min_altitude = 0;   // m
};

// The reference data of triangle X0, X1, X2; area 0 for a degenerate one.
inline Reference reference(const Vec3& X0, const Vec3& X1, const Vec3& X2) {
  Reference r;
  const Vec3 a = X1 - X0, b = X2 - X0;
  const Vec3 n = a.cross(b);
  const real twice_area = n.norm();
  if (!(twice_area > 0)) return r;
  const Vec3 e1 = a.normalized(), e2 = n.normalized().cross(e1);
  // local coordinates: node 0 at the origin, node 1 on e1
  const Vec2 p1(a.dot(e1), 0), p2(b.dot(e1), b.dot(e2));
  const real inv = 1 / twice_area; // p1.x * p2.y = 2 A
  r.G[0] = Vec2(p1.y() - p2.y(), p2.x() - p1.x()) * inv;
  r.G[1] = Vec2(p2.y(), -p2.x()) * inv;
  r.G[2] = Vec2(-p1.y(), p1.x()) * inv;
  r.area = 0.5 * twice_area;
  const real longest = std::max({a.norm(), b.norm(), (X2 - X1).norm()});
  r.min_altitude = twice_area / longest;
  return r;
}

struct Response {
  std::array<Vec3, 3> force{};     // N, on each node
  real energy = 0;                 // stored, J
  real max_strain = 0;             // largest principal engineering strain, lambda_max - 1
  std::array<real, 3> stiffness{}; // bound of each node's row of the stiffness, N/m
};

// The triangle's response at positions x: forces, stored energy, principal strain and a bound
// of its stiffness rows (for the stable step: Gershgorin, with the tangent modulus of the law
// bounded by mu (4 s + 1), s the largest ratio of current to reference stiffness of the sheet
// from stretching, lambda_max^2, and from thinning, lambda_max^2 / (det C lambda_min^4), and a
// factor 2 for the 3 x 3 blocks).
inline Response neo_hookean(const std::array<Vec3, 3>& x, const Reference& r, real mu, real t0) {
  Response out;
  Eigen::Matrix<real, 3, 2> F =
      x[0] * r.G[0].transpose() + x[1] * r.G[1].transpose() + x[2] * r.G[2].transpose();
  const real c11 = F.col(0).squaredNorm(), c22 = F.col(1).squaredNorm();
  const real c12 = F.col(0).dot(F.col(1));
  const real det = c11 * c22 - c12 * c12;
  if (!(det > 0)) { // collapsed to a line: no membrane stress can be defined
    out.max_strain = std::numeric_limits<real>::infinity();
    return out;
  }
  const real inv_det2 = 1 / (det * det); // C^-1 / det C = adj(C) / det^2
  Eigen::Matrix<real, 2, 2> S;
  S << mu * (1 - c22 * inv_det2), mu * c12 * inv_det2, mu * c12 * inv_det2,
      mu * (1 - c11 * inv_det2);
  const real w = r.area * t0;
  const Eigen::Matrix<real, 3, 2> P = F * S;
  for (int a = 0; a < 3; ++a)
    out.force[a] = -w * (P * r.G[a]);
  out.energy = w * 0.5 * mu * (c11 + c22 + 1 / det - 3);
  const real half_tr = 0.5 * (c11 + c22);
  const real disc = std::sqrt(std::max(0.25 * (c11 - c22) * (c11 - c22) + c12 * c12, real(0)));
  const real l_max2 = half_tr + disc, l_min2 = std::max(half_tr - disc, real(1e-300));
  out.max_strain = std::sqrt(l_max2) - 1;
  const real s = std::max({real(1), l_max2, l_max2 / (det * l_min2 * l_min2)});
  const real sum_G = r.G[0].norm() + r.G[1].norm() + r.G[2].norm();
  for (int a = 0; a < 3; ++a)
    out.stiffness[a] = 2 * w * mu * (4 * s + 1) * r.G[a].norm() * sum_G;
  return out;
}

} // namespace blunt::membrane
