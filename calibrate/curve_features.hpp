// Scalar features of a force curve over an interval, the targets a calibration fits from a
// curve (docs/calibration.md, "Curves as targets"): the peak, the abscissa of the peak (the
// time of the peak, or the deflection at the peak) and the area under the curve (the impulse
// of a force against time, the work of a force against deflection). The measured test mean and
// the simulated curve go through this one function, on one grid, so that the two are computed
// alike.
#pragma once

#include "calibrate/curve.hpp"

#include <optional>

namespace blunt::calibrate {

struct CurveFeatures {
  double peak = 0;      // the largest value
  double x_of_peak = 0; // where it is reached
  double area = 0;      // the integral of y dx over the interval
};

// The features of `c` over [start, end] ∩ the curve's range, sampled at `step` (the rating
// grid's): the curve is resampled on start, start + step, ... and `end`; the peak is the vertex
// of the parabola through the largest sample and its two neighbours (exact for a parabola, and
// smooth in a parameter that moves the peak between samples); the area is the trapezoidal
// integral. None when the interval and the curve overlap by less than a step.
std::optional<CurveFeatures> curve_features(const Curve& c, double start, double end, double step);

} // namespace blunt::calibrate
