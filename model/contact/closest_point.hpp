// Projection of a point onto a triangle's plane, with barycentric coordinates: the geometric
// kernel of node-to-face contact (Belytschko, Liu & Moran, Nonlinear Finite Elements, 2nd ed.,
// sec. 10.3: the gap g = n . (x - x_c) of a slave node over its master segment).
#pragma once

#include "model/core/types.hpp"

#include <algorithm>
#include <array>

namespace blunt {

struct TriangleProjection {
  Vec3 normal = Vec3::Zero();    // unit normal (b - a) x (c - a) / |...|
  real signed_distance = 0;      // n . (p - a): negative behind the face
  std::array<real, 3> weights{}; // barycentric coordinates of the foot point (sum 1)
  real area = 0;                 // of the triangle
  real min_weight() const { return std::min({weights[0], weights[1], weights[2]}); }
};

inline TriangleProjection project_onto_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                                const Vec3& c) {
  TriangleProjection t;
  const Vec3 n = (b - a).cross(c - a);
  const real twice_area = n.norm();
  if (!(twice_area > 0)) return t; // degenerate face: weights stay 0, min_weight() rejects it
  t.normal = n / twice_area;
  t.area = 0.5 * twice_area;
  t.signed_distance = t.normal.dot(p - a);
  const Vec3 q = p - t.signed_distance * t.normal; // foot point in the plane
  t.weights[0] = (b - q).cross(c - q).dot(t.normal) / twice_area;
  t.weights[1] = (c - q).cross(a - q).dot(t.normal) / twice_area;
  t.weights[2] = 1 - t.weights[0] - t.weights[1];
  return t;
}

// Whether the foot point lies on the face, extended past its edges by a tenth of its size: only
// then is the distance behind the face's plane a penetration. A node beside a face, off its
// edges, can be behind that face's plane while centimetres from the face itself (at t = 0 on the
// coarse torso: 3.3-4.6 mm behind the plane, 10-16 mm from the face, barycentric weights
// -1.8 to 4.2), which is no contact. The tenth keeps nodes that have sunk in at a concave edge,
// whose foot points fall just outside both faces there.
inline constexpr real face_reach = 0.1;
inline bool over_face(const TriangleProjection& t) {
  return t.area > 0 && t.min_weight() >= -face_reach;
}

// Weights clipped to the triangle and renormalized: where a force on a foot point slightly
// outside the face (accepted by the extended-face tolerance) is shared among the face's nodes.
inline std::array<real, 3> clipped_weights(const std::array<real, 3>& w) {
  std::array<real, 3> c{std::max(w[0], 0.0), std::max(w[1], 0.0), std::max(w[2], 0.0)};
  const real sum = c[0] + c[1] + c[2];
  for (real& x : c)
    x /= sum;
  return c;
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, sec. 5.1.5).
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const real d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const real d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const real d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const real va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const real denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

} // namespace blunt
