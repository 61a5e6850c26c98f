// ElasticLaw::update for W elements at once (lanes.hpp): the same arithmetic in the same order,
// so each lane gives the bits of the scalar update (the equations are in elastic.hpp). Only the
// Cauchy stress and the wave speed, as in mooney_rivlin_lanes.hpp. Internal linkage, see
// lanes.hpp.
#pragma once

#include "model/materials/elastic.hpp"
#include "model/materials/lanes.hpp"
#include "model/materials/quadratic_volumetric_lanes.hpp"

namespace blunt {
namespace {

template <int W>
[[gnu::always_inline]] inline void
update_lanes(const ElasticLaw& law, const LaneMat3<W>& F, Lanes<W> J_vol, real /*dt*/,
             ElasticLaw::State* /*none*/, LaneLawOutput<W>& out) {
  const real mu = law.shear_modulus();
  const QuadraticVolumetric& volumetric = law.volumetric();
  const real inv_density = 1 / law.density(), c_ref = law.reference_wave_speed();
  const Lanes<W> J = lanes_determinant<W>(F);
  const Lanes<W> f = lanes_isochoric_factor<W>(J);
  const LaneSym6<W> b = lanes_left_cauchy_green<W>(F);
  const Lanes<W> I1b = lanes_trace<W>(b);
  const Lanes<W> I1 = f * I1b;
  out.cauchy =
      lanes_scaled_deviator_plus_pressure<W>(b, mu * f / J, lanes_pressure<W>(volumetric, J_vol));
  const Lanes<W> dev2 =
      lanes_max<W>(f * f * (lanes_ddot<W>(b, b) - I1b * I1b * (1.0 / 3.0)), Lanes<W>{});
  const Lanes<W> s =
      lanes_max<W>(broadcast<W>(1), I1 * (1.0 / 3.0) + lanes_sqrt<W>(2.0 / 3.0 * dev2));
  const Lanes<W> c2 =
      (lanes_wave_modulus_times_J<W>(volumetric, J_vol, J) + 4.0 / 3.0 * mu * s) * inv_density;
  out.wave_speed = lanes_sqrt<W>(lanes_max<W>(c2, broadcast<W>(c_ref * c_ref)));
  out.dissipation = Lanes<W>{};
}

} // namespace
} // namespace blunt
