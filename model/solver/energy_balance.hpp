// The energy balance reported in every history row (as LS-DYNA glstat / OpenRadioss ref.extract):
//   kinetic + internal + dissipated + bulk_viscous + eroded + contact + damping - external_work
//     = initial total
// `internal` is the recoverable energy of alive elements: integrated internal work minus what
// was dissipated (plasticity, viscoelasticity, bulk viscosity) or removed by erosion.
#pragma once

#include "model/data/state.hpp"

namespace blunt {

struct EnergyReport {
  real kinetic = 0;
  real internal = 0;
  real dissipated = 0; // plastic and viscoelastic work of the laws
  real bulk_viscous = 0;
  real eroded = 0;        // stored and kinetic energy of eroded elements
  real external_work = 0; // gravity and constraint reactions
  real contact = 0;       // taken by contact forces: penalty springs and friction
  real friction = 0;      // the friction part of `contact`
  real damping = 0;       // removed by mass damping (settling runs)
  real added_mass = 0;    // kg, by mass scaling
  real eroded_mass = 0;   // kg
  real total() const {
    return kinetic + internal + dissipated + bulk_viscous + eroded + contact + damping -
           external_work;
  }
};

EnergyReport energy_report(const Model& model, const SolverState& s);

// Relative balance error against the initial total, scaled by the largest energy in play.
real energy_error(const EnergyReport& now, const EnergyReport& initial);

} // namespace blunt
