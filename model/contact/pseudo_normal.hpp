// Inside or outside a closed triangle surface, near its edges and vertices too: the angle-
// weighted pseudo-normal test (Baerentzen & Aanaes, IEEE TVCG 11 (2005) 243). At the closest
// point c of the surface to p, N is the face's normal inside a face, the sum of the two faces'
// normals on an edge, and the sum of the faces' normals weighted by their angles at a vertex;
// p is inside when (p - c) . N < 0. The nearest face's own normal gets this wrong where the
// surface is concave: a point behind one face of a concave edge and in front of the other is
// inside.
#pragma once

#include "model/data/contact_surface.hpp"

#include <array>
#include <vector>

namespace blunt {

struct SurfacePoint {
  Vec3 point = Vec3::Zero();     // the closest point of the face
  std::array<real, 3> weights{}; // its barycentric coordinates on the face
  Vec3 pseudo_normal = Vec3::Zero();
  bool inside(const Vec3& p) const { return (p - point).dot(pseudo_normal) < 0; }
};

// The closest point to p of face `face` (the surface's nearest face to p) and its pseudo-normal,
// at positions x (the surface's fans, index_surface_topology, give the faces around a vertex).
SurfacePoint closest_surface_point(const Vec3& p, index_t face, const ContactSurface& surface,
                                   const std::vector<Vec3>& x);

} // namespace blunt
