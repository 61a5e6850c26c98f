// The node stages of build_model: initial velocities, and the constraints (fixes, then
// prescribed velocities) with their velocity at t = 0.
#pragma once

#include "model/build/node_selection.hpp"

namespace blunt {

// Sets m.v0 of the selected nodes (rigid-body nodes keep their body's velocity).
void apply_initial_velocities(const Case& c, const NodeSelector& selector, Model& m);

// Appends a NodeConstraint per [[fix]] and [[prescribed_velocity]], in that order; a constraint
// on a rigid part's node is an InputError.
void add_constraints(const Case& c, const NodeSelector& selector, Model& m);

} // namespace blunt
