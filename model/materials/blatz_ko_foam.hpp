// BlatzKoFoamLaw: the Blatz-Ko foam, a compressible hyperelastic solid of one constant (case-file
// law "blatz_ko_foam"), made for foams and other solids full of gas: the compressible-lung
// candidate of the torso (docs/torso.md), where the organ lump must keep its volume under a blow
// without the near-incompressible bulk of tissue.
//
// Energy per reference volume (Blatz & Ko 1962, Trans Soc Rheol 6:223, their foam polyurethane,
// f = 0; Ogden, Non-linear Elastic Deformations, 1984, sec. 7.2):
//   W = mu/2 (I2/I3 + 2 sqrt(I3) - 5) = mu/2 (tr(b^-1) + 2 J - 5),   b = F F^T, J = det F
// (I2/I3 = tr(b^-1) for the invariants of b). With the Cayley-Hamilton theorem the Cauchy stress
// sigma = (2/J) [(W1 + I1 W2) b - W2 b^2 + I3 W3 I] comes out as
//   sigma = mu (I - b^-1 / J).
// At small strain this is linear elasticity with lambda = mu: nu = 1/4, E = 5/2 mu,
// K = 5/3 mu. In uniaxial stress the lateral stretch is l^(-1/4) and sigma_11 = mu (1 - l^(-5/2)).
// Under pure dilation (F = J^(1/3) I) the pressure is p(J) = mu (1 - J^(-5/3)), unbounded as the
// volume collapses (J -> 0), where the quadratic volumetric energy of "elastic" stops at -K: the
// gas cannot be squeezed out of the foam's cells, which keeps a soft lump from crushing flat.
// Not decoupled: the pressure uses J = det F; LawInput::J_vol is not used (a foam does not lock).
// The Blatz-Ko foam of SolidWorks Simulation and Autodesk's mechanical solvers (alpha = 0.5,
// beta = 0 of the three-constant family); LS-DYNA *MAT_007 BLATZ-KO_RUBBER, despite its name, is a
// near-incompressible rubber (nu = 0.463), not this foam.
//
// Parameters (SI): density rho0 [kg/m^3], mu [Pa] > 0 (shear modulus).
// State: none.
// Wave speed: the principal stresses sigma_a = mu (1 - 1/(l_a^2 J)) stiffen as
//   d sigma_a / d ln l_a = 3 mu / (l_a^2 J), which is rho c^2 of a longitudinal wave along a
//   (rho = rho0 / J), so c^2 = 3 mu / (l_a^2 rho0): c^2 = 3 mu s / rho0 with
//   s = max(1, lambda_max(b^-1)) (invariant bound); the reference speed is sqrt(3 mu / rho0).
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/law.hpp"
#include "model/materials/tensor_ops.hpp"

#include <cmath>

namespace blunt {

namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec blatz_ko_foam[] = {
    number("mu", dim::pressure, positive, no_default,
           "shear modulus (small-strain E = 2.5 mu, nu = 0.25)"),
};
} // namespace law_parameters

class BlatzKoFoamLaw {
public:
  struct Params {
    real density = 0; // kg/m^3
    real mu = 0;      // shear modulus, Pa
  };
  struct State {};

  explicit BlatzKoFoamLaw(const Params& p) : params_(p) {
    check_density("blatz_ko_foam", p.density);
    check_ranges("blatz_ko_foam", law_parameters::blatz_ko_foam, {{"mu", p.mu}});
    inv_density_ = 1 / p.density;
    c_ref_ = std::sqrt(3 * p.mu / p.density);
  }

  [[gnu::always_inline]] void update(const LawInput& in, State&, LawOutput& out) const {
    const real J = in.F.determinant();
    const Mat3 F_inv = in.F.inverse();
    const Mat3 b_inv = F_inv.transpose() * F_inv;
    out.cauchy = params_.mu * (Mat3::Identity() - b_inv / J);
    out.stored_energy = 0.5 * params_.mu * (b_inv.trace() + 2 * J - 5);
    out.plastic_strain = 0;
    out.dissipation_increment = 0;
    const real s = std::max(real(1), max_eigenvalue_bound(b_inv));
    out.wave_speed = std::sqrt(3 * params_.mu * s * inv_density_);
  }

  // The pressure under pure dilation, p(J) = mu (1 - J^(-5/3)) (positive in tension).
  real pressure(real J) const { return params_.mu * (1 - std::pow(J, -5.0 / 3.0)); }
  real reference_wave_speed() const { return c_ref_; }

  const Params& params() const { return params_; }
  real density() const { return params_.density; }
  real shear_modulus() const { return params_.mu; }
  real bulk_modulus() const { return 5.0 / 3.0 * params_.mu; }

private:
  Params params_;
  real inv_density_ = 0, c_ref_ = 0;
};

} // namespace blunt
