// What the solver hands to observers: history columns and rows, and frames.
#pragma once

#include "model/solver/energy_balance.hpp"

#include <span>
#include <string>
#include <vector>

namespace blunt {

std::vector<std::string> history_columns(const Model& model);
// `contact_force`: per contact pair, the force its row gives (the mean over the history interval,
// ContactImpulse); empty: each pair's force of this step.
std::vector<real> history_row(const Model& model, const SolverState& s, real dt,
                              const EnergyReport& energy, real energy_error,
                              std::span<const Vec3> contact_force = {});

// A contact pair's force as a sampled channel: the impulse it delivered since the last history
// row divided by the time it took (the mean force over the interval), not the force of the one
// step the row falls on. A kinematic contact that catches a node delivers the node's momentum in
// one step, a force spike one step wide; a row sampled every hundred steps catches one such spike
// in a hundred at its full height, which no filter after sampling can undo (SAE J211 filters a
// channel before it is sampled: the interval mean is that filter, a boxcar whose first zero lies
// at 1 / history_interval, 10 kHz for 0.1 ms, and whose loss at 300 Hz is 0.15 %). The mean lags
// the row's time by half the interval.
class ContactImpulse {
public:
  // After the step's contact forces: each pair's force acts over the velocity update's
  // `weight` (half the previous step plus half this one).
  void add(const SolverState& s, real weight);
  // The pairs' mean forces since the last take (each pair's current force before any step),
  // then starts the next interval.
  std::vector<Vec3> take(const SolverState& s);

private:
  std::vector<Vec3> impulse_;
  real time_ = 0;
};
Frame capture_frame(const Model& model, const SolverState& s);

} // namespace blunt
