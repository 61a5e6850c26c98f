// The critical step of the assembled model, as opposed to the element-by-element estimate.
//
// The central-difference update is stable while dt <= 2 / omega_max, omega_max^2 the largest
// eigenvalue of M^-1 K (lumped mass M, tangent stiffness K; Belytschko, Liu & Moran 2000,
// "Nonlinear Finite Elements for Continua and Structures", sec. 6.3). The step blunt takes is
// the smallest element's characteristic length over its wave speed (the LS-DYNA estimate, with
// mass scaling lifting each small element to the target): cheap, and usually conservative
// because an element inside a mesh is steadied by its neighbours' mass, but it is an estimate.
// Here omega_max is computed for the model as built, at t = 0: Lanczos iterations on
// A = M^-1/2 K M^-1/2, each product K u taken from the element pass itself (the internal force at
// x0 + eps u less that at x0), so every law, the averaged nodal pressure, mass scaling,
// perfusion volumes and capsule membranes are in it exactly as the run will see them. Contacts,
// ties and rigid bodies are not (rigid and fixed nodes are held; ties only steady a model).
// The Ritz vector of omega_max says where the fastest mode lives.
#pragma once

#include "model/data/model.hpp"
#include "model/data/summary.hpp"

#include <algorithm>

namespace blunt {

// Lanczos with `iterations` steps (two passes: the second rebuilds the Ritz vector), each a
// single element pass at the step `dt` (the rate-dependent laws see that step). Deterministic:
// the start vector is a fixed pseudo-random one.
// The factor on every element step that keeps the run within dt_safety of the critical step:
// dt_safety min(element_dt, critical_dt) = dt_safety element_dt * factor.
inline real assembled_step_factor(real critical_dt, real element_dt) {
  return critical_dt > 0 && element_dt > 0 ? std::min(1.0, critical_dt / element_dt) : 1.0;
}

AssembledStep estimate_assembled_step(const Model& m, real dt, int iterations = 40);

} // namespace blunt
