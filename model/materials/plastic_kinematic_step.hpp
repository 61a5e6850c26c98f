// One step of the plastic_kinematic law (the equations are in plastic_kinematic.hpp), written
// once over a number type (scalar_ops.hpp): PlasticKinematicLaw::update runs it for one element,
// the batch kernel (plastic_kinematic_lanes.hpp) for W elements at once, one per SIMD lane, with
// the same arithmetic in the same order, so each lane gives the scalar bits. The yield branch is
// taken per element by selection: lanes that stay elastic keep their state unchanged.
// Included only where symmetric_eigen3.hpp may be (see there).
#pragma once

#include "model/materials/plastic_kinematic_state.hpp"
#include "model/materials/symmetric_eigen3.hpp"

#include <cmath>

namespace blunt {

// The viscoplastic (VP = 1) plastic increment: the root d of
//   q - (3 G + H_kin) d = (sigma_y + H_iso (epbar + d)) (1 + (d / (dt C))^(1/P)),
// which lies between 0 (the left side exceeds the static yield stress there) and the rate-free
// increment (the right side is larger for any rate). The residual decreases with d, so bisection
// finds it; a fixed count of 64 halvings (to the last bit of the bracket) keeps every lane on the
// same arithmetic as the scalar call.
template <class Ops>
[[gnu::always_inline]] inline typename Ops::Real
viscoplastic_increment(const PlasticKinematicConstants& k, typename Ops::Real q,
                       typename Ops::Real epbar, double dt) {
  using R = typename Ops::Real;
  const R zero{};
  const double scale = 1 / (dt * k.C);
  R lo = zero;
  R hi = Ops::max(zero, (q - (k.sigma_y + k.H_iso * epbar)) / (3 * k.G + k.H_kin + k.H_iso));
  for (int i = 0; i < 64; ++i) {
    const R d = 0.5 * (lo + hi);
    const R factor = Ops::each(d * scale, [&](double x) { return 1 + std::pow(x, k.inv_P); });
    const R residual = q - (3 * k.G + k.H_kin) * d - (k.sigma_y + k.H_iso * (epbar + d)) * factor;
    const auto above = residual > zero;
    lo = Ops::select(above, d, lo);
    hi = Ops::select(above, hi, d);
  }
  return 0.5 * (lo + hi);
}

template <class Ops>
[[gnu::always_inline]] inline void
plastic_kinematic_step(const PlasticKinematicConstants& k, const Full9<typename Ops::Real>& F,
                       typename Ops::Real J_vol, double dt,
                       PlasticKinematicValues<typename Ops::Real>& s,
                       PlasticKinematicResult<typename Ops::Real>& out) {
  using R = typename Ops::Real;
  const R zero{}, one = zero + 1;
  const double sqrt_3_2 = std::sqrt(1.5);
  const HenckyKinematics9<Ops> hk = hencky_kinematics9<Ops>(F);
  const Sym6T<R> eps_dev = sym6_deviator(hk.log_U);

  R phi = one; // Cowper-Symonds factor
  if (k.C > 0 && !k.viscoplastic) {
    const Sym6T<R> prev_dev = sym6_deviator(s.eps_prev);
    Sym6T<R> deps;
    for (int i = 0; i < 6; ++i)
      deps[i] = eps_dev[i] - prev_dev[i];
    const R rate = Ops::sqrt(2.0 / 3.0 * sym6_ddot(deps, deps)) / dt;
    phi = Ops::each(rate, [&](double r) { return r > 0 ? 1 + std::pow(r / k.C, k.inv_P) : 1.0; });
  }
  s.eps_prev = hk.log_U;

  Sym6T<R> e_dev, xi; // elastic deviatoric strain (trial), relative stress
  for (int i = 0; i < 6; ++i) {
    e_dev[i] = eps_dev[i] - s.eps_p[i];
    xi[i] = 2 * k.G * e_dev[i] - s.alpha[i];
  }
  const R xi_norm = Ops::sqrt(sym6_ddot(xi, xi));
  const R q = sqrt_3_2 * xi_norm;
  const R sigma_Y = phi * (k.sigma_y + k.H_iso * s.epbar);
  out.dissipation = zero;
  const auto yielding = q > sigma_Y;
  if (Ops::any(yielding)) { // radial return, exact for linear hardening
    const R d_epbar = k.viscoplastic && k.C > 0
                          ? viscoplastic_increment<Ops>(k, q, s.epbar, dt)
                          : (q - sigma_Y) / (3 * k.G + k.H_kin + phi * k.H_iso);
    const R along_xi = sqrt_3_2 * d_epbar / xi_norm;
    Sym6T<R> d_eps_p;
    for (int i = 0; i < 6; ++i) {
      d_eps_p[i] = along_xi * xi[i];
      s.eps_p[i] = Ops::select(yielding, s.eps_p[i] + d_eps_p[i], s.eps_p[i]);
      s.alpha[i] =
          Ops::select(yielding, s.alpha[i] + (2.0 / 3.0) * k.H_kin * d_eps_p[i], s.alpha[i]);
      e_dev[i] = Ops::select(yielding, e_dev[i] - d_eps_p[i], e_dev[i]);
    }
    s.epbar = Ops::select(yielding, s.epbar + d_epbar, s.epbar);
    out.dissipation = Ops::select(yielding, 2 * k.G * sym6_ddot(e_dev, d_eps_p), zero);
  }

  const R J = determinant9(F);
  const R ln_J = Ops::each(J_vol, [](double j) { return std::log(j); });
  const Sym6T<R> rotated = sym6_congruence(hk.R, e_dev); // R dev(eps_e) R^T
  const R deviatoric_scale = (2 * k.G) / J;
  const R pressure = k.K * ln_J / J_vol;
  for (int i = 0; i < 6; ++i)
    out.cauchy[i] = deviatoric_scale * rotated[i] + (i < 3 ? pressure : zero);
  const R e_dev_sq = sym6_ddot(e_dev, e_dev);
  out.stored_energy = 0.5 * k.K * ln_J * ln_J + k.G * e_dev_sq;
  out.plastic_strain = s.epbar;
  // rho0 c^2 = K + 4/3 G + max(0, -K ln J_vol) + |dev tau| bounds the elastic acoustic tensor
  // of the Hencky law (its stress terms add less than |compression| + |dev tau| to the moduli)
  const R dev_tau = 2 * k.G * Ops::sqrt(e_dev_sq);
  out.wave_speed =
      Ops::sqrt((k.K + 4.0 / 3.0 * k.G + Ops::max(zero, -k.K * ln_J) + dev_tau) * k.inv_density);
}

} // namespace blunt
