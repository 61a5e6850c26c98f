// Overlaps at the start of a run: surface nodes of one part that lie inside a tetrahedron of the
// other, each with the shortest move that brings it back onto the other part's surface.
#pragma once

#include "model/contact/contact_surface.hpp"

#include <vector>

namespace blunt {

struct Penetration {
  index_t node = -1;
  real depth = 0;           // distance to the master surface, m
  Vec3 push = Vec3::Zero(); // displacement onto the nearest point of that surface
};

// Nodes of `slave` inside a tetrahedron of `master` (on its faces included, so that a node on a
// face between two tetrahedra counts) and deeper than `min_depth` below master's surface;
// nodes the two parts share are not penetrations. Ascending by node.
std::vector<Penetration> find_penetrations(const ContactSurface& slave,
                                           const ContactSurface& master, const std::vector<Vec3>& x,
                                           real min_depth);

} // namespace blunt
