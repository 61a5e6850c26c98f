// PlasticKinematicLaw::update for W elements at once: the law's step (plastic_kinematic_step.hpp)
// on lanes (LaneOps, lanes.hpp), between loading the W elements' states from their State structs
// and storing them back, so each lane gives the bits of the scalar update. Internal linkage, see
// lanes.hpp.
#pragma once

#include "model/materials/lanes.hpp"
#include "model/materials/plastic_kinematic.hpp"
#include "model/materials/plastic_kinematic_step.hpp"

namespace blunt {
namespace {

template <int W>
[[gnu::always_inline]] inline void
update_lanes(const PlasticKinematicLaw& law, const LaneMat3<W>& F, Lanes<W> J_vol, real dt,
             PlasticKinematicLaw::State* states, LaneLawOutput<W>& out) {
  using V = Lanes<W>;
  PlasticKinematicValues<V> s;
  for (int k = 0; k < 6; ++k) {
    s.eps_p[k] = make_lanes<W>([&](int l) { return states[l].eps_p[k]; });
    s.alpha[k] = make_lanes<W>([&](int l) { return states[l].alpha[k]; });
    s.eps_prev[k] = make_lanes<W>([&](int l) { return states[l].eps_prev[k]; });
  }
  s.epbar = make_lanes<W>([&](int l) { return states[l].epbar; });
  PlasticKinematicResult<V> r;
  plastic_kinematic_step<LaneOps<W>>(law.constants(), F, J_vol, dt, s, r);
  for (int l = 0; l < W; ++l) {
    PlasticKinematicLaw::State& state = states[l];
    for (int k = 0; k < 6; ++k) {
      state.eps_p[k] = s.eps_p[k][l];
      state.alpha[k] = s.alpha[k][l];
      state.eps_prev[k] = s.eps_prev[k][l];
    }
    state.epbar = s.epbar[l];
  }
  out.cauchy = r.cauchy;
  out.wave_speed = r.wave_speed;
  out.dissipation = r.dissipation;
  out.plastic_strain = r.plastic_strain;
  out.stored_energy = r.stored_energy;
}

} // namespace
} // namespace blunt
