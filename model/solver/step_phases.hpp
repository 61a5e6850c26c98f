// The phases of one central-difference step, each a plain function over (Model, SolverState).
// run_model (explicit_solver.cpp) calls them in the order of docs/time_loop.md; benchmarks
// call them directly.
#pragma once

#include "model/solver/element_forces.hpp"
#include "model/solver/phase_clock.hpp"

namespace blunt {

SolverState initial_state(const Model& m);

// Element forces of every block into the corner slots, then the fixed-order gather per node.
// Also books the internal work of the step that brought the nodes here (trapezoid rule).
// With a clock, books the element loop on `elements` and the gather on `gather_update`.
ElementPassResult compute_internal_forces(const Model& m, SolverState& s,
                                          const ElementPassSettings& settings,
                                          PhaseClock* clock = nullptr);

// Removes the mass of elements that failed in the last pass from their nodes, booking the mass
// and kinetic energy that leave the model.
void erode_failed_elements(const Model& m, SolverState& s);

// v(n+1/2) = v(n-1/2) + dt_v * f(n)/m (+ gravity) for deformable nodes, rigid-body momenta, then
// the constraints, whose reactions are the forces that turn the free velocity into the imposed one.
// dt_v = dt_before + dt_after: half the previous step plus half the coming one.
void update_velocities(const Model& m, real dt_before, real dt_after, SolverState& s);

// x(n+1) = x(n) + dt v(n+1/2); rigid bodies move as bodies.
void update_positions(const Model& m, real dt, SolverState& s);

} // namespace blunt
