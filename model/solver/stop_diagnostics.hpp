// The messages of a run that stops early: each names the element or part, the time, and a fix.
#pragma once

#include "model/data/state.hpp"

#include <string>
#include <vector>

namespace blunt {

// J <= 0 in element `topology_id` (as the element pass reports it).
std::string describe_inversion(const Model& m, const SolverState& s, index_t topology_id);

// The alive element flattened most now (element -1 when there is none).
CrushedElement most_crushed_element(const Model& m, const SolverState& s);

// The step fell from first_dt to dt: names the most crushed alive element.
std::string describe_collapse(const Model& m, const SolverState& s, real first_dt, real dt);

// Kinetic energy plus the internal work of the nodes of each part (a rigid part: its body's
// kinetic energy), J. Nodes shared by bonded parts count in both; the figure only has to say
// which part an energy blow-up comes from.
std::vector<real> part_energies(const Model& m, const SolverState& s);

// The balance error went past the limit: names the part whose energy grew most since `before`
// (part_energies at time t_before).
std::string describe_energy_growth(const Model& m, const SolverState& s, real error,
                                   const std::vector<real>& before, real t_before);

} // namespace blunt
