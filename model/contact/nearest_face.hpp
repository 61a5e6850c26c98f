// The master face a slave node is in contact with: the nearest of its candidate faces (true
// point-triangle distance, LS-DYNA's closest-segment rule), and where several are equally near
// (the nearest point is on their common edge or vertex) the one the node is most in front of,
// which is exact at convex edges. Shared by the penalty and the kinematic contact.
#pragma once

#include "model/contact/closest_point.hpp"
#include "model/data/contact_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace blunt {

struct NearestFace {
  index_t face = -1; // -1: no candidate face
  TriangleProjection projection;
  real depth() const { return -projection.signed_distance; } // > 0: behind the face
};

struct AnyFace {
  bool operator()(const TriangleProjection&) const { return true; }
};

// Node `node` at position p, slot k of the slave surface, against the faces of `master` at
// positions x. Faces that contain the node itself (bonded parts share nodes) are skipped, and
// those whose projection `accept` refuses. `hint`, when one of the candidates (the face that held
// the node at the last step), bounds the search: a face whose bounding sphere lies farther than
// the hint's distance cannot be nearest nor tie, and is passed over without its closest point;
// the face found is the same as without the hint.
template <class Accept = AnyFace>
NearestFace nearest_face(const Vec3& p, index_t node, index_t k, const CandidateLists& candidates,
                         const ContactSurface& master, const std::vector<Vec3>& x,
                         Accept accept = {}, index_t hint = -1) {
  const auto distance_to = [&](const std::array<index_t, 3>& face) {
    return (closest_point_on_triangle(p, x[face[0]], x[face[1]], x[face[2]]) - p).norm();
  };
  real bound = std::numeric_limits<real>::infinity();
  if constexpr (std::is_same_v<Accept, AnyFace>)
    if (hint >= 0)
      for (index_t c = candidates.offsets[k]; c < candidates.offsets[k + 1]; ++c)
        if (candidates.faces[c] == hint) {
          const auto& face = master.faces[hint];
          if (face[0] != node && face[1] != node && face[2] != node) bound = distance_to(face);
          break;
        }
  NearestFace best;
  real nearest = std::numeric_limits<real>::infinity();
  for (index_t c = candidates.offsets[k]; c < candidates.offsets[k + 1]; ++c) {
    const index_t f = candidates.faces[c];
    const auto& face = master.faces[f];
    if (face[0] == node || face[1] == node || face[2] == node) continue;
    const Vec3 &xa = x[face[0]], &xb = x[face[1]], &xc = x[face[2]];
    if (std::isfinite(bound)) {
      // |p - centre| - radius bounds the distance from below; the margins cover the tie
      // tolerance below and rounding (a node on a vertex of the bounding sphere).
      const Vec3 centre = (xa + xb + xc) / 3;
      const real radius = std::sqrt(std::max(
          {(xa - centre).squaredNorm(), (xb - centre).squaredNorm(), (xc - centre).squaredNorm()}));
      if ((p - centre).norm() - radius > bound * (1 + 1e-8) + 1e-12 * radius) continue;
    }
    const real distance = distance_to(face);
    const bool tie = best.face >= 0 && std::abs(distance - nearest) <= 1e-9 * nearest;
    if (distance > nearest && !tie) continue;
    const TriangleProjection t = project_onto_triangle(p, xa, xb, xc);
    if (tie && t.signed_distance <= best.projection.signed_distance) continue;
    if (!accept(t)) continue;
    nearest = std::min(nearest, distance);
    best.projection = t;
    best.face = f;
  }
  return best;
}

} // namespace blunt
