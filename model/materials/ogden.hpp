// OgdenLaw: Ogden rubber with up to three terms, decoupled and nearly incompressible (case-file
// law "ogden"; LS-DYNA *MAT_077_O OGDEN_RUBBER with the constants MU_p, ALPHA_p given directly;
// LS-DYNA Keyword User's Manual vol. II, MAT_077_O; Ogden, Proc. R. Soc. Lond. A 326, 1972).
//
// Energy per reference volume (Holzapfel, Nonlinear Solid Mechanics, 2000, sec. 6.5):
//   W = sum_p (mu_p / alpha_p) (lbar1^alpha_p + lbar2^alpha_p + lbar3^alpha_p - 3)
//     + K (J - 1 - ln J)
//   lbar_a = J^(-1/3) lambda_a (isochoric principal stretches), lambda_a^2 the eigenvalues of
//   b = F F^T, n_a its orthonormal eigenvectors
//   G0 = 1/2 sum_p mu_p alpha_p (initial shear modulus),  K = 2 G0 (1 + nu) / (3 (1 - 2 nu))
//   (MAT_077_O derives its bulk modulus from PR and the initial shear modulus in this way)
// Cauchy stress, with the principal deviatoric Kirchhoff stresses
//   tau_a = sum_p mu_p (lbar_a^alpha_p - 1/3 sum_b lbar_b^alpha_p):
//   sigma = (1/J) sum_a tau_a n_a (x) n_a + p(J_vol) I,   p(J) = K (1 - 1/J)
// The deviatoric part uses J = det F; the pressure and its energy use LawInput::J_vol. With one
// term and alpha1 = 2 the law is the decoupled neo-Hookean solid with mu = mu1 (ElasticLaw up to
// the volumetric function).
//
// Principal decomposition, robust to repeated stretches: the eigenvalues of dev b come from
// Eigen's closed-form solver (SelfAdjointEigenSolver::computeDirect, eigenvalues only). The most
// distinct one, d (the largest in magnitude, as tr dev b = 0), is well conditioned even when the
// other two coincide, and so is its unit eigenvector n, the kernel of the rank-2 matrix
// dev b - d I (the largest cross product of two of its rows). The other two eigenvalues and
// their eigenspace come from the restriction to the plane normal to n,
// M = P dev(b) P + (d/2) P, P = I - n n^T, whose eigenvalues are -d/2 +- r/2, r = sqrt(2 M:M):
//   sum_a tau_a n_a (x) n_a = tau_n n (x) n + (tau_+ + tau_-)/2 P + (tau_+ - tau_-)/r M,
// where (tau_+ - tau_-)/r stays bounded as r -> 0 and M -> 0 with it, so coinciding stretches
// (F = I, F = diag(l, l, 1/l^2)) give the exact stress without an eigenvector of the degenerate
// pair, and the result is exactly deviatoric (tau_+ + tau_- = -tau_n).
//
// Parameters (SI): density rho0 [kg/m^3], nu [1] in [0, 0.5), mu1, mu2, mu3 [Pa], alpha1,
// alpha2, alpha3 [1] (non-zero where the matching mu_p is; a term with mu_p = 0 is dropped),
// with G0 > 0. State: none.
// Wave speed: c = sqrt((K + B) / rho0), never below the reference speed
// sqrt((K + 4/3 G0) / rho0). rho0 c^2 is the largest eigenvalue of J a(n) over unit n (a the
// spatial acoustic tensor); K = J_vol^2 p'(J_vol) is its volumetric part and B bounds the
// deviatoric one. In the principal frame, with the Kirchhoff tangent (Simo & Hughes,
// Computational Inelasticity, 1998, ch. 9; Holzapfel 2000, sec. 6.6)
//   S_ab = d tau_a / d ln lambda_b = sum_p mu_p alpha_p (L_pa delta_ab - (L_pa + L_pb) / 3
//          + mean_c(L_pc) / 3),   L_pa = lbar_a^alpha_p,
//   J c_aabb = S_ab - 2 tau_a delta_ab,
//   J c_abab = gamma_ab = (tau_a lambda_b^2 - tau_b lambda_a^2) / (lambda_a^2 - lambda_b^2),
// and n_a . n = nu_a, v the polarization, x_a = nu_a v_a:
//   v . J a v = gamma0 (|v|^2 + (nu . v)^2 / 3) + x . A' x + sum_a v_a^2 sum_b H_ab nu_b^2,
//   A' = S - 2 diag(tau) - 2 gamma0 (I - 1 1^T / 3) + [gamma_ab - gamma0]_(a != b),
//   H_aa = tau_a, H_ab = gamma_ab + tau_b - gamma0,
// so B = max(4/3 gamma0, gamma0) + max(max_a tau_a + max(lambda_max(A'), 0), max_ab H_ab).
// gamma_ab + tau_b = sum_p mu_p e_b (L_pa - L_pb) / (e_a - e_b), e = lbar^2, lies by the mean
// value theorem between sum_p (mu_p alpha_p / 2) min and max of {L_pa e_b / e_a, L_pb}: no
// divided difference is evaluated; the interval widths enter lambda_max(A') as a Frobenius-norm
// perturbation, lambda_max itself is bounded by min(Gershgorin, tr/3 + sqrt(2/3) |dev|).
// gamma0 = sum_p mu_p alpha_p (max_a L_pa + min_a L_pa) / 4. B = 4/3 G0 at the reference state.
#pragma once

#include "model/core/param_builders.hpp"
#include "model/materials/law.hpp"
#include "model/materials/tensor_ops.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blunt {

// The case-file parameters of "ogden" (its row of the law catalogue, law_registry.hpp): name,
// unit, range, default, description. The constructor checks the ranges against them, and only
// it does.
namespace law_parameters {
using namespace key_builders;
inline constexpr ParamSpec ogden[] = {
    number("nu", dim::none, poisson_rubber, no_default,
           "Poisson's ratio; sets K = 2 G0 (1 + nu) / (3 (1 - 2 nu)), G0 = sum_p mu_p alpha_p / 2"),
    number("mu1", dim::pressure, any, no_default,
           "Ogden term 1 modulus; G0 = (mu1 alpha1 + mu2 alpha2 + mu3 alpha3) / 2 > 0"),
    number("alpha1", dim::none, any, 2.0, "Ogden term 1 exponent (non-zero)"),
    number("mu2", dim::pressure, any, 0.0, "Ogden term 2 modulus; 0: no second term"),
    number("alpha2", dim::none, any, 2.0, "Ogden term 2 exponent (non-zero if mu2 is)"),
    number("mu3", dim::pressure, any, 0.0, "Ogden term 3 modulus; 0: no third term"),
    number("alpha3", dim::none, any, 2.0, "Ogden term 3 exponent (non-zero if mu3 is)"),
};
} // namespace law_parameters

class OgdenLaw {
public:
  static constexpr int max_terms = 3;

  struct Params {
    real density = 0;                        // kg/m^3
    real nu = 0;                             // Poisson's ratio (sets the bulk modulus)
    real mu1 = 0, mu2 = 0, mu3 = 0;          // Pa
    real alpha1 = 2, alpha2 = 2, alpha3 = 2; // dimensionless exponents
  };
  struct State {};

  explicit OgdenLaw(const Params& p) : params_(p) {
    check_density("ogden", p.density);
    check_ranges("ogden", law_parameters::ogden,
                 {{"nu", p.nu},
                  {"mu1", p.mu1},
                  {"mu2", p.mu2},
                  {"mu3", p.mu3},
                  {"alpha1", p.alpha1},
                  {"alpha2", p.alpha2},
                  {"alpha3", p.alpha3}});
    const std::array<real, max_terms> mu{p.mu1, p.mu2, p.mu3}, alpha{p.alpha1, p.alpha2, p.alpha3};
    real G0 = 0;
    for (int i = 0; i < max_terms; ++i) {
      if (mu[i] == 0) continue; // contributes nothing
      if (alpha[i] == 0)        // finite: checked with the ranges above
        throw std::invalid_argument("ogden: each exponent alpha_p of a term with mu_p != 0 must be "
                                    "finite and non-zero.");
      mu_[count_] = mu[i];
      half_alpha_[count_] = 0.5 * alpha[i];
      mu_over_alpha_[count_] = mu[i] / alpha[i];
      half_mu_alpha_[count_] = 0.5 * mu[i] * alpha[i];
      G0 += 0.5 * mu[i] * alpha[i];
      ++count_;
    }
    if (!(G0 > 0))
      throw std::invalid_argument("ogden: the initial shear modulus G0 = (mu1 alpha1 + mu2 alpha2 "
                                  "+ mu3 alpha3) / 2 must be positive.");
    G0_ = G0;
    K_ = 2 * G0_ * (1 + p.nu) / (3 * (1 - 2 * p.nu));
    inv_density_ = 1 / p.density;
    c_ref_ = std::sqrt((K_ + 4.0 / 3.0 * G0_) / p.density);
  }

  [[gnu::always_inline]] void update(const LawInput& in, State&, LawOutput& out) const {
    const real J = in.F.determinant();
    const real f = isochoric_factor(J); // bbar = f b
    const Sym6 b = left_cauchy_green(in.F);
    const real mean_b = trace(b) * (1.0 / 3.0);
    Mat3 D; // dev b
    D << b[0] - mean_b, b[5], b[4], b[5], b[1] - mean_b, b[3], b[4], b[3], b[2] - mean_b;

    // n: unit eigenvector of the most distinct eigenvalue of dev b; the other two eigenvalues
    // from the restriction M to the plane normal to n (see the header comment)
    Eigen::SelfAdjointEigenSolver<Mat3> eigen;
    eigen.computeDirect(D, Eigen::EigenvaluesOnly);
    const Vec3& ev = eigen.eigenvalues(); // ascending
    Mat3 T = D;
    T.diagonal().array() -= ev[2] - ev[1] > ev[1] - ev[0] ? ev[2] : ev[0];
    const Vec3 k0 = T.row(1).transpose().cross(T.row(2).transpose());
    const Vec3 k1 = T.row(2).transpose().cross(T.row(0).transpose());
    const Vec3 k2 = T.row(0).transpose().cross(T.row(1).transpose());
    const real q0 = k0.squaredNorm(), q1 = k1.squaredNorm(), q2 = k2.squaredNorm();
    const real q_max = std::max({q0, q1, q2});
    // q_max = 0 only for dev b = 0 (all stretches equal), where any unit n serves
    const Vec3 n = q_max > 0 ? Vec3((q0 == q_max   ? k0
                                     : q1 == q_max ? k1
                                                   : k2) /
                                    std::sqrt(q_max))
                             : Vec3::UnitX();
    const Vec3 Dn = D * n;
    const real d = n.dot(Dn);
    Mat3 M = D - n * Dn.transpose() - Dn * n.transpose() + (0.5 * d) * (n * n.transpose());
    M.diagonal().array() += 0.5 * d;
    const real r = std::sqrt(2 * ddot(M, M));

    // Isochoric squared stretches lbar_a^2: e[0] along n, e[1] >= e[2] in the plane normal to
    // n. The smallest (e[0] when d < 0, else e[2]) has its logarithm from e0 e1 e2 = 1: one log
    // fewer, and no cancellation in a strongly compressed direction.
    const std::array<real, 3> e{f * (mean_b + d), f * (mean_b - 0.5 * d + 0.5 * r),
                                f * (mean_b - 0.5 * d - 0.5 * r)};
    const int lowest = d < 0 ? 0 : 2, first = d < 0 ? 1 : 0, second = 1 + (d < 0);
    std::array<real, 3> log_e;
    log_e[first] = std::log(std::max(e[first], real(1e-300)));
    log_e[second] = std::log(std::max(e[second], real(1e-300)));
    log_e[lowest] = -(log_e[first] + log_e[second]);

    // Pairs (large, small) of e for the shear-modulus bounds of the wave speed.
    constexpr int pair_a[3] = {0, 0, 1}, pair_b[3] = {1, 2, 2};
    std::array<int, 3> big, small;
    std::array<real, 3> ratio; // e_small / e_big <= 1
    for (int q = 0; q < 3; ++q) {
      const bool swap = e[pair_a[q]] < e[pair_b[q]];
      big[q] = swap ? pair_b[q] : pair_a[q];
      small[q] = swap ? pair_a[q] : pair_b[q];
      ratio[q] = e[small[q]] / std::max(e[big[q]], real(1e-300));
    }

    // tau: principal deviatoric Kirchhoff stresses; S_ab = d tau_a / d ln lambda_b
    //   = sum_p mu_p alpha_p (L_a delta_ab - (L_a + L_b) / 3 + mean(L) / 3);
    // [lo, hi]_q: bounds of gamma_ab + tau_b for the pair q = (a, b)
    std::array<real, 3> tau{0, 0, 0}, lo{0, 0, 0}, hi{0, 0, 0};
    std::array<real, 6> S{0, 0, 0, 0, 0, 0}; // 00 11 22 12 02 01
    real W_dev = 0, gamma0 = 0;
    for (int p = 0; p < count_; ++p) {
      std::array<real, 3> L;
      for (int a = 0; a < 3; ++a)
        L[a] = std::exp(half_alpha_[p] * log_e[a]); // lbar_a^alpha_p
      const real sum_L = L[0] + L[1] + L[2], mean_L = sum_L * (1.0 / 3.0);
      for (int a = 0; a < 3; ++a)
        tau[a] += mu_[p] * (L[a] - mean_L);
      W_dev += mu_over_alpha_[p] * (sum_L - 3);
      const real m = half_mu_alpha_[p], m2 = 2 * m, m23 = m2 * (1.0 / 3.0);
      for (int a = 0; a < 3; ++a)
        S[a] += m2 * L[a] - m23 * (2 * L[a] - mean_L);
      S[3] -= m23 * (L[1] + L[2] - mean_L);
      S[4] -= m23 * (L[0] + L[2] - mean_L);
      S[5] -= m23 * (L[0] + L[1] - mean_L);
      gamma0 += 0.5 * m * (std::max({L[0], L[1], L[2]}) + std::min({L[0], L[1], L[2]}));
      for (int q = 0; q < 3; ++q) {
        const real u = m * L[big[q]] * ratio[q], v = m * L[small[q]];
        lo[q] += std::min(u, v);
        hi[q] += std::max(u, v);
      }
    }

    // sum_a tau_a n_a (x) n_a; tau_+ + tau_- = -tau_n keeps it exactly deviatoric
    const real s = r > 1e-100 ? (tau[1] - tau[2]) / r : real(0);
    const real inv_J = 1 / J, pressure_J = pressure(in.J_vol);
    const real c_n = 1.5 * tau[0] * inv_J, c_s = s * inv_J, c_i = -0.5 * tau[0] * inv_J;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        const real v = c_n * n[i] * n[j] + c_s * M(i, j) + (i == j ? c_i + pressure_J : real(0));
        out.cauchy(i, j) = v;
        out.cauchy(j, i) = v;
      }
    const real x = in.J_vol - 1;
    out.stored_energy = W_dev + K_ * (x - std::log1p(x));
    out.plastic_strain = 0;
    out.dissipation_increment = 0;

    // rho0 c^2 <= K + B (see the header comment). A = C' + Gamma'_mid with
    // C' = S - 2 diag(tau) - 2 gamma0 P and Gamma'_ab the mid value of gamma_ab - gamma0 (a != b);
    // w: half-widths of the gamma_ab intervals.
    real A[3][3];
    const real g0_23 = 2 * gamma0 * (1.0 / 3.0);
    for (int a = 0; a < 3; ++a)
      A[a][a] = S[a] - 2 * tau[a] - 2 * gamma0 + g0_23;
    real w2 = 0, H_max = -std::numeric_limits<real>::infinity();
    constexpr int s_index[3] = {5, 4, 3}; // S entry of the pairs (0,1), (0,2), (1,2)
    for (int q = 0; q < 3; ++q) {
      const real g_mid = 0.5 * (lo[q] + hi[q]) - tau[small[q]] - gamma0;
      const real v = S[s_index[q]] + g0_23 + g_mid;
      A[pair_a[q]][pair_b[q]] = A[pair_b[q]][pair_a[q]] = v;
      const real w = 0.5 * (hi[q] - lo[q]);
      w2 += w * w;
      // H_ab for both orders: gamma_ab + tau_big = (gamma_ab + tau_small) + tau_big - tau_small
      H_max = std::max(H_max, hi[q] - gamma0 + std::max(tau[big[q]] - tau[small[q]], real(0)));
    }
    real gersh = -std::numeric_limits<real>::infinity();
    for (int a = 0; a < 3; ++a)
      gersh = std::max(gersh, A[a][a] + std::abs(A[a][(a + 1) % 3]) + std::abs(A[a][(a + 2) % 3]));
    const real tr_A = A[0][0] + A[1][1] + A[2][2];
    const real dev_A2 =
        std::max(A[0][0] * A[0][0] + A[1][1] * A[1][1] + A[2][2] * A[2][2] +
                     2 * (A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[1][2] * A[1][2]) -
                     tr_A * tr_A * (1.0 / 3.0),
                 real(0));
    const real inv_bound = tr_A * (1.0 / 3.0) + std::sqrt(2.0 / 3.0 * dev_A2);
    const real lam = std::max(std::min(gersh, inv_bound) + std::sqrt(2 * w2), real(0));
    const real tau_max = std::max({tau[0], tau[1], tau[2]});
    const real B = (gamma0 > 0 ? 4.0 / 3.0 * gamma0 : gamma0) + std::max(tau_max + lam, H_max);
    const real c2 = (K_ + B) * inv_density_;
    out.wave_speed = std::sqrt(std::max(c2, c_ref_ * c_ref_));
  }

  real pressure(real J) const { return K_ * (1 - 1 / J); }
  real reference_wave_speed() const { return c_ref_; }
  // The volumetric part of the stored energy, U(J) with p = dU/dJ (per reference volume).
  real volumetric_energy(real J) const { return K_ * (J - 1 - std::log(J)); }

  const Params& params() const { return params_; }
  real density() const { return params_.density; }
  real shear_modulus() const { return G0_; }
  real bulk_modulus() const { return K_; }
  int term_count() const { return count_; } // terms with mu_p != 0

private:
  Params params_;
  std::array<real, max_terms> mu_{}, half_alpha_{}, mu_over_alpha_{}, half_mu_alpha_{};
  int count_ = 0;
  real G0_ = 0, K_ = 0, inv_density_ = 0, c_ref_ = 0;
};

} // namespace blunt
