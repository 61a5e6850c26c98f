// MooneyRivlinLaw::update for W elements at once (lanes.hpp): the same arithmetic in the same
// order, so each lane gives the bits of the scalar update (the equations are in
// mooney_rivlin.hpp). Only what the batch kernel needs: the Cauchy stress and the wave speed
// (no state, no dissipation; the stored energy serves erosion, and a material of this law with a
// failure criterion runs on the scalar kernel). Internal linkage, see lanes.hpp.
#pragma once

#include "model/materials/lanes.hpp"
#include "model/materials/mooney_rivlin.hpp"
#include "model/materials/quadratic_volumetric_lanes.hpp"

namespace blunt {
namespace {

template <int W>
[[gnu::always_inline]] inline void
update_lanes(const MooneyRivlinLaw& law, const LaneMat3<W>& F, Lanes<W> J_vol, real /*dt*/,
             MooneyRivlinLaw::State* /*none*/, LaneLawOutput<W>& out) {
  const MooneyRivlinLaw::Params& c = law.params();
  const QuadraticVolumetric& volumetric = law.volumetric();
  const real inv_density = 1 / c.density;
  const real c_ref = law.reference_wave_speed();
  const Lanes<W> J = lanes_determinant<W>(F);
  const Lanes<W> f = lanes_isochoric_factor<W>(J), f2 = f * f;
  const LaneSym6<W> b = lanes_left_cauchy_green<W>(F);
  const LaneSym6<W> bb = lanes_square<W>(b);
  const Lanes<W> I1b = lanes_trace<W>(b), tr_bb = lanes_trace<W>(bb);
  const Lanes<W> I1 = f * I1b;
  const Lanes<W> I2 = 0.5 * f2 * (I1b * I1b - tr_bb);
  const Lanes<W> d1 = I1 - 3, d2 = I2 - 3;
  const Lanes<W> W1 = c.C10 + 2 * c.C20 * d1 + c.C11 * d2;
  const Lanes<W> W2 = c.C01 + 2 * c.C02 * d2 + c.C11 * d1;
  const Lanes<W> kb = f * (W1 + I1 * W2), kbb = f2 * W2;
  LaneSym6<W> A, X;
  for (int k = 0; k < 6; ++k) {
    A[k] = kb * b[k] - kbb * bb[k];
    X[k] = I1b * b[k] - bb[k];
  }
  out.cauchy =
      lanes_scaled_deviator_plus_pressure<W>(A, 2.0 / J, lanes_pressure<W>(volumetric, J_vol));

  const Lanes<W> trX = lanes_trace<W>(X);
  const Lanes<W> zero{};
  const Lanes<W> a2 = lanes_max<W>(f2 * (tr_bb - I1b * I1b * (1.0 / 3.0)), zero);
  const Lanes<W> b2 = lanes_max<W>(f2 * f2 * (lanes_ddot<W>(X, X) - trX * trX * (1.0 / 3.0)), zero);
  const Lanes<W> s =
      lanes_max<W>(broadcast<W>(1), I1 * (1.0 / 3.0) + lanes_sqrt<W>(2.0 / 3.0 * a2));
  const Lanes<W> GJ =
      2 * s * (lanes_abs<W>(W1) + s * lanes_abs<W>(W2)) +
      3 * (2 * std::abs(c.C20) * a2 + std::abs(c.C11) * (a2 + b2) + 2 * std::abs(c.C02) * b2);
  const Lanes<W> c2 =
      (lanes_wave_modulus_times_J<W>(volumetric, J_vol, J) + 4.0 / 3.0 * GJ) * inv_density;
  out.wave_speed = lanes_sqrt<W>(lanes_max<W>(c2, broadcast<W>(c_ref * c_ref)));
  out.dissipation = Lanes<W>{};
}

} // namespace
} // namespace blunt
