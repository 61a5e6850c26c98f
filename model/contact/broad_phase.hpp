// Broad phase of node-to-face contact: which faces of a master surface each slave node could
// touch before the next search. A uniform grid over the slave nodes (sorted by cell, so the
// result does not depend on hashing or thread count); each master face's box, grown by the
// search margin and the face's depth limit, collects the slave nodes in the cells it covers.
// The lists stay valid until the nodes of the two surfaces have moved, together, more than the
// margin (LS-DYNA's bucket sort, redone on the same criterion).
#pragma once

#include "model/data/contact_state.hpp"

#include <vector>

namespace blunt {

CandidateLists find_candidates(const ContactSurface& slave, const ContactSurface& master,
                               const std::vector<Vec3>& x, real margin);

// Drops from each slave node's list the faces that cannot be its nearest (nearest_face.hpp)
// before the next search: until then the node and the faces move, together, by at most
// `margin`, so every distance changes by at most that much, and a face farther than the nearest
// by more than twice the margin stays farther. The nearest face found at any step is the same
// as with the full list, bit for bit; a liver in its cavity keeps some 4 of its 20 candidates.
// Only for contacts that look at the current positions (not the kinematic contact's predicted
// ones). Faces holding the node itself are dropped too (nearest_face skips them).
void keep_possible_nearest(CandidateLists& candidates, const ContactSurface& slave,
                           const ContactSurface& master, const std::vector<Vec3>& x, real margin);

// For the slave slots `slots` (in that order: the result is indexed by position in `slots`),
// the faces of their candidate lists no farther from the node than its nearest face plus
// `extra`, at positions x; faces holding the node are dropped. While the node and the faces
// then move, together, by at most extra / 2, the nearest face among these is the nearest of all.
CandidateLists faces_near_nearest(const CandidateLists& candidates,
                                  const std::vector<index_t>& slots, const ContactSurface& slave,
                                  const ContactSurface& master, const std::vector<Vec3>& x,
                                  real extra);

} // namespace blunt
