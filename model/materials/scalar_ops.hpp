// The arithmetic a law written once for one element and for SIMD lanes calls for what plain
// operators cannot say: a per-element choice, a square root, a libm function. ScalarOps is it for
// one element (a double and a bool); LaneOps<W> (lanes.hpp) for W elements, one per lane, with
// the same rounding lane by lane. A law step written against `Ops` (plastic_kinematic_step.hpp)
// then gives each lane the bits of the scalar call, by construction.
#pragma once

#include "model/core/types.hpp"

#include <cmath>

namespace blunt {

struct ScalarOps {
  using Real = real;
  using Mask = bool;
  static Real sqrt(Real a) { return std::sqrt(a); }
  static Real abs(Real a) { return std::abs(a); }
  static Real max(Real a, Real b) { return a < b ? b : a; } // as std::max
  static Real select(Mask m, Real a, Real b) { return m ? a : b; }
  static bool any(Mask m) { return m; }
  // f applied to each element (for libm functions, which have no lane-wise form of equal bits).
  template <class F> static Real each(Real a, F f) { return f(a); }
};

} // namespace blunt
