// The parameters of continuum damage softening (case-file: damage = { onset_strain, max_damage,
// saturation_strain } on a hyperelastic law; see damage.hpp for the physics).
#pragma once

#include "model/core/types.hpp"

namespace blunt {

struct DamageTerm {
  real onset_strain = 0;      // equivalent strain at which damage starts, [1]
  real max_damage = 0;        // d_inf, the damage approached at large strain, [1] in [0, 1)
  real saturation_strain = 0; // strain beyond the onset over which d reaches 63 % of d_inf, [1]
};

} // namespace blunt
