// The volumetric part shared by the elastic and Mooney-Rivlin laws: U(J) = K/2 (J - 1)^2 per
// reference volume, p(J) = dU/dJ = K (J - 1) (positive in tension), and its part K_t J = K J_vol J
// of rho0 c^2 (Holzapfel, Nonlinear Solid Mechanics, 2000, sec. 6.4, the decoupled volumetric
// response). The lane updates evaluate the same expressions in the same order, bit for bit
// (quadratic_volumetric_lanes.hpp). Ogden's law has its own, K (J - 1 - ln J) (ogden.hpp).
#pragma once

#include "model/core/types.hpp"

namespace blunt {

class QuadraticVolumetric {
public:
  QuadraticVolumetric() = default;
  explicit QuadraticVolumetric(real bulk_modulus) : K_(bulk_modulus) {}

  real bulk_modulus() const { return K_; }
  real pressure(real J) const { return K_ * (J - 1); }
  real energy(real J) const {
    const real dJ = J - 1;
    return 0.5 * K_ * dJ * dJ;
  }
  // K_t J with K_t = K J_vol: the volumetric part of rho0 c^2 (J = det F).
  real wave_modulus_times_J(real J_vol, real J) const { return K_ * J_vol * J; }

private:
  real K_ = 0;
};

} // namespace blunt
