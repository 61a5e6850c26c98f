// Extraction of a part's contact surface and its penalty data (the struct is in
// model/data/contact_surface.hpp).
#pragma once

#include "model/data/contact_state.hpp"

#include <array>
#include <vector>

namespace blunt {

// Fills faces, face_tet and nodes from tets, keeping only tets with alive[t] != 0 (all when
// alive is empty). `tet_alive` is indexed like tets. Deterministic: faces come in the order of
// their sorted node triples.
void extract_boundary(ContactSurface& s, const std::vector<unsigned char>& tet_alive);

// face_slots and the fans (fan_offsets, fan_faces: each slot's faces, ascending) from faces and
// nodes; extract_boundary ends with it.
void index_surface_topology(ContactSurface& s);

// Fills the penalty data from positions x (reference or current).
void compute_penalty_data(ContactSurface& s, const std::vector<Vec3>& x,
                          const std::vector<unsigned char>& tet_alive);

// The penalty stiffness at positions x: face_stiffness and node_stiffness times the square of
// the ratio of the current to the reference area (of the face; of the node's third of its
// faces). A crushed organ's contact area grows (2.5 times for a liver under a plate), and with
// it the force a given penetration must carry; the tissue is nearly incompressible, so the
// volume in M A^2 / V stays the reference one.
void current_stiffness(const ContactSurface& s, const std::vector<Vec3>& x, CurrentStiffness& k);

} // namespace blunt
