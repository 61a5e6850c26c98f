// The surrogate of one case's target over a model's designed runs: the quadratic response
// surface (calibrate/quadratic_surrogate.hpp), smooth and least squares, or the piecewise-linear
// grid interpolant (calibrate/grid_interpolant.hpp), which follows a kink. Which one a
// calibration uses is the set's `surrogate` (or --surrogate). There is no automatic choice: with
// 3-5 levels the held-out errors do not tell the two apart reliably (a kink between levels can
// favour either, tests/unit/test_calibrate_grid_surrogate.cpp), so the choice is the user's,
// from the physics: piecewise-linear where the designed runs cross a threshold (a stop that
// some reach, a tear), quadratic for a smooth response.
#pragma once

#include "calibrate/grid_interpolant.hpp"
#include "calibrate/quadratic_surrogate.hpp"

#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

namespace blunt::calibrate {

enum class SurrogateKind { quadratic, piecewise_linear };

std::string_view surrogate_name(SurrogateKind kind); // "quadratic", "piecewise_linear"

class Surrogate {
public:
  Surrogate(SurrogateKind kind, const std::vector<std::vector<double>>& points,
            const std::vector<double>& values);
  double operator()(std::span<const double> u) const;

private:
  std::variant<QuadraticSurrogate, GridInterpolant> surface_;
};

// The held-out error at each design point (nullopt where the kind cannot check that point).
std::vector<std::optional<double>> held_out_errors(SurrogateKind kind,
                                                   const std::vector<std::vector<double>>& points,
                                                   const std::vector<double>& values);

// The largest of the errors given (nullopt entries skipped); nullopt when there are none.
std::optional<double> largest_error(const std::vector<std::optional<double>>& errors);

} // namespace blunt::calibrate
