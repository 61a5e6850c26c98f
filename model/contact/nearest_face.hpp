// The master face a slave node is in contact with: the nearest of its candidate faces (true
// point-triangle distance, LS-DYNA's closest-segment rule), and where several are equally near
// (the nearest point is on their common edge or vertex) the one the node is most in front of,
// which is exact at convex edges. Shared by the penalty and the kinematic contact.
#pragma once

#include "model/contact/closest_point.hpp"
#include "model/data/contact_state.hpp"

#include <cmath>
#include <limits>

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
// those whose projection `accept` refuses.
template <class Accept = AnyFace>
NearestFace nearest_face(const Vec3& p, index_t node, index_t k, const CandidateLists& candidates,
                         const ContactSurface& master, const std::vector<Vec3>& x,
                         Accept accept = {}) {
  NearestFace best;
  real nearest = std::numeric_limits<real>::infinity();
  for (index_t c = candidates.offsets[k]; c < candidates.offsets[k + 1]; ++c) {
    const index_t f = candidates.faces[c];
    const auto& face = master.faces[f];
    if (face[0] == node || face[1] == node || face[2] == node) continue;
    const Vec3 &xa = x[face[0]], &xb = x[face[1]], &xc = x[face[2]];
    const real distance = (closest_point_on_triangle(p, xa, xb, xc) - p).norm();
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
