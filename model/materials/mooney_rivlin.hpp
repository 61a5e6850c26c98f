// MooneyRivlinLaw: second-order polynomial hyperelasticity, decoupled and nearly incompressible
// (case-file law "mooney_rivlin"; LS-DYNA *MAT_077_H HYPERELASTIC_RUBBER with N = 0, i.e. the
// Cij given directly; LS-DYNA Keyword User's Manual vol. II, MAT_077_H).
//
// Energy per reference volume (Holzapfel, Nonlinear Solid Mechanics, 2000, ch. 6):
//   W = C10 (Ibar1 - 3) + C01 (Ibar2 - 3) + C20 (Ibar1 - 3)^2 + C02 (Ibar2 - 3)^2
//     + C11 (Ibar1 - 3)(Ibar2 - 3) + K/2 (J - 1)^2
//   bbar = J^(-2/3) F F^T,  Ibar1 = tr bbar,  Ibar2 = (Ibar1^2 - tr bbar^2) / 2
//   K = 2 G0 (1 + nu) / (3 (1 - 2 nu)),  G0 = 2 (C10 + C01)
//   (the small-strain relation K = E / (3 (1 - 2 nu)) with E = 2 G0 (1 + nu); MAT_077_H derives
//   its bulk modulus from PR and the initial shear modulus in the same way)
// Cauchy stress, with W1 = dW/dIbar1, W2 = dW/dIbar2:
//   sigma = (2 / J) dev[(W1 + Ibar1 W2) bbar - W2 bbar^2] + p(J_vol) I,   p(J) = K (J - 1)
//   W1 = C10 + 2 C20 (Ibar1 - 3) + C11 (Ibar2 - 3),  W2 = C01 + 2 C02 (Ibar2 - 3) + C11 (Ibar1 - 3)
// The deviatoric part uses J = det F; the pressure uses LawInput::J_vol.
//
// Parameters (SI): density [kg/m^3], nu [1] in [0, 0.5), C10, C01, C20, C02, C11 [Pa] with
// C10 + C01 > 0. State: none.
// Wave speed: c = sqrt((K_t + 4/3 G_t) / rho), rho = rho0 / J, K_t = K J_vol and a conservative
// current shear tangent
//   G_t = [2 s (|W1| + s |W2|) + 3 (|W11| a^2 + |W12| (a^2 + b^2) + |W22| b^2)] / J,
// where s >= lambda_max(bbar) (invariant bound, see tensor_ops.hpp), a = |dev bbar|,
// b = |dev(Ibar1 bbar - bbar^2)| and Wkl are the second derivatives of W (the Ibar1, Ibar2
// directions of the Kirchhoff stress are 2 dev bbar and 2 dev(Ibar1 bbar - bbar^2)). G_t = G0 at
// the reference state, and c is never below the reference speed sqrt((K + 4/3 G0) / rho0).
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/law.hpp"
#include "model/materials/quadratic_volumetric.hpp"
#include "model/materials/tensor_ops.hpp"

#include <cmath>
#include <stdexcept>

namespace blunt {

// The case-file parameters of "mooney_rivlin" (its row of the law catalogue, law_registry.hpp):
// name, unit, range, default, description. The constructor checks the ranges against them, and only
// it does.
namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec mooney_rivlin[] = {
    number("nu", dim::none, poisson_rubber, no_default,
           "Poisson's ratio; sets K = 2 G0 (1 + nu) / (3 (1 - 2 nu)), G0 = 2 (C10 + C01)"),
    number("C10", dim::pressure, any, no_default, "coefficient of (Ibar1 - 3); C10 + C01 > 0"),
    number("C01", dim::pressure, any, no_default, "coefficient of (Ibar2 - 3)"),
    number("C20", dim::pressure, any, 0.0, "coefficient of (Ibar1 - 3)^2"),
    number("C02", dim::pressure, any, 0.0, "coefficient of (Ibar2 - 3)^2"),
    number("C11", dim::pressure, any, 0.0, "coefficient of (Ibar1 - 3)(Ibar2 - 3)"),
};
} // namespace law_parameters

class MooneyRivlinLaw {
public:
  struct Params {
    real density = 0;                                 // kg/m^3
    real nu = 0;                                      // Poisson's ratio (sets the bulk modulus)
    real C10 = 0, C01 = 0, C20 = 0, C02 = 0, C11 = 0; // Pa
  };
  struct State {};

  explicit MooneyRivlinLaw(const Params& p) : params_(p) {
    check_density("mooney_rivlin", p.density);
    check_ranges("mooney_rivlin", law_parameters::mooney_rivlin,
                 {{"nu", p.nu},
                  {"C10", p.C10},
                  {"C01", p.C01},
                  {"C20", p.C20},
                  {"C02", p.C02},
                  {"C11", p.C11}});
    G0_ = 2 * (p.C10 + p.C01);
    if (!(G0_ > 0))
      throw std::invalid_argument("mooney_rivlin: C10 + C01 must be positive (it is half the "
                                  "initial shear modulus).");
    volumetric_ = QuadraticVolumetric(2 * G0_ * (1 + p.nu) / (3 * (1 - 2 * p.nu)));
    inv_density_ = 1 / p.density;
    c_ref_ = std::sqrt((volumetric_.bulk_modulus() + 4.0 / 3.0 * G0_) / p.density);
  }

  [[gnu::always_inline]] void update(const LawInput& in, State&, LawOutput& out) const {
    const Params& c = params_;
    const real J = in.F.determinant();
    const real f = isochoric_factor(J), f2 = f * f; // bbar = f b
    // b and b^2 do not depend on f, so they overlap with the cube root
    const Sym6 b = left_cauchy_green(in.F);
    const Sym6 bb = square(b);
    const real I1b = trace(b), tr_bb = trace(bb);
    const real I1 = f * I1b;                        // Ibar1
    const real I2 = 0.5 * f2 * (I1b * I1b - tr_bb); // Ibar2
    const real d1 = I1 - 3, d2 = I2 - 3;
    const real W1 = c.C10 + 2 * c.C20 * d1 + c.C11 * d2;
    const real W2 = c.C01 + 2 * c.C02 * d2 + c.C11 * d1;
    // (W1 + Ibar1 W2) bbar - W2 bbar^2 = f (W1 + Ibar1 W2) b - f^2 W2 b^2
    const real kb = f * (W1 + I1 * W2), kbb = f2 * W2;
    Sym6 A, X; // X = Ibar1 bbar - bbar^2, up to the factor f^2: X = I1b b - b^2
    for (int k = 0; k < 6; ++k) {
      A[k] = kb * b[k] - kbb * bb[k];
      X[k] = I1b * b[k] - bb[k];
    }
    assign_scaled_deviator_plus_pressure(A, 2.0 / J, pressure(in.J_vol), out.cauchy);
    out.stored_energy = c.C10 * d1 + c.C01 * d2 + c.C20 * d1 * d1 + c.C02 * d2 * d2 +
                        c.C11 * d1 * d2 + volumetric_.energy(in.J_vol);
    out.plastic_strain = 0;
    out.dissipation_increment = 0;

    // c^2 = (K_t + 4/3 G_t) J / rho0 with K_t = K J_vol and G_t J = 2 s (|W1| + s |W2|)
    //   + 3 (|W11| a^2 + |W12| (a^2 + b^2) + |W22| b^2)   (2 a b <= a^2 + b^2)
    const real trX = trace(X);
    const real a2 = std::max(f2 * (tr_bb - I1b * I1b * (1.0 / 3.0)), real(0)); // |dev bbar|^2
    const real b2 = std::max(f2 * f2 * (ddot(X, X) - trX * trX * (1.0 / 3.0)), real(0));
    const real s = std::max(real(1), I1 * (1.0 / 3.0) + std::sqrt(2.0 / 3.0 * a2)); // >= lambda_max
    const real GJ =
        2 * s * (std::abs(W1) + s * std::abs(W2)) +
        3 * (2 * std::abs(c.C20) * a2 + std::abs(c.C11) * (a2 + b2) + 2 * std::abs(c.C02) * b2);
    const real c2 = (volumetric_.wave_modulus_times_J(in.J_vol, J) + 4.0 / 3.0 * GJ) * inv_density_;
    out.wave_speed = std::sqrt(std::max(c2, c_ref_ * c_ref_));
  }

  real pressure(real J) const { return volumetric_.pressure(J); }
  real reference_wave_speed() const { return c_ref_; }
  // The volumetric part of the stored energy, U(J) with p = dU/dJ (per reference volume).
  real volumetric_energy(real J) const { return volumetric_.energy(J); }
  const QuadraticVolumetric& volumetric() const { return volumetric_; }

  const Params& params() const { return params_; }
  real density() const { return params_.density; }
  real shear_modulus() const { return G0_; }
  real bulk_modulus() const { return volumetric_.bulk_modulus(); }

private:
  Params params_;
  QuadraticVolumetric volumetric_;
  real G0_ = 0, inv_density_ = 0, c_ref_ = 0;
};

} // namespace blunt
