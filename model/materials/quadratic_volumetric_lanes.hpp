// QuadraticVolumetric (quadratic_volumetric.hpp) for W elements at once: the same arithmetic in
// the same order as its scalar members. Internal linkage, see lanes.hpp.
#pragma once

#include "model/materials/lanes.hpp"
#include "model/materials/quadratic_volumetric.hpp"

namespace blunt {
namespace {

template <int W>
[[gnu::always_inline]] inline Lanes<W> lanes_pressure(const QuadraticVolumetric& v, Lanes<W> J) {
  return v.bulk_modulus() * (J - 1);
}

template <int W>
[[gnu::always_inline]] inline Lanes<W> lanes_wave_modulus_times_J(const QuadraticVolumetric& v,
                                                                  Lanes<W> J_vol, Lanes<W> J) {
  return v.bulk_modulus() * J_vol * J;
}

} // namespace
} // namespace blunt
