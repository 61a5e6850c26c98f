// Viscoelastic<Base>::update for W elements at once (lanes.hpp), for a base law without state
// (elastic, Mooney-Rivlin): the base's lane update, then the Prony terms, in the scalar
// update's order, so that each lane gives its bits (the equations are in viscoelastic.hpp). The
// W elements' states (dev E of the last step, one history per term) are read from and written
// back to their own State structs. The step factors exp(-beta dt) and g depend on the term and
// dt only, so they are computed once per batch. The stored energy is left out (it serves only
// erosion, and a material of this law with a failure criterion runs on the scalar kernel). Internal
// linkage, see lanes.hpp.
#pragma once

#include "model/materials/lanes.hpp"
#include "model/materials/symmetric_eigen3.hpp"
#include "model/materials/viscoelastic.hpp"

#include <type_traits>

namespace blunt {
namespace {

template <int W, class Base>
[[gnu::always_inline]] inline void
update_lanes(const Viscoelastic<Base>& law, const LaneMat3<W>& F, Lanes<W> J_vol, real dt,
             typename Viscoelastic<Base>::State* states, LaneLawOutput<W>& out) {
  static_assert(std::is_empty_v<typename Base::State>, "a base law with state has no lanes");
  using V = Lanes<W>;
  update_lanes<W>(law.base(), F, J_vol, dt, static_cast<typename Base::State*>(nullptr), out);
  const LaneSym6<W> C = lanes_right_cauchy_green<W>(F);
  const V mean_C = lanes_trace<W>(C) * (1.0 / 3.0);
  LaneSym6<W> e, de; // dev E at t_{n+1} and its increment over the step
  for (int k = 0; k < 6; ++k) {
    e[k] = 0.5 * (k < 3 ? C[k] - mean_C : C[k]);
    de[k] = e[k] - make_lanes<W>([&](int l) { return states[l].dev_E_prev[k]; });
  }

  LaneSym6<W> S{};
  V dissipated{};
  const auto& p = law.params();
  for (int i = 0; i < p.count; ++i) {
    const auto [decay, g] = Viscoelastic<Base>::step_factors(p.terms[i].beta * dt);
    const real Gi = p.terms[i].G;
    LaneSym6<W> h_old, h_mid, dashpot, h_new;
    for (int k = 0; k < 6; ++k) {
      h_old[k] = make_lanes<W>([&](int l) { return states[l].h[i][k]; });
      h_new[k] = decay * h_old[k] + g * de[k];
    }
    if (const real yield = p.terms[i].yield; yield > 0) { // the slider's radial return
      const V q = Viscoelastic<Base>::sqrt_three_halves * 2 * Gi *
                  lanes_sqrt<W>(lanes_ddot<W>(h_new, h_new));
      const V f = lanes_min<W>(broadcast<W>(1), yield / q);
      for (int k = 0; k < 6; ++k)
        h_new[k] *= f;
    }
    for (int k = 0; k < 6; ++k) {
      h_mid[k] = h_old[k] + h_new[k];
      dashpot[k] = de[k] - (h_new[k] - h_old[k]);
      S[k] += 2 * Gi * h_new[k];
    }
    for (int l = 0; l < W; ++l)
      for (int k = 0; k < 6; ++k)
        states[l].h[i][k] = h_new[k][l];
    dissipated += Gi * lanes_ddot<W>(h_mid, dashpot);
  }
  for (int l = 0; l < W; ++l)
    for (int k = 0; k < 6; ++k)
      states[l].dev_E_prev[k] = e[k][l];

  const V J = lanes_determinant<W>(F);
  const LaneSym6<W> P = sym6_congruence(F, S); // F S F^T, as push_forward
  const V inv_J = 1 / J;
  for (int k = 0; k < 6; ++k)
    out.cauchy[k] += P[k] * inv_J;
  out.dissipation += dissipated;
  const V dev_C2 = lanes_max<W>(lanes_ddot<W>(C, C) - 3 * mean_C * mean_C, V{});
  const V st = lanes_max<W>(broadcast<W>(1), mean_C + lanes_sqrt<W>(2.0 / 3.0 * dev_C2));
  const real c_ref = law.reference_wave_speed();
  const V c2 = out.wave_speed * out.wave_speed +
               4.0 / 3.0 * law.viscous_shear_modulus() * st * st * (1 / law.density());
  out.wave_speed = lanes_sqrt<W>(lanes_max<W>(c2, broadcast<W>(c_ref * c_ref)));
}

} // namespace
} // namespace blunt
