// One term of a Prony series: the shear relaxation modulus is G(t) = sum_i G_i exp(-beta_i t)
// on top of the elastic base law (LS-DYNA MAT_077_H viscoelastic constants GI, BETAI).
#pragma once

#include "model/core/types.hpp"

namespace blunt {

struct PronyTerm {
  real G = 0;    // shear modulus of the term, Pa
  real beta = 0; // decay constant, 1/s
};

} // namespace blunt
