// A piecewise-linear surrogate on the full-factorial grid of designed runs: tensor-product
// (multilinear) interpolation between the grid's levels in each unit coordinate. Unlike the
// quadratic (calibrate/quadratic_surrogate.hpp) it follows a response with a kink between two
// levels, such as an impactor that reaches a stop at some parameter values and not at others,
// to within one grid cell, and it never overshoots the designed values. Exact at the design
// points, so it is checked by predicting each point from its two neighbours along an axis
// where it is interior (the interpolant of the grid with that point left out along that line).
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace blunt::calibrate {

class GridInterpolant {
public:
  // `points` must be grid_design(d, levels) for some levels >= 2, in its order (the first
  // coordinate varying slowest); throws std::invalid_argument otherwise. d = 0: one point, a
  // constant.
  GridInterpolant(const std::vector<std::vector<double>>& points,
                  const std::vector<double>& values);
  // u outside [0, 1]^d is clamped onto the grid (no extrapolation).
  double operator()(std::span<const double> u) const;
  size_t dimension() const { return dimension_; }

private:
  size_t dimension_ = 0;
  int levels_ = 1;
  std::vector<double> values_;
};

// The held-out error at each design point: |mean of its two neighbours along axis j - value|,
// largest over the axes j along which the point is interior; nullopt for a point on the
// boundary along every axis (all points of a 2-level grid). Same grid requirement as above.
std::vector<std::optional<double>>
grid_held_out_errors(const std::vector<std::vector<double>>& points,
                     const std::vector<double>& values);

} // namespace blunt::calibrate
