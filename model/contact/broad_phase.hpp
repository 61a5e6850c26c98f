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

} // namespace blunt
