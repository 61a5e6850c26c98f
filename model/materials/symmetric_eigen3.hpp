// Symmetric 3x3 tensors as six components (xx, yy, zz, yz, xz, xy) and general ones as nine
// (row-major), with the operations the corotational plasticity laws need, written once over a
// number type `Ops::Real` (scalar_ops.hpp: one element, or one per SIMD lane), so that a lane
// repeats the scalar arithmetic operation for operation.
//
// The eigen decomposition is the cyclic Jacobi method with a fixed number of sweeps (Golub & Van
// Loan, Matrix Computations, 4th ed., 2013, sec. 8.5.2-8.5.3; the rotation in the stable form of
// Rutishauser 1966 / Numerical Recipes sec. 11.1): no branch on the data, so W elements run it
// together, and it stays accurate where eigenvalues coincide, as they do for every element near
// its reference shape (C = I). Cyclic Jacobi converges quadratically: on a million random
// deformation gradients of each kind (stretches e^N(0,1), F = I + N(0, 0.5), near-identity, a
// double eigenvalue) the off-diagonal left after three sweeps was at most 1.2e-5 of |C| and after
// four 5.6e-16 (rounding), so kJacobiSweeps = 4 (tests/unit/test_symmetric_eigen3.cpp).
//
// The Hencky kinematics (Simo & Hughes, Computational Inelasticity, 1998, ch. 9; Eterovic & Bathe
// 1990): C = F^T F = sum_a lambda_a^2 N_a N_a^T, ln U = sum_a ln(lambda_a) N_a N_a^T (unrotated
// frame), R = F U^-1. Requires det F > 0.
//
// Templates only, and to be included only by source files and by lane headers that an
// instruction-set translation unit includes after its `#pragma GCC target` (see lanes.hpp): a
// template takes the instruction set of the place it is defined, so one defined before that
// pragma could not inline the lane operations.
#pragma once

#include "model/materials/tensor_arrays.hpp"

#include <array>
#include <cmath>

namespace blunt {

inline constexpr int kJacobiSweeps = 4;

template <class Ops> struct SymmetricEigen3 {
  using R = typename Ops::Real;
  std::array<R, 3> value;
  Full9<R> vector; // column a is the unit eigenvector of value[a]
};

template <class R> [[gnu::always_inline]] inline R sym6_trace(const Sym6T<R>& a) {
  return a[0] + a[1] + a[2];
}

// A : B
template <class R> [[gnu::always_inline]] inline R sym6_ddot(const Sym6T<R>& a, const Sym6T<R>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

// dev A = A - (tr A / 3) I
template <class R> [[gnu::always_inline]] inline Sym6T<R> sym6_deviator(const Sym6T<R>& a) {
  const R mean = sym6_trace(a) * (1.0 / 3.0);
  return {a[0] - mean, a[1] - mean, a[2] - mean, a[3], a[4], a[5]};
}

// C = F^T F
template <class R> [[gnu::always_inline]] inline Sym6T<R> right_cauchy_green9(const Full9<R>& F) {
  const auto col = [&](int i, int j) {
    return F[i] * F[j] + F[3 + i] * F[3 + j] + F[6 + i] * F[6 + j];
  };
  return {col(0, 0), col(1, 1), col(2, 2), col(1, 2), col(0, 2), col(0, 1)};
}

// det F along the first row (as Eigen's 3x3 determinant, Eigen/src/LU/Determinant.h).
template <class R> [[gnu::always_inline]] inline R determinant9(const Full9<R>& F) {
  return F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
         F[2] * (F[3] * F[7] - F[4] * F[6]);
}

// Q S Q^T for a general Q and a symmetric S.
template <class R>
[[gnu::always_inline]] inline Sym6T<R> sym6_congruence(const Full9<R>& Q, const Sym6T<R>& S) {
  const Full9<R> Sm{S[0], S[5], S[4], S[5], S[1], S[3], S[4], S[3], S[2]};
  Full9<R> T; // Q S
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      T[3 * i + j] = Q[3 * i] * Sm[j] + Q[3 * i + 1] * Sm[3 + j] + Q[3 * i + 2] * Sm[6 + j];
  const auto entry = [&](int i, int j) {
    return T[3 * i] * Q[3 * j] + T[3 * i + 1] * Q[3 * j + 1] + T[3 * i + 2] * Q[3 * j + 2];
  };
  return {entry(0, 0), entry(1, 1), entry(2, 2), entry(1, 2), entry(0, 2), entry(0, 1)};
}

// sum_a f_a N_a N_a^T from an eigen decomposition.
template <class Ops>
[[gnu::always_inline]] inline Sym6T<typename Ops::Real>
spectral_sum(const SymmetricEigen3<Ops>& e, const std::array<typename Ops::Real, 3>& f) {
  const auto& N = e.vector;
  const auto entry = [&](int i, int j) {
    return N[3 * i] * N[3 * j] * f[0] + N[3 * i + 1] * N[3 * j + 1] * f[1] +
           N[3 * i + 2] * N[3 * j + 2] * f[2];
  };
  return {entry(0, 0), entry(1, 1), entry(2, 2), entry(1, 2), entry(0, 2), entry(0, 1)};
}

// One Jacobi rotation in the (p, q) plane: the angle that zeroes a_pq, t = tan(angle) the
// smaller root of t^2 + 2 theta t - 1 = 0, theta = (a_qq - a_pp) / (2 a_pq) (t = 0 where a_pq
// is already 0), applied to a (A <- J^T A J) and accumulated in v (V <- V J).
template <class Ops, int p, int q>
[[gnu::always_inline]] inline void jacobi_rotation(Sym6T<typename Ops::Real>& a,
                                                   Full9<typename Ops::Real>& v) {
  using R = typename Ops::Real;
  constexpr int pq = sym6_off_diagonal(p, q), r = 3 - p - q;
  constexpr int rp = sym6_off_diagonal(r, p), rq = sym6_off_diagonal(r, q);
  const R zero{}, one = zero + 1;
  const R apq = a[pq];
  const auto none = apq == zero;
  const R theta = (a[q] - a[p]) / (2.0 * Ops::select(none, one, apq));
  const R t_abs = one / (Ops::abs(theta) + Ops::sqrt(theta * theta + 1.0));
  const R t = Ops::select(none, zero, Ops::select(theta < zero, -t_abs, t_abs));
  const R c = one / Ops::sqrt(t * t + 1.0), s = t * c;
  a[p] = a[p] - t * apq;
  a[q] = a[q] + t * apq;
  a[pq] = zero;
  const R arp = a[rp], arq = a[rq];
  a[rp] = c * arp - s * arq;
  a[rq] = s * arp + c * arq;
  for (int k = 0; k < 3; ++k) {
    const R vp = v[3 * k + p], vq = v[3 * k + q];
    v[3 * k + p] = c * vp - s * vq;
    v[3 * k + q] = s * vp + c * vq;
  }
}

template <class Ops>
[[gnu::always_inline]] inline SymmetricEigen3<Ops> symmetric_eigen3(Sym6T<typename Ops::Real> a,
                                                                    int sweeps = kJacobiSweeps) {
  using R = typename Ops::Real;
  const R zero{}, one = zero + 1;
  SymmetricEigen3<Ops> e;
  e.vector = {one, zero, zero, zero, one, zero, zero, zero, one};
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    jacobi_rotation<Ops, 0, 1>(a, e.vector);
    jacobi_rotation<Ops, 0, 2>(a, e.vector);
    jacobi_rotation<Ops, 1, 2>(a, e.vector);
  }
  e.value = {a[0], a[1], a[2]};
  return e;
}

template <class Ops> struct HenckyKinematics9 {
  Sym6T<typename Ops::Real> log_U; // Hencky strain ln U, unrotated frame
  Full9<typename Ops::Real> R;     // rotation of F = R U
};

template <class Ops>
[[gnu::always_inline]] inline HenckyKinematics9<Ops>
hencky_kinematics9(const Full9<typename Ops::Real>& F) {
  using R = typename Ops::Real;
  const SymmetricEigen3<Ops> e = symmetric_eigen3<Ops>(right_cauchy_green9(F));
  std::array<R, 3> log_stretch, inv_stretch;
  for (int a = 0; a < 3; ++a) {
    log_stretch[a] = 0.5 * Ops::each(e.value[a], [](double c) { return std::log(c); });
    inv_stretch[a] = 1.0 / Ops::sqrt(e.value[a]);
  }
  HenckyKinematics9<Ops> k;
  k.log_U = spectral_sum(e, log_stretch);
  const Sym6T<R> U_inv = spectral_sum(e, inv_stretch);
  const Full9<R> Um{U_inv[0], U_inv[5], U_inv[4], U_inv[5], U_inv[1],
                    U_inv[3], U_inv[4], U_inv[3], U_inv[2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      k.R[3 * i + j] = F[3 * i] * Um[j] + F[3 * i + 1] * Um[3 + j] + F[3 * i + 2] * Um[6 + j];
  return k;
}

} // namespace blunt
