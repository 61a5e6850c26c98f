// Linear 4-node tetrahedron: reference shape-function gradients, deformation gradient,
// characteristic length. Total Lagrangian: F = sum_a x_a (x) dN_a/dX, internal force
// f_a = -V0 * P * dN_a/dX with P = J sigma F^-T (first Piola-Kirchhoff stress).
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <cmath>

namespace blunt::tet4 {

// The face opposite each node (face f leaves out node f), its corners counter-clockwise seen
// from outside a positively oriented tet (signed_volume > 0): the normal (b - a) x (c - a)
// points away from the node left out. The one face table of the project: contact surfaces,
// rendered surfaces, the torso's part boundaries and the sliver check all take theirs from it.
inline constexpr std::array<std::array<int, 3>, 4> outward_faces{
    {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

inline real signed_volume(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3) {
  return (x1 - x0).dot((x2 - x0).cross(x3 - x0)) / 6;
}

// Gradients of N1, N2, N3 with respect to the reference coordinates; the gradient of N0 is
// minus their sum, so three vectors describe the element (and 24 bytes per element are saved in
// the hot loop).
using ShapeGradients = std::array<Vec3, 3>;

inline ShapeGradients shape_gradients(const std::array<Vec3, 4>& X) {
  Mat3 edges;
  edges.col(0) = X[1] - X[0];
  edges.col(1) = X[2] - X[0];
  edges.col(2) = X[3] - X[0];
  const Mat3 inv = edges.inverse(); // rows: gradients of N1, N2, N3
  return {inv.row(0).transpose(), inv.row(1).transpose(), inv.row(2).transpose()};
}

// sum_a u_a (x) grad N_a = sum_{a=1..3} (u_a - u_0) (x) grad N_a, written out: inside the large
// element kernel g++ stops inlining Eigen's small products.
[[gnu::always_inline]] inline Mat3 nodal_gradient(const std::array<Vec3, 4>& u,
                                                  const ShapeGradients& g) {
  const Vec3 d1 = u[1] - u[0], d2 = u[2] - u[0], d3 = u[3] - u[0];
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m(i, j) = d1[i] * g[0][j] + d2[i] * g[1][j] + d3[i] * g[2][j];
  return m;
}

// A v, written out for the same reason.
[[gnu::always_inline]] inline Vec3 mul(const Mat3& A, const Vec3& v) {
  return Vec3(A(0, 0) * v[0] + A(0, 1) * v[1] + A(0, 2) * v[2],
              A(1, 0) * v[0] + A(1, 1) * v[1] + A(1, 2) * v[2],
              A(2, 0) * v[0] + A(2, 1) * v[1] + A(2, 2) * v[2]);
}

// Cofactor matrix J F^-T, without the division of an inverse.
[[gnu::always_inline]] inline Mat3 cofactor(const Mat3& F) {
  Mat3 c;
  c(0, 0) = F(1, 1) * F(2, 2) - F(1, 2) * F(2, 1);
  c(0, 1) = F(1, 2) * F(2, 0) - F(1, 0) * F(2, 2);
  c(0, 2) = F(1, 0) * F(2, 1) - F(1, 1) * F(2, 0);
  c(1, 0) = F(0, 2) * F(2, 1) - F(0, 1) * F(2, 2);
  c(1, 1) = F(0, 0) * F(2, 2) - F(0, 2) * F(2, 0);
  c(1, 2) = F(0, 1) * F(2, 0) - F(0, 0) * F(2, 1);
  c(2, 0) = F(0, 1) * F(1, 2) - F(0, 2) * F(1, 1);
  c(2, 1) = F(0, 2) * F(1, 0) - F(0, 0) * F(1, 2);
  c(2, 2) = F(0, 0) * F(1, 1) - F(0, 1) * F(1, 0);
  return c;
}

// Smallest altitude, the characteristic length LS-DYNA uses for tetrahedra: 3 V / max face area.
inline real min_altitude(const std::array<Vec3, 4>& x, real volume) {
  const Vec3 e01 = x[1] - x[0], e02 = x[2] - x[0], e03 = x[3] - x[0];
  const Vec3 e12 = x[2] - x[1], e13 = x[3] - x[1];
  const real a0 = e12.cross(e13).squaredNorm(); // face opposite node 0
  const real a1 = e02.cross(e03).squaredNorm();
  const real a2 = e01.cross(e03).squaredNorm();
  const real a3 = e01.cross(e02).squaredNorm();
  const real max_area = 0.5 * std::sqrt(std::max(std::max(a0, a1), std::max(a2, a3)));
  return 3 * volume / max_area;
}

} // namespace blunt::tet4
