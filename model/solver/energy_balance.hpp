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
  // The perfusion volumes' stored energy, part of `internal`: -int p dV from the reference
  // volume, negative while a pressure p0 has inflated them (docs/effects.md). Only a scale of
  // the error: the tissue's energy and the fluid's cancel in `internal` under inflation.
  real fluid = 0;
  real added_mass = 0;  // kg, by mass scaling
  real eroded_mass = 0; // kg
  real total() const {
    return kinetic + internal + dissipated + bulk_viscous + eroded + contact + damping -
           external_work;
  }
};

EnergyReport energy_report(const Model& model, const SolverState& s);

// Relative balance error against the initial total, scaled by the largest energy in play (the
// fluid's and the rest of the internal energy counted apart).
real energy_error(const EnergyReport& now, const EnergyReport& initial);

} // namespace blunt
