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

#include "model/materials/hencky_kinematics.hpp"
#include "model/materials/law.hpp"
#include "model/materials/param_builders.hpp"
#include "model/materials/tensor_ops.hpp"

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
  };
  struct State {
    Mat3 eps_p = Mat3::Zero();
    Mat3 alpha = Mat3::Zero();
    Mat3 eps_prev = Mat3::Zero();
    real epbar = 0;
  };

  explicit PlasticKinematicLaw(const Params& p); // checks the parameters, throws invalid_argument

  void update(const LawInput& in, State& s, LawOutput& out) const {
    const HenckyKinematics k = hencky_kinematics(in.F);
    const Mat3 eps_dev = deviator(k.log_U);

    real phi = 1; // Cowper-Symonds factor
    if (params_.C > 0) {
      const Mat3 deps_dev = eps_dev - deviator(s.eps_prev);
      const real rate = std::sqrt(2.0 / 3.0 * ddot(deps_dev, deps_dev)) / in.dt;
      if (rate > 0) phi = 1 + std::pow(rate / params_.C, inv_P_);
    }
    s.eps_prev = k.log_U;

    Mat3 e_dev = eps_dev - s.eps_p; // elastic deviatoric strain, trial
    const Mat3 xi = 2 * G_ * e_dev - s.alpha;
    const real xi_norm = std::sqrt(ddot(xi, xi));
    const real q = std::sqrt(1.5) * xi_norm;
    const real sigma_Y = phi * (params_.sigma_y + H_iso_ * s.epbar);
    out.dissipation_increment = 0;
    if (q > sigma_Y) {
      const real d_epbar = (q - sigma_Y) / (3 * G_ + H_kin_ + phi * H_iso_);
      const Mat3 d_eps_p = (std::sqrt(1.5) * d_epbar / xi_norm) * xi;
      s.eps_p += d_eps_p;
      s.alpha += (2.0 / 3.0) * H_kin_ * d_eps_p;
      s.epbar += d_epbar;
      e_dev -= d_eps_p;
      out.dissipation_increment = 2 * G_ * ddot(e_dev, d_eps_p);
    }

    const real J = in.F.determinant();
    const real ln_J = std::log(in.J_vol);
    out.cauchy = (2 * G_ / J) * (k.R * e_dev * k.R.transpose());
    out.cauchy.diagonal().array() += K_ * ln_J / in.J_vol; // pressure(J_vol)
    out.stored_energy = 0.5 * K_ * ln_J * ln_J + G_ * ddot(e_dev, e_dev);
    out.plastic_strain = s.epbar;
    // rho0 c^2 = K + 4/3 G + max(0, -K ln J_vol) + |dev tau| bounds the elastic acoustic tensor
    // of the Hencky law (its stress terms add less than |compression| + |dev tau| to the moduli)
    const real dev_tau = 2 * G_ * std::sqrt(ddot(e_dev, e_dev));
    out.wave_speed =
        std::sqrt((K_ + 4.0 / 3.0 * G_ + std::max(real(0), -K_ * ln_J) + dev_tau) * inv_density_);
  }

  real pressure(real J) const { return K_ * std::log(J) / J; }
  real reference_wave_speed() const { return c_ref_; }

  const Params& params() const { return params_; }
  real density() const { return params_.density; }
  real shear_modulus() const { return G_; }
  real bulk_modulus() const { return K_; }
  real plastic_modulus() const { return E_p_; } // E_p = E E_t / (E - E_t)

private:
  Params params_;
  real G_ = 0, K_ = 0, E_p_ = 0, H_iso_ = 0, H_kin_ = 0, inv_P_ = 1, inv_density_ = 0, c_ref_ = 0;
};

} // namespace blunt
