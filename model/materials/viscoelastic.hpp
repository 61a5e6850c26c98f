// Viscoelastic<Base>: finite-strain linear viscoelasticity as a decorator over a hyperelastic
// base law (case-file: any hyperelastic law with `G1`..`G6`, `beta1`..`beta6`). The structure is
// FEBio's FEViscoElasticMaterial (Puso & Weiss 1998; FEBio Theory Manual, sec. "Viscoelasticity");
// the constants are LS-DYNA's absolute Prony moduli G_i and decay constants beta_i
// (MAT_077_H: S_v = int_0^t G(t - s) dE/ds ds with G(t) = sum_i G_i exp(-beta_i t)).
//
// With the Green-Lagrange strain E = (C - I)/2 and its deviator dev E = E - tr(E)/3 I, each term
// keeps the history h_i = int_0^t exp(-beta_i (t - s)) d(dev E)/ds ds, updated exactly for a
// strain rate constant over the step (Taylor, Pister & Goudreau 1970; Simo & Hughes 1998,
// ch. 10):
//   h_i^{n+1} = exp(-beta_i dt) h_i^n + g_i (dev E^{n+1} - dev E^n),
//   g_i = (1 - exp(-beta_i dt)) / (beta_i dt)   (-> 1 as beta_i dt -> 0)
//   S_v = sum_i 2 G_i h_i,   sigma = sigma_base + F S_v F^T / J
// h_i is the strain of the spring of Maxwell arm i (spring 2 G_i), so the arm stores
// G_i h_i:h_i and dissipates, over a step, G_i (h_i^n + h_i^{n+1}) : (Delta dev E - Delta h_i)
// (midpoint stress times dashpot strain increment); under a held strain this telescopes exactly
// to the loss of stored energy. Objective by construction: E and S_v are referential.
//
// A yielding arm (yield_i > 0) has a perfectly plastic slider in series with its spring and
// dashpot, as the flow element of the parallel-network models of amorphous polymers and soft
// tissue (Bergstrom & Boyce 1998, J Mech Phys Solids 46:931, network B; here rate-independent
// flow on top of the dashpot's): after the viscous update, the arm's stress S_i = 2 G_i h_i is
// returned radially onto the von Mises surface q_i = sqrt(3/2) |S_i| <= yield_i,
//   h_i <- h_i min(1, yield_i / q_i),
// which is exact for a linear spring (the flow direction is the trial stress's). With beta_i = 0
// the arm is elastic-perfectly plastic: a stiff initial response 2 G_i that levels off at the
// yield stress beyond a strain of about yield_i / (3 G_i). The dissipation below counts the
// slider's work with the dashpot's (the arm's non-elastic strain increment, dashpot plus
// slider). The yield acts on the referential (second Piola-Kirchhoff) stress of the arm, like its
// spring.
//
// Parameters: Base::Params + up to 6 terms {G_i [Pa] >= 0, beta_i [1/s] >= 0, yield_i [Pa] >= 0}.
// State: Base::State, dev E at the end of the last step, h_i (symmetric, 6 components each).
// Wave speed: the base's speed with the instantaneous viscous shear modulus sum_i G_i added,
//   c^2 = c_base^2 + 4/3 sum_i G_i s^2 / rho0, s = max(1, lambda_max(C)) (invariant bound).
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/law.hpp"
#include "model/materials/prony_term.hpp"
#include "model/materials/tensor_ops.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace blunt {

// The case-file keys of a Prony series (viscoelastic = { G1 = ..., beta1 = ..., ... }): name,
// unit, range, default, description; the ranges are checked against them, and only so.
namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec prony[] = {
    number("G1", dim::pressure, non_negative, 0.0, "Prony term 1: shear modulus"),
    number("G2", dim::pressure, non_negative, 0.0, "Prony term 2: shear modulus"),
    number("G3", dim::pressure, non_negative, 0.0, "Prony term 3: shear modulus"),
    number("G4", dim::pressure, non_negative, 0.0, "Prony term 4: shear modulus"),
    number("G5", dim::pressure, non_negative, 0.0, "Prony term 5: shear modulus"),
    number("G6", dim::pressure, non_negative, 0.0, "Prony term 6: shear modulus"),
    number("beta1", dim::rate, non_negative, 0.0, "Prony term 1: decay constant"),
    number("beta2", dim::rate, non_negative, 0.0, "Prony term 2: decay constant"),
    number("beta3", dim::rate, non_negative, 0.0, "Prony term 3: decay constant"),
    number("beta4", dim::rate, non_negative, 0.0, "Prony term 4: decay constant"),
    number("beta5", dim::rate, non_negative, 0.0, "Prony term 5: decay constant"),
    number("beta6", dim::rate, non_negative, 0.0, "Prony term 6: decay constant"),
    number("yield1", dim::pressure, non_negative, 0.0, "Prony term 1: yield stress (0: none)"),
    number("yield2", dim::pressure, non_negative, 0.0, "Prony term 2: yield stress (0: none)"),
    number("yield3", dim::pressure, non_negative, 0.0, "Prony term 3: yield stress (0: none)"),
    number("yield4", dim::pressure, non_negative, 0.0, "Prony term 4: yield stress (0: none)"),
    number("yield5", dim::pressure, non_negative, 0.0, "Prony term 5: yield stress (0: none)"),
    number("yield6", dim::pressure, non_negative, 0.0, "Prony term 6: yield stress (0: none)"),
};
} // namespace law_parameters

// Throws ParamRangeError ("G2", "beta1", "yield3", ...) for a term outside the declared ranges.
inline void check_prony_ranges(std::span<const PronyTerm> terms) {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    // past the declared terms: the same ranges as the last
    const std::string n = std::to_string(i < 6 ? i + 1 : 6);
    check_ranges(
        "viscoelastic", law_parameters::prony,
        {{"G" + n, terms[i].G}, {"beta" + n, terms[i].beta}, {"yield" + n, terms[i].yield}});
  }
}

template <class Base> class Viscoelastic {
public:
  static constexpr int max_terms = 6;
  static constexpr real sqrt_three_halves = 1.2247448713915890491; // von Mises q = sqrt(3/2)|s|

  struct Params {
    typename Base::Params base;
    std::array<PronyTerm, max_terms> terms{};
    int count = 0; // number of terms used
  };
  struct State {
    typename Base::State base{};
    Sym6 dev_E_prev{};               // dev E at t_n
    std::array<Sym6, max_terms> h{}; // history of each term
  };

  explicit Viscoelastic(const Params& p) : base_(p.base), params_(p) {
    if (p.count < 0 || p.count > max_terms)
      throw std::invalid_argument("viscoelastic: at most 6 Prony terms are supported.");
    check_prony_ranges(std::span<const PronyTerm>(p.terms.data(), p.count));
    real G_sum = 0;
    for (int i = 0; i < p.count; ++i) {
      G_sum += p.terms[i].G;
    }
    G_sum_ = G_sum;
    inv_density_ = 1 / base_.density();
    const real c0 = base_.reference_wave_speed();
    c_ref_ = std::sqrt(c0 * c0 + 4.0 / 3.0 * G_sum_ / base_.density());
  }

  Viscoelastic(const typename Base::Params& base, std::span<const PronyTerm> terms)
      : Viscoelastic(make_params(base, terms)) {}

  [[gnu::always_inline]] void update(const LawInput& in, State& s, LawOutput& out) const {
    base_.update(in, s.base, out);
    const Sym6 C = right_cauchy_green(in.F);
    const real mean_C = trace(C) * (1.0 / 3.0);
    Sym6 e, de; // dev E = dev(C) / 2 at t_{n+1}, and its increment over the step
    for (int k = 0; k < 6; ++k) {
      e[k] = 0.5 * (k < 3 ? C[k] - mean_C : C[k]);
      de[k] = e[k] - s.dev_E_prev[k];
    }

    Sym6 S{};
    real stored = 0, dissipated = 0;
    for (int i = 0; i < params_.count; ++i) {
      const real x = params_.terms[i].beta * in.dt;
      const auto [decay, g] = step_factors(x);
      const real Gi = params_.terms[i].G;
      Sym6& h = s.h[i];
      Sym6 h_new;
      for (int k = 0; k < 6; ++k)
        h_new[k] = decay * h[k] + g * de[k];
      if (const real yield = params_.terms[i].yield; yield > 0) { // the slider's radial return
        const real q = sqrt_three_halves * 2 * Gi * std::sqrt(ddot(h_new, h_new));
        const real f = std::min(real(1), yield / q); // q = 0: yield / 0 = inf, f = 1
        for (int k = 0; k < 6; ++k)
          h_new[k] *= f;
      }
      Sym6 h_mid, dashpot;
      for (int k = 0; k < 6; ++k) {
        h_mid[k] = h[k] + h_new[k];
        dashpot[k] = de[k] - (h_new[k] - h[k]);
        h[k] = h_new[k];
        S[k] += 2 * Gi * h_new[k];
      }
      stored += Gi * ddot(h, h);
      dissipated += Gi * ddot(h_mid, dashpot);
    }
    s.dev_E_prev = e;

    const real J = in.F.determinant();
    out.cauchy += to_mat3(push_forward(in.F, S)) * (1 / J);
    out.stored_energy += stored;
    out.dissipation_increment += dissipated;
    // s_C >= lambda_max(C) (invariant bound of tensor_ops.hpp, in Sym6 form)
    const real dev_C2 = std::max(ddot(C, C) - 3 * mean_C * mean_C, real(0));
    const real st = std::max(real(1), mean_C + std::sqrt(2.0 / 3.0 * dev_C2));
    const real c2 = out.wave_speed * out.wave_speed + 4.0 / 3.0 * G_sum_ * st * st * inv_density_;
    out.wave_speed = std::sqrt(std::max(c2, c_ref_ * c_ref_));
  }

  real pressure(real J) const { return base_.pressure(J); }
  real volumetric_energy(real J) const { return base_.volumetric_energy(J); }
  real reference_wave_speed() const { return c_ref_; }

  const Base& base() const { return base_; }
  const Params& params() const { return params_; }
  real density() const { return base_.density(); }
  real viscous_shear_modulus() const { return G_sum_; } // sum_i G_i

  struct StepFactors {
    real decay; // exp(-x)
    real g;     // (1 - exp(-x)) / x, -> 1 as x -> 0
  };
  // For x = beta dt below 1e-3 (the usual case in an impact: dt ~ 1e-7 s) a 5-term series
  // (relative error < x^5 / 720 < 2e-18) replaces expm1 and the division.
  static StepFactors step_factors(real x) {
    if (x < 1e-3) {
      const real g = 1 - x * (0.5 - x * ((1.0 / 6.0) - x * ((1.0 / 24.0) - x * (1.0 / 120.0))));
      return {1 - x * g, g};
    }
    const real em1 = std::expm1(-x);
    return {1 + em1, -em1 / x};
  }

private:
  static Params make_params(const typename Base::Params& base, std::span<const PronyTerm> terms) {
    if (terms.size() > static_cast<std::size_t>(max_terms))
      throw std::invalid_argument("viscoelastic: at most 6 Prony terms are supported.");
    Params p;
    p.base = base;
    p.count = static_cast<int>(terms.size());
    for (std::size_t i = 0; i < terms.size(); ++i)
      p.terms[i] = terms[i];
    return p;
  }

  Base base_;
  Params params_;
  real G_sum_ = 0, inv_density_ = 0, c_ref_ = 0;
};

} // namespace blunt
