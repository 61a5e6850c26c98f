// What the solver hands to observers: history columns and rows, and frames.
#pragma once

#include "model/solver/energy_balance.hpp"

#include <string>
#include <vector>

namespace blunt {

std::vector<std::string> history_columns(const Model& model);
std::vector<real> history_row(const Model& model, const SolverState& s, real dt,
                              const EnergyReport& energy, real energy_error);
Frame capture_frame(const Model& model, const SolverState& s);

} // namespace blunt
