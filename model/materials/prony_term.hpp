// One term of a Prony series: the shear relaxation modulus is G(t) = sum_i G_i exp(-beta_i t)
// on top of the elastic base law (LS-DYNA MAT_077_H viscoelastic constants GI, BETAI). A term
// may also yield: its arm (spring 2 G_i and dashpot) then carries a slider in series, which
// flows when the arm's stress reaches `yield` (viscoelastic.hpp).
#pragma once

#include "model/core/types.hpp"

namespace blunt {

struct PronyTerm {
  real G = 0;    // shear modulus of the term, Pa
  real beta = 0; // decay constant, 1/s
  // Yield stress of the arm, Pa: the von Mises value of its stress 2 G_i h_i at which its slider
  // flows (perfectly plastic); 0: no slider, a linear Maxwell arm.
  real yield = 0;
};

} // namespace blunt
