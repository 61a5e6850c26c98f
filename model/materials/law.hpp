// What every material law receives and returns for one element (one integration point).
//
// A law is a small value type with
//   struct Params;                 // SI values, built from ParamValues by the registry
//   struct State;                  // per-element history the law needs (POD, may be empty)
//   void update(const LawInput&, State&, LawOutput&) const;
//   real pressure(real J) const;   // volumetric Cauchy pressure part p(J) (positive in tension)
//   real reference_wave_speed() const;  // dilatational wave speed in the undeformed state
// A law that needs values of the previous step (strain for a rate, Prony history) keeps them in
// its own State, so the solver stores no previous deformation gradient for laws that need none.
// Laws know nothing about meshes, time or other elements; the element kernel calls `update` in a
// monomorphic loop over one block, so the call is inlined (dispatch happens once per block).
#pragma once

#include "model/core/types.hpp"

namespace blunt {

struct LawInput {
  Mat3 F;     // deformation gradient at the end of the step, t_{n+1}
  real J_vol; // Jacobian used for the volumetric (pressure) part: det F for a plain tet,
              // the nodal-averaged Jacobian for the locking-free tet
  real dt;    // time step t_{n+1} - t_n (> 0)
};

struct LawOutput {
  Mat3 cauchy = Mat3::Zero();     // Cauchy stress at t_{n+1}, symmetric, Pa
  real wave_speed = 0;            // current dilatational wave speed, m/s (for the stable dt)
  real stored_energy = 0;         // recoverable (elastic) energy per reference volume, J/m^3
  real plastic_strain = 0;        // effective plastic strain after the update (0 if none)
  real dissipation_increment = 0; // plastic + viscous work in this step per reference volume
};

} // namespace blunt
