// Phase 2, second part: the perfusion volumes and the capsules (model/data/surface_effects.hpp)
// write their nodal forces into their corner slots, which the node gather then sums with the
// tetrahedra's in its fixed order. Each runs serially over its faces in their fixed order (a
// volume needs its enclosed volume, a sum over all faces, before any force), so the result does
// not depend on the thread count.
#pragma once

#include "model/data/state.hpp"

namespace blunt {

// Sizes the volume and membrane states of `s` for the model (called by initial_state).
void initial_surface_states(const Model& m, SolverState& s);

// Forces of every volume and capsule at the current positions into their corner slots; capsule
// triangles past their failure strain erode here (their mass and stored energy are booked).
// Returns a bound of the squared highest frequency, omega^2 in 1/s^2, that they add to the
// model (0 when there are none): the stable step becomes 1 / sqrt(1 / dt_elements^2 + omega^2/4).
real compute_surface_forces(const Model& m, SolverState& s);

// The stable step of the element pass with the surface effects' omega^2 added.
real combined_stable_dt(real element_dt, real omega2);

} // namespace blunt
