// Damage<Base>: continuum damage softening of the isochoric response beyond a strain, as a
// decorator over any hyperelastic base law (case-file: damage = { onset_strain, max_damage,
// saturation_strain } on "elastic", "mooney_rivlin" or "ogden", with or without Prony terms).
//
// Simo 1987 (Comput. Methods Appl. Mech. Engrg 60:153, "On a fully three-dimensional
// finite-strain viscoelastic damage model") and Miehe 1995 (Eur. J. Mech. A 14:697): the free
// energy is
//   Psi = (1 - d(alpha)) Psi0_iso(Cbar) + U(J),   alpha(t) = max_{s <= t} xi(s),
// with the damage d driven by the largest equivalent strain reached and the exponential
// evolution of Simo 1987 (eq. 2.9), shifted to start at an onset:
//   d(alpha) = d_inf (1 - exp(-(alpha - xi0) / xi_s))   for alpha > xi0, else 0.
// The equivalent strain is the neo-Hookean one, xi = sqrt((Ibar1 - 3) / 3), Ibar1 = J^(-2/3)
// tr C: in small incompressible uniaxial strain eps, Ibar1 - 3 = 3 eps^2 + O(eps^3), so xi0 and
// xi_s read as uniaxial strains, whatever the base law (Simo's xi = sqrt(2 Psi0) of a neo-Hookean
// solid, made dimensionless). Damage acts on the isochoric stress only (volume change of tissue
// is not what tears), so the pressure and the averaged-nodal-pressure tet are untouched:
//   sigma = (1 - d) (sigma_base - p(J_vol) I) + p(J_vol) I.
// For a Viscoelastic<> base (Prony terms) the viscous overstress is scaled with it, as in Simo
// 1987 (eq. 3.4), and so is its dissipation.
//
// Energy: the stored energy is (1 - d) Psi0_iso + U; d can only grow, and the energy released
// by damage, Psi0_iso dd >= 0, is dissipated. Over a step, with midpoint values,
//   dissipation = Psi0_iso,mid (d_{n+1} - d_n) + (1 - d_mid) D_base,
// which makes (stored_{n+1} - stored_n) + dissipation = (1 - d_mid) (Psi0_{n+1} - Psi0_n)
//   + (1 - d_mid) D_base exactly, the work of the midpoint stress (trapezoid, like the nodes).
//
// Parameters: Base::Params + DamageTerm {xi0 >= 0, d_inf in [0, 1), xi_s > 0}.
// State: Base::State, alpha (largest xi so far), d, Psi0_iso at the end of the last step.
// Wave speed: the base's (the undamaged material's, an upper bound: d only softens the shear).
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/damage_term.hpp"
#include "model/materials/law.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {

// The case-file keys of `damage = { ... }`: name, unit, range, default, description; the ranges
// are checked against them (Damage's constructor), and only so.
namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec damage[] = {
    number("onset_strain", dim::none, non_negative, 0.0,
           "equivalent strain sqrt((Ibar1 - 3) / 3) (uniaxial strain) at which damage starts"),
    number("max_damage", dim::none, Bounds{0, 1, true, false}, 0.0,
           "damage d_inf approached at large strain; the isochoric stress is scaled by 1 - d "
           "(0: none)"),
    number("saturation_strain", dim::none, positive, 0.1,
           "strain beyond the onset over which d reaches 63 % of max_damage"),
};
} // namespace law_parameters

inline void check_damage_ranges(const DamageTerm& t) {
  check_ranges("damage", law_parameters::damage,
               {{"onset_strain", t.onset_strain},
                {"max_damage", t.max_damage},
                {"saturation_strain", t.saturation_strain}});
}

// d(alpha) of Simo 1987 eq. 2.9 with an onset.
inline real damage_of(const DamageTerm& t, real alpha) {
  if (alpha <= t.onset_strain) return 0;
  return -t.max_damage * std::expm1(-(alpha - t.onset_strain) / t.saturation_strain);
}

// The neo-Hookean equivalent strain sqrt((Ibar1 - 3) / 3) of F.
inline real equivalent_strain(const Mat3& F) {
  const real J = F.determinant();
  const real I1bar = std::pow(J, -2.0 / 3.0) * F.squaredNorm(); // tr C = |F|^2
  return std::sqrt(std::max(I1bar - 3, real(0)) / 3);
}

template <class Base> class Damage {
public:
  struct State {
    typename Base::State base{};
    real alpha = 0;   // largest equivalent strain reached
    real d = 0;       // damage
    real psi_iso = 0; // undamaged isochoric energy at the end of the last step, J/m^3
  };

  Damage(const Base& base, const DamageTerm& damage) : base_(base), damage_(damage) {
    check_damage_ranges(damage);
  }

  [[gnu::always_inline]] void update(const LawInput& in, State& s, LawOutput& out) const {
    base_.update(in, s.base, out);
    const real p = base_.pressure(in.J_vol);
    const real U = base_.volumetric_energy(in.J_vol);
    const real psi_iso = out.stored_energy - U;
    const real xi = equivalent_strain(in.F);
    const real d_old = s.d;
    if (xi > s.alpha) {
      s.alpha = xi;
      s.d = std::max(d_old, damage_of(damage_, xi));
    }
    const real d = s.d, d_mid = 0.5 * (d_old + d);
    const real keep = 1 - d;
    out.cauchy *= keep;
    out.cauchy.diagonal().array() += d * p; // (1 - d)(sigma - p I) + p I
    out.stored_energy = keep * psi_iso + U;
    out.dissipation_increment =
        0.5 * (s.psi_iso + psi_iso) * (d - d_old) + (1 - d_mid) * out.dissipation_increment;
    s.psi_iso = psi_iso;
  }

  real pressure(real J) const { return base_.pressure(J); }
  real volumetric_energy(real J) const { return base_.volumetric_energy(J); }
  real reference_wave_speed() const { return base_.reference_wave_speed(); }
  real density() const { return base_.density(); }

  const Base& base() const { return base_; }
  const DamageTerm& damage() const { return damage_; }

private:
  Base base_;
  DamageTerm damage_;
};

} // namespace blunt
