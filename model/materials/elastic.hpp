// ElasticLaw: isotropic elasticity as a compressible, decoupled neo-Hookean solid (case-file law
// "elastic"; the counterpart of LS-DYNA *MAT_001 ELASTIC).
//
// Energy per reference volume (Holzapfel, Nonlinear Solid Mechanics, 2000, ch. 6, decoupled
// volumetric-isochoric response; Simo & Hughes, Computational Inelasticity, 1998, ch. 9):
//   W = mu/2 (Ibar1 - 3) + K/2 (J - 1)^2,   Ibar1 = tr(bbar),  bbar = J^(-2/3) F F^T
//   mu = E / (2 (1 + nu)),  K = E / (3 (1 - 2 nu))
// Cauchy stress:
//   sigma = (mu / J) dev(bbar) + p(J_vol) I,   p(J) = K (J - 1)   (positive in tension)
// The deviatoric part uses J = det F; the pressure uses LawInput::J_vol (det F on a plain tet,
// the nodal-averaged Jacobian on the locking-free tet).
//
// Why hyperelastic and not hypoelastic: LS-DYNA MAT_001 integrates a Jaumann rate of a linear
// law (LS-DYNA Theory Manual, material model 1). The hyperelastic form is path-independent,
// conserves energy exactly in a closed elastic cycle, is objective by construction (it depends
// on F only through bbar and J) and needs no incremental rotation; at small strain it equals
// MAT_001.
//
// Parameters (SI): density rho0 [kg/m^3], E [Pa] > 0, nu [1] in (-1, 0.5).
// State: none.
// Wave speed: c = sqrt((K_t + 4/3 G_t) / rho), rho = rho0 / J, K_t = K J_vol,
//   G_t = (mu / J) max(1, lambda_max(bbar)) (invariant bound), and never below the reference
//   speed sqrt((K + 4/3 mu) / rho0).
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/law.hpp"
#include "model/materials/quadratic_volumetric.hpp"
#include "model/materials/tensor_ops.hpp"

#include <cmath>
#include <stdexcept>

namespace blunt {

// The case-file parameters of "elastic" (its row of the law catalogue, law_registry.hpp): name,
// unit, range, default, description. The constructor checks the ranges against them, and only
// it does.
namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec elastic[] = {
    number("E", dim::pressure, positive, no_default, "Young's modulus"),
    number("nu", dim::none, poisson, no_default, "Poisson's ratio"),
};
} // namespace law_parameters

class ElasticLaw {
public:
  struct Params {
    real density = 0; // kg/m^3
    real E = 0;       // Young's modulus, Pa
    real nu = 0;      // Poisson's ratio
  };
  struct State {};

  explicit ElasticLaw(const Params& p) : params_(p) {
    check_density("elastic", p.density);
    check_ranges("elastic", law_parameters::elastic, {{"E", p.E}, {"nu", p.nu}});
    mu_ = p.E / (2 * (1 + p.nu));
    volumetric_ = QuadraticVolumetric(p.E / (3 * (1 - 2 * p.nu)));
    inv_density_ = 1 / p.density;
    c_ref_ = std::sqrt((volumetric_.bulk_modulus() + 4.0 / 3.0 * mu_) / p.density);
  }

  [[gnu::always_inline]] void update(const LawInput& in, State&, LawOutput& out) const {
    const real J = in.F.determinant();
    const real f = isochoric_factor(J);     // bbar = f b
    const Sym6 b = left_cauchy_green(in.F); // independent of f: overlaps with the cube root
    const real I1b = trace(b);
    const real I1 = f * I1b;
    assign_scaled_deviator_plus_pressure(b, mu_ * f / J, pressure(in.J_vol), out.cauchy);
    out.stored_energy = 0.5 * mu_ * (I1 - 3) + volumetric_.energy(in.J_vol);
    out.plastic_strain = 0;
    out.dissipation_increment = 0;
    // c^2 = (K_t + 4/3 G_t) J / rho0 with K_t = K J_vol, G_t = mu s / J, s >= lambda_max(bbar)
    const real dev2 = std::max(f * f * (ddot(b, b) - I1b * I1b * (1.0 / 3.0)), real(0));
    const real s = std::max(real(1), I1 * (1.0 / 3.0) + std::sqrt(2.0 / 3.0 * dev2));
    const real c2 =
        (volumetric_.wave_modulus_times_J(in.J_vol, J) + 4.0 / 3.0 * mu_ * s) * inv_density_;
    out.wave_speed = std::sqrt(std::max(c2, c_ref_ * c_ref_));
  }

  real pressure(real J) const { return volumetric_.pressure(J); }
  real reference_wave_speed() const { return c_ref_; }
  // The volumetric part of the stored energy, U(J) with p = dU/dJ (per reference volume).
  real volumetric_energy(real J) const { return volumetric_.energy(J); }
  const QuadraticVolumetric& volumetric() const { return volumetric_; }

  const Params& params() const { return params_; }
  real density() const { return params_.density; }
  real shear_modulus() const { return mu_; }
  real bulk_modulus() const { return volumetric_.bulk_modulus(); }

private:
  Params params_;
  QuadraticVolumetric volumetric_;
  real mu_ = 0, inv_density_ = 0, c_ref_ = 0;
};

} // namespace blunt
