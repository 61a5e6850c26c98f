// Lanes: W doubles processed together, one element per lane (GCC/Clang vector extensions), for
// the batch element kernel (model/solver/batch_kernel.hpp) and the laws' lane-wise updates
// (*_lanes.hpp).
//
// Each operation is the scalar operation lane by lane, in the same order, with the same
// rounding (IEEE +, -, *, /, sqrt are correctly rounded, and the kernel's translation units are
// compiled with -ffp-contract=off, so no multiply-add is fused), so a lane gives the bits the
// scalar code gives for that element. max/min/abs are written as the scalar std:: versions are
// defined (std::max(a, b) is `a < b ? b : a`), NaNs included.
//
// Internal linkage on purpose: this header is included only by the batch-kernel translation
// units, each after its own `#pragma GCC target(...)`, so each compiles its own copy for its
// instruction set and none can stand in for another at link time. Everything it includes must
// already be included before that pragma (see model/solver/element_batch.hpp).
#pragma once

#include "model/core/types.hpp"

#include <array>
#include <bit>
#include <cstdint>

namespace blunt {
namespace {

template <int W> struct LaneTypes;
template <> struct LaneTypes<2> {
  typedef double real_lanes __attribute__((vector_size(16)));
  typedef std::int64_t mask_lanes __attribute__((vector_size(16)));
};
template <> struct LaneTypes<4> {
  typedef double real_lanes __attribute__((vector_size(32)));
  typedef std::int64_t mask_lanes __attribute__((vector_size(32)));
};
template <> struct LaneTypes<8> {
  typedef double real_lanes __attribute__((vector_size(64)));
  typedef std::int64_t mask_lanes __attribute__((vector_size(64)));
};

template <int W> using Lanes = typename LaneTypes<W>::real_lanes;
template <int W> using Mask = typename LaneTypes<W>::mask_lanes; // -1 (all bits) or 0 per lane

template <int W> [[gnu::always_inline]] inline Lanes<W> broadcast(real a) {
  return Lanes<W>{} + a;
}
template <int W> [[gnu::always_inline]] inline Lanes<W> load(const real* p) {
  Lanes<W> r;
  __builtin_memcpy(&r, p, sizeof(r));
  return r;
}
template <int W> [[gnu::always_inline]] inline void store(real* p, const Lanes<W>& a) {
  __builtin_memcpy(p, &a, sizeof(a));
}
// max(a, b) as std::max: a < b ? b : a.
template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_max(Lanes<W> a, Lanes<W> b) {
  return a < b ? b : a;
}
// min(a, b) as std::min: b < a ? b : a.
template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_min(Lanes<W> a, Lanes<W> b) {
  return b < a ? b : a;
}
// |a| as std::abs: the sign bit cleared.
template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_abs(Lanes<W> a) {
  return (Lanes<W>)((Mask<W>)a & INT64_MAX); // vector casts keep the bits
}
// Lanes made of f(0), ..., f(W - 1) (loads from W places).
template <int W, class F> [[gnu::always_inline]] inline Lanes<W> make_lanes(F f) {
  Lanes<W> r{};
  for (int l = 0; l < W; ++l)
    r[l] = f(l);
  return r;
}
// sqrt per lane; the compiler makes one vector square root of it.
template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_sqrt(Lanes<W> a) {
  return make_lanes<W>([&](int l) { return __builtin_sqrt(a[l]); });
}
template <int W> [[gnu::always_inline]] inline bool any(Mask<W> m) {
  for (int l = 0; l < W; ++l)
    if (m[l]) return true;
  return false;
}

// J^(-1/3) lane-wise, the same arithmetic as inverse_cube_root (tensor_ops.hpp): the Taylor
// first guess near J = 1 in every lane, the bit-level guess and Newton steps only in lanes far
// from 1 (rare in tissue), then the common correction.
template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_inverse_cube_root(Lanes<W> J) {
  const Lanes<W> x = J - 1;
  const Lanes<W> x2 = x * x;
  Lanes<W> y =
      (1 - x * (1.0 / 3.0)) + x2 * ((2.0 / 9.0) - x * (14.0 / 81.0)) + x2 * x2 * (35.0 / 243.0);
  const Mask<W> far = !(lanes_abs<W>(x) <= 0.1);
  if (any<W>(far))
    for (int l = 0; l < W; ++l) {
      if (!far[l]) continue;
      const real j = J[l];
      real g = std::bit_cast<real>(0x553ef0ff289dd796ull - std::bit_cast<std::uint64_t>(j) / 3);
      for (int k = 0; k < 4; ++k)
        g *= (4.0 - j * g * g * g) * (1.0 / 3.0);
      y[l] = g;
    }
  const Lanes<W> e = J * (y * y * y) - 1;
  return y * (1 - e * (1.0 / 3.0) + e * e * (2.0 / 9.0));
}

template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_isochoric_factor(Lanes<W> J) {
  const Lanes<W> r = lanes_inverse_cube_root<W>(J);
  return r * r;
}

// A 3x3 matrix of lanes, row-major (m[3 * i + j] = M_ij), and a symmetric one in Sym6 order
// (xx, yy, zz, yz, xz, xy).
template <int W> using LaneMat3 = std::array<Lanes<W>, 9>;
template <int W> using LaneSym6 = std::array<Lanes<W>, 6>;

// det F as Eigen's 3x3 determinant computes it (Eigen/src/LU/Determinant.h), so that a lane
// law gives the bits of the scalar law, which calls F.determinant().
template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_determinant(const LaneMat3<W>& F) {
  return F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
         F[2] * (F[3] * F[7] - F[4] * F[6]);
}

// b = F F^T, as left_cauchy_green.
template <int W>
[[gnu::always_inline]] inline LaneSym6<W> lanes_left_cauchy_green(const LaneMat3<W>& F) {
  const auto row = [&](int i, int j) {
    return F[3 * i] * F[3 * j] + F[3 * i + 1] * F[3 * j + 1] + F[3 * i + 2] * F[3 * j + 2];
  };
  return {row(0, 0), row(1, 1), row(2, 2), row(1, 2), row(0, 2), row(0, 1)};
}

// C = F^T F, as right_cauchy_green.
template <int W>
[[gnu::always_inline]] inline LaneSym6<W> lanes_right_cauchy_green(const LaneMat3<W>& F) {
  const auto col = [&](int i, int j) {
    return F[i] * F[j] + F[3 + i] * F[3 + j] + F[6 + i] * F[6 + j];
  };
  return {col(0, 0), col(1, 1), col(2, 2), col(1, 2), col(0, 2), col(0, 1)};
}

template <int W> [[gnu::always_inline]] inline LaneSym6<W> lanes_square(const LaneSym6<W>& a) {
  const Lanes<W> xx = a[0], yy = a[1], zz = a[2], yz = a[3], xz = a[4], xy = a[5];
  return {xx * xx + xy * xy + xz * xz, xy * xy + yy * yy + yz * yz, xz * xz + yz * yz + zz * zz,
          xy * xz + yy * yz + yz * zz, xx * xz + xy * yz + xz * zz, xx * xy + xy * yy + xz * yz};
}

template <int W> [[gnu::always_inline]] inline Lanes<W> lanes_trace(const LaneSym6<W>& a) {
  return a[0] + a[1] + a[2];
}

template <int W>
[[gnu::always_inline]] inline Lanes<W> lanes_ddot(const LaneSym6<W>& a, const LaneSym6<W>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

// s dev(a) + p I, as assign_scaled_deviator_plus_pressure, kept symmetric (Sym6).
template <int W>
[[gnu::always_inline]] inline LaneSym6<W>
lanes_scaled_deviator_plus_pressure(const LaneSym6<W>& a, Lanes<W> s, Lanes<W> p) {
  const Lanes<W> mean = lanes_trace<W>(a) * (1.0 / 3.0);
  return {s * (a[0] - mean) + p,
          s * (a[1] - mean) + p,
          s * (a[2] - mean) + p,
          s * a[3],
          s * a[4],
          s * a[5]};
}

// What a lane law returns: the Cauchy stress (Sym6), the wave speed, the dissipation increment
// per reference volume, and for a law with plastic strain that strain and the stored energy
// (which erosion books; the batch kernel runs failure by plastic strain only).
template <int W> struct LaneLawOutput {
  LaneSym6<W> cauchy{};
  Lanes<W> wave_speed{};
  Lanes<W> dissipation{};
  Lanes<W> plastic_strain{};
  Lanes<W> stored_energy{};
};

// The number type of a law step written once for one element and for lanes
// (model/materials/scalar_ops.hpp has the scalar one): W elements, one per lane.
template <int W> struct LaneOps {
  using Real = Lanes<W>;
  using Mask = typename LaneTypes<W>::mask_lanes;
  [[gnu::always_inline]] static Real sqrt(Real a) { return lanes_sqrt<W>(a); }
  [[gnu::always_inline]] static Real abs(Real a) { return lanes_abs<W>(a); }
  [[gnu::always_inline]] static Real max(Real a, Real b) { return lanes_max<W>(a, b); }
  [[gnu::always_inline]] static Real select(Mask m, Real a, Real b) { return m ? a : b; }
  [[gnu::always_inline]] static bool any(Mask m) { return blunt::any<W>(m); }
  template <class F> [[gnu::always_inline]] static Real each(Real a, F f) {
    return make_lanes<W>([&](int l) { return f(a[l]); });
  }
};

} // namespace
} // namespace blunt
