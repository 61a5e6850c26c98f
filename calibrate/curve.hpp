// Sampled curves y(x) (a force against time or against deflection) and what the curve ratings
// need done to them: linear interpolation, resampling onto a uniform grid (ISO/TS 18571 clause 5
// rates two signals sampled on one uniform grid), the loading branch of a force-deflection curve
// and the mean of several test runs.
#pragma once

#include <span>
#include <vector>

namespace blunt::calibrate {

struct Curve {
  std::vector<double> x, y; // same length; x strictly increasing (see monotone())
};

// The points whose x is larger than every x before it (digitised curves step back now and then),
// so that the curve is a function of x.
Curve monotone(const Curve& c);

// The loading branch of a force-deflection curve: its monotone part up to the first point of
// largest x (what follows is the unloading, which is not a function of the deflection).
Curve loading_branch(const Curve& c);

// Linear interpolation at `x`; NaN outside [x.front(), x.back()] (nothing is extrapolated).
double interpolate(const Curve& c, double x);

// start, start + step, ... up to `end` (included when it falls on the grid within 1e-9 steps;
// the last point never passes `end`, so a grid up to a curve's last x stays on the curve).
// Throws std::invalid_argument unless step > 0 and end >= start.
std::vector<double> uniform_grid(double start, double end, double step);

std::vector<double> resample(const Curve& c, std::span<const double> grid);

// The pointwise mean of the runs on a uniform grid of `step` over the range that every run covers
// (from the latest first x to the earliest last x): the test mean of a set of PMHS runs, each
// run linearly interpolated and the runs weighted equally. Throws std::invalid_argument when the
// runs share no range.
Curve mean_curve(std::span<const Curve> runs, double step);

// The largest y; -inf for an empty curve.
double peak(const Curve& c);

} // namespace blunt::calibrate
