// PlasticKinematicLaw: elastic-plastic solid with linear mixed (kinematic/isotropic) hardening
// and Cowper-Symonds rate scaling (case-file law "plastic_kinematic"; LS-DYNA *MAT_003
// PLASTIC_KINEMATIC, LS-DYNA Keyword User's Manual vol. II and Theory Manual, material model 3),
// extended to finite strain by the corotational Hencky form (Eterovic & Bathe 1990; Simo &
// Hughes 1998, ch. 9):
//   F = R U, eps = ln U (unrotated frame), eps_e = eps - eps_p
//   Kirchhoff trial stress  tau = K tr(eps_e) I + 2 G dev(eps_e),  xi = dev(tau) - alpha
//   yield  f = sqrt(3/2) |xi| - sigma_Y,
//          sigma_Y = [1 + (rate / C)^(1/P)] (sigma_y + beta E_p epbar),  E_p = E E_t / (E - E_t)
//   rate = sqrt(2/3 dev(deps) : dev(deps)) / dt, deps = eps - eps_prev (effective total strain
//          rate; C = 0 switches rate effects off)
//   (VP = 1, viscoplastic: rate = Delta epbar / dt, the rate of plastic strain, and the return
//    below solved for Delta epbar with phi(Delta epbar / dt) inside the step: backward Euler in
//    the rate, so the rate term adds no step limit; LS-DYNA MAT_003's VP = 1)
//   radial return (exact for linear hardening):
//          Delta epbar = f_trial / (3 G + (1 - beta) E_p + phi beta E_p),  phi = rate factor
//          Delta eps_p = sqrt(3/2) Delta epbar xi / |xi|,  alpha += 2/3 (1 - beta) E_p Delta eps_p
//   Cauchy  sigma = R dev(tau) R^T / J + p(J_vol) I,   p(J) = K ln(J) / J
// In uniaxial stress this reproduces MAT_003: yield at sigma_y, slope E_t after yield, reverse
// yield at sigma_max - 2 (sigma_y + beta E_p epbar) (Bauschinger effect; beta = 0 kinematic,
// beta = 1 isotropic), with Kirchhoff stress and log strain in place of the engineering measures.
//
// Parameters (SI): density [kg/m^3], E [Pa] > 0, nu in (-1, 0.5), sigma_y [Pa] > 0,
//   E_t [Pa] in [0, E), beta [1] in [0, 1], C [1/s] >= 0, P [1] > 0.
// State: eps_p (plastic Hencky strain, deviatoric, unrotated frame), alpha (back stress, Pa),
//   eps_prev (Hencky strain at t_n), epbar (effective plastic strain).
// Outputs: plastic_strain = epbar; dissipation_increment = dev(tau) : Delta eps_p per reference
//   volume; stored_energy = K/2 ln(J_vol)^2 + G |dev eps_e|^2.
// Wave speed: sqrt((K + 4/3 G + max(0, -K ln J_vol) + |dev tau|) / rho0), an upper bound on the
//   elastic (Hencky) acoustic tensor in the current state, kept through yield; equal to the
//   reference speed sqrt((K + 4/3 G) / rho0) at the reference state.
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/law.hpp"
#include "model/materials/plastic_kinematic_state.hpp"

#include <cmath>

namespace blunt {

// The case-file parameters of "plastic_kinematic" (its row of the law catalogue, law_registry.hpp):
// name, unit, range, default, description. The constructor checks the ranges against them, and only
// it does.
namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec plastic_kinematic[] = {
    number("E", dim::pressure, positive, no_default, "Young's modulus"),
    number("nu", dim::none, poisson, no_default, "Poisson's ratio"),
    number("sigma_y", dim::pressure, positive, no_default, "initial yield stress"),
    number("E_t", dim::pressure, non_negative, 0.0,
           "tangent modulus after yield (uniaxial); must be smaller than E"),
    number("beta", dim::none, unit_interval, 0.0, "hardening parameter: 0 kinematic, 1 isotropic"),
    number("C", dim::rate, non_negative, 0.0,
           "Cowper-Symonds strain-rate constant; 0: no rate effect"),
    number("P", dim::none, positive, 1.0, "Cowper-Symonds exponent"),
    number("VP", dim::none, unit_interval, 0.0,
           "rate formulation, 0 or 1: 0 scales the yield stress by the total strain rate "
           "(LS-DYNA's default); 1 viscoplastic, the rate of plastic strain solved within the "
           "step (stable at any step; docs/time_loop.md)"),
};
} // namespace law_parameters

class PlasticKinematicLaw {
public:
  struct Params {
    real density = 0; // kg/m^3
    real E = 0;       // Young's modulus, Pa
    real nu = 0;      // Poisson's ratio
    real sigma_y = 0; // initial yield stress, Pa
    real E_t = 0;     // tangent modulus of the hardening branch, Pa
    real beta = 0;    // hardening parameter: 0 kinematic, 1 isotropic
    real C = 0;       // Cowper-Symonds rate constant, 1/s (0: no rate effect)
    real P = 1;       // Cowper-Symonds exponent
    real VP = 0;      // 0: rate of total strain scales the yield stress; 1: viscoplastic
  };
  // eps_p, alpha, eps_prev (symmetric, six components: xx, yy, zz, yz, xz, xy) and epbar.
  using State = PlasticKinematicValues<real>;

  explicit PlasticKinematicLaw(const Params& p); // checks the parameters, throws invalid_argument

  // The step of plastic_kinematic_step.hpp for one element (plastic_kinematic.cpp).
  void update(const LawInput& in, State& s, LawOutput& out) const;

  real pressure(real J) const { return constants_.K * std::log(J) / J; }
  real reference_wave_speed() const { return c_ref_; }

  const Params& params() const { return params_; }
  const PlasticKinematicConstants& constants() const { return constants_; }
  real density() const { return params_.density; }
  real shear_modulus() const { return constants_.G; }
  real bulk_modulus() const { return constants_.K; }
  real plastic_modulus() const { return E_p_; } // E_p = E E_t / (E - E_t)

private:
  Params params_;
  PlasticKinematicConstants constants_;
  real E_p_ = 0, c_ref_ = 0;
};

} // namespace blunt
