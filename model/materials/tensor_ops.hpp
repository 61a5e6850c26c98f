// Small tensor helpers shared by the material laws: deviators, double contractions, a cheap
// upper bound on the largest eigenvalue, and a symmetric 6-component store for law state.
// Everything is inline and allocation-free; the laws call these from the element loop.
#pragma once

#include "model/core/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace blunt {

// dev A = A - (tr A / 3) I
inline Mat3 deviator(const Mat3& A) {
  Mat3 d = A;
  d.diagonal().array() -= A.trace() / 3.0;
  return d;
}

// A : B = A_ij B_ij
inline real ddot(const Mat3& A, const Mat3& B) { return (A.array() * B.array()).sum(); }

// |dev A|^2 = A:A - (tr A)^2 / 3, without forming dev A.
inline real deviator_norm_squared(const Mat3& A) {
  const real t = A.trace();
  return std::max(ddot(A, A) - t * t / 3.0, real(0));
}

// Upper bound on the largest eigenvalue of a symmetric 3x3 matrix from its invariants:
// lambda_max <= tr A / 3 + sqrt(2/3) |dev A| (eigenvalue deviations d_i from the mean have
// sum d_i = 0 and sum d_i^2 = |dev A|^2, so max d_i <= sqrt(2/3) |dev A|; equality when the
// other two eigenvalues are equal). Rotation-invariant, exact at A = I; used for conservative
// wave-speed estimates.
inline real max_eigenvalue_bound(const Mat3& A) {
  return A.trace() / 3.0 + std::sqrt(2.0 / 3.0 * deviator_norm_squared(A));
}

// J^(-2/3) for J > 0 (the isochoric scaling of the Cauchy-Green tensors).
inline real isochoric_factor(real J) {
  const real r = 1.0 / std::cbrt(J);
  return r * r;
}

// Symmetric tensor stored as its six independent tensor components (xx, yy, zz, yz, xz, xy),
// not engineering shear: used for per-element history so that state is 6 doubles, not 9.
using Sym6 = std::array<real, 6>;

inline Sym6 to_sym6(const Mat3& A) {
  return {A(0, 0), A(1, 1), A(2, 2), 0.5 * (A(1, 2) + A(2, 1)), 0.5 * (A(0, 2) + A(2, 0)),
          0.5 * (A(0, 1) + A(1, 0))};
}

inline Mat3 to_mat3(const Sym6& a) {
  Mat3 A;
  A << a[0], a[5], a[4], a[5], a[1], a[3], a[4], a[3], a[2];
  return A;
}

// a : b for two symmetric tensors in Sym6 form (shear components count twice).
inline real ddot(const Sym6& a, const Sym6& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

} // namespace blunt
