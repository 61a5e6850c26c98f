// Multi-rate explicit stepping (subcycling): the bins of elements and nodes by stable step.
//
// The scheme is the nodal partition of Belytschko, Yen & Mullen (1979, Comput. Methods Appl.
// Mech. Eng. 17/18:259) with power-of-two step ratios, as LS-DYNA bins its subcycled elements:
//   - an element's own bin is the largest L with 2^L h below its stable step (h: the fine step,
//     that of the smallest element);
//   - a node takes the smallest own bin of the elements around it, so that its step is below the
//     stable step of each of them, and updates its velocity every 2^L fine steps by the central
//     difference over its own interval;
//   - an element is evaluated at the rate of its fastest node; its slower nodes stand where
//     their velocity carries them between their own updates (every node moves every fine step
//     at its half-step velocity), which is the scheme's linear interpolation of the slow nodes;
//   - a slow node's force is the sum of its elements' forces at its own update times, when all
//     of them have just been evaluated.
// Each partition is then stable at its own step (Belytschko, Yen & Mullen 1979). Evaluating an
// element at its own rate instead, its forces held for its fast nodes between evaluations (an
// element partition), was tried and rejected: on the coarse torso punch it made 5.2 times fewer
// element updates, and created energy from 1.6 ms on (internal energy -1100 J at 2.4 ms, eaten
// by bulk viscosity, the balance still closing) until an element inverted; the held forces of
// soft elements on bone nodes alias the bone's fast motion (Daniel 1997 finds such schemes
// unstable at some step ratios).
// Nodes in contact or rigid, and those of perfusion volumes and capsules, take the fine step:
// their forces come from pairs evaluated every fine step. Held and driven nodes keep their own
// rate, their reaction taken over their own interval.
//
// The bins are renewed at the start of every cycle (2^(levels-1) fine steps), when every node is
// in step, from each element's stable step at that moment; an element whose step shrinks within
// a cycle is caught there (RunStatistics::subcycling.late_elements counts those found behind).
#pragma once

#include "model/data/state.hpp"

#include <limits>

namespace blunt {

// Above bin 0 an element must clear its bin's step by this factor: the bins hold for a cycle,
// and a compressing element's step shrinks within it (a 20 % margin is some 15 fine steps of an
// element compressing at 1 % per step).
inline constexpr real bin_headroom = 1.2;

// The largest bin L <= max_level whose step 2^L fine_dt an element's allowed step clears (with
// the headroom above bin 0); an eroded element (+inf) is put in max_level.
inline int own_bin(real allowed, real fine_dt, int max_level) {
  if (!(allowed < std::numeric_limits<real>::infinity())) return max_level;
  int level = 0;
  while (level < max_level && allowed >= bin_headroom * fine_dt * real(2 << level))
    ++level;
  return level;
}

// The nodes that take the fine step whatever their elements allow: rigid-body nodes,
// contact-surface nodes, perfusion-volume and capsule nodes.
std::vector<unsigned char> nodes_at_fine_rate(const Model& m, const SolverState& s);

// Bins every element and node from the elements' last stable steps (BlockState::stable_dt,
// all just evaluated) for a cycle of fine step `fine_dt`; `step_scale` turns an element's stable
// step into the step it allows (safety and assembled factors, as the single-rate step).
// Sets s.subcycle (levels, bins, chunks, cycle_step 0), counting late elements of the last cycle.
void bin_by_stable_step(const Model& m, real step_scale, real fine_dt, int max_level,
                        SolverState& s);

// The chunks due at s.subcycle.cycle_step, with their step since their last evaluation; counts
// their element updates.
void select_due_chunks(SubcycleState& sub);

// After a contact search within a cycle: the participants (as nodes_at_fine_rate) that are not
// at the fine rate join SubcycleState::pending_fine.
void queue_contact_nodes(const Model& m, SolverState& s);

// The pending nodes due at this fine step move to bin 0, and with them every element around
// them (all due now); the others wait for their next update. Contact leaves them out meanwhile.
void lower_pending_nodes(const Model& m, SolverState& s);

} // namespace blunt
