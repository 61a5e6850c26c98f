// Helpers for the material-law tests: drive one law at one point with nothing but matrices
// (STYLE.md habit 3), rotations, a bisection root finder and a hand-derived principal-stretch
// form of the second-order Mooney-Rivlin Cauchy stress (the neo-Hookean law is its C10 = mu/2
// case). Nothing here calls the code under test to produce an expected value.
#pragma once

#include "model/materials/law.hpp"
#include "model/materials/ogden.hpp"

#include <cmath>
#include <functional>

namespace blunt::test {

inline constexpr double pi = 3.14159265358979323846;

// A three-term Ogden set with a negative exponent, the hard case for the spectral stress.
inline OgdenLaw three_term_ogden(real nu) {
  return OgdenLaw({.density = 1000,
                   .nu = nu,
                   .mu1 = 3000,
                   .mu2 = -500,
                   .mu3 = 200,
                   .alpha1 = 3,
                   .alpha2 = -2,
                   .alpha3 = 8});
}

// One step of `law` from its state `s` to F; J_vol = det F unless given. The tests spell out
// the previous F of the path they drive, but it is not an input: laws keep the history they
// need in their State.
template <class Law>
LawOutput step(const Law& law, typename Law::State& s, const Mat3& F, const Mat3& /*F_prev*/,
               real dt, real J_vol = 0) {
  LawInput in{F, J_vol > 0 ? J_vol : F.determinant(), dt};
  LawOutput out;
  law.update(in, s, out);
  return out;
}

// A fresh-state evaluation (for path-independent laws).
template <class Law> LawOutput evaluate(const Law& law, const Mat3& F, real J_vol = 0) {
  typename Law::State s{};
  return step(law, s, F, Mat3::Identity(), 1e-6, J_vol);
}

// Rotation by `angle` about the unit vector along `axis` (Rodrigues).
inline Mat3 rotation(Vec3 axis, real angle) {
  axis.normalize();
  Mat3 K;
  K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  return Mat3::Identity() + std::sin(angle) * K + (1 - std::cos(angle)) * K * K;
}

// Root of a function that changes sign on [lo, hi], by bisection to machine precision.
inline real bisect(const std::function<real(real)>& f, real lo, real hi) {
  real f_lo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 4e-16 * std::abs(hi); ++i) {
    const real mid = 0.5 * (lo + hi);
    const real f_mid = f(mid);
    if ((f_mid < 0) == (f_lo < 0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Coefficients of W = C10 (I1-3) + C01 (I2-3) + C20 (I1-3)^2 + C02 (I2-3)^2 + C11 (I1-3)(I2-3)
// + K/2 (J-1)^2 in the isochoric invariants.
struct PolynomialEnergy {
  real C10 = 0, C01 = 0, C20 = 0, C02 = 0, C11 = 0, K = 0;
};

// Principal Cauchy stresses for principal stretches l1, l2, l3, from
// sigma_i = (lambda_i / J) dW/dlambda_i, with (a_i = lambda_i^2, A = a1 + a2 + a3)
//   lambda_i dIbar1/dlambda_i = 2 J^(-2/3) a_i - 2/3 Ibar1
//   lambda_i dIbar2/dlambda_i = 2 J^(-4/3) a_i (A - a_i) - 4/3 Ibar2
//   lambda_i dJ/dlambda_i = J
inline Vec3 principal_cauchy(const PolynomialEnergy& w, real l1, real l2, real l3) {
  const Vec3 a(l1 * l1, l2 * l2, l3 * l3);
  const real J = l1 * l2 * l3;
  const real A = a.sum();
  const real j23 = std::pow(J, -2.0 / 3.0), j43 = j23 * j23;
  const real I1 = j23 * A;
  const real I2 = j43 * (a[0] * a[1] + a[1] * a[2] + a[2] * a[0]);
  const real W1 = w.C10 + 2 * w.C20 * (I1 - 3) + w.C11 * (I2 - 3);
  const real W2 = w.C01 + 2 * w.C02 * (I2 - 3) + w.C11 * (I1 - 3);
  Vec3 s;
  for (int i = 0; i < 3; ++i) {
    const real dI1 = 2 * j23 * a[i] - 2.0 / 3.0 * I1;
    const real dI2 = 2 * j43 * a[i] * (A - a[i]) - 4.0 / 3.0 * I2;
    s[i] = (W1 * dI1 + W2 * dI2) / J + w.K * (J - 1);
  }
  return s;
}

inline real max_abs(const Mat3& A) {
  return A.cwiseAbs().maxCoeff();
}

} // namespace blunt::test
