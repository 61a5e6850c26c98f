// Penalty contact, node to face, both ways (LS-DYNA *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE):
// every surface node of one part that lies behind a face of the other part, by less than the
// face's depth limit, is pushed out along the face normal with force k d and pulls the face's
// nodes back with the opposite force, shared by the foot point's barycentric weights - so the
// two sides' forces are equal and opposite by construction. k is the pair's penalty_scale times
// M A^2 / V of the deformable side (the smaller of the two when both deform), and with soft =
// true at least 0.5 soft_scale m* / dt^2 (LS-DYNA SOFT=1), which holds soft tissue against
// stiff or rigid parts without a tiny step.
#pragma once

#include "model/data/state.hpp"

namespace blunt {

ContactState initial_contact_state(const Model& m);

// Contact forces at the current positions into s.f_contact (the last ones move to
// s.f_contact_prev) and the energy they took over the step dt just made with velocities s.v.
// search_contacts, then apply_contact_forces.
void compute_contact_forces(const Model& m, SolverState& s, real dt);

// The broad phase of every pair whose surfaces have moved past its search margin since its last
// search (the lists of candidate faces per surface node).
void search_contacts(const Model& m, SolverState& s);
// The same for pair p alone.
void search_contact_pair(const Model& m, SolverState& s, size_t p);

// The narrow phase over the current candidate lists: nearest face, penalty and friction forces,
// scattered in a fixed order, and the contact work.
void apply_contact_forces(const Model& m, SolverState& s, real dt);

// After erosion: the surfaces of parts that lost elements are extracted again, so that the
// faces erosion exposed take part in contact from the next step on.
void refresh_contact_surfaces(const Model& m, SolverState& s);

} // namespace blunt
