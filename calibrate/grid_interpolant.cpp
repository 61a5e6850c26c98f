#include "calibrate/grid_interpolant.hpp"

#include "calibrate/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace blunt::calibrate {
namespace {

// The levels of the grid `points` is, checked against grid_design.
int grid_levels(const std::vector<std::vector<double>>& points, size_t values) {
  if (points.empty() || values != points.size())
    throw std::invalid_argument("a piecewise-linear surrogate needs one value per design point");
  const size_t d = points.front().size();
  if (d == 0) {
    if (points.size() != 1)
      throw std::invalid_argument("a surrogate without parameters takes one design point");
    return 1;
  }
  const int levels =
      static_cast<int>(std::lround(std::pow(static_cast<double>(points.size()), 1.0 / d)));
  const auto grid = levels >= 2 ? grid_design(d, levels) : std::vector<std::vector<double>>{};
  bool same = grid.size() == points.size();
  for (size_t i = 0; same && i < grid.size(); ++i)
    for (size_t j = 0; same && j < d; ++j)
      same = points[i].size() == d && std::abs(points[i][j] - grid[i][j]) < 1e-12;
  if (!same)
    throw std::invalid_argument("a piecewise-linear surrogate needs the full-factorial grid of " +
                                std::to_string(d) + " parameters (grid_design), in its order");
  return levels;
}

} // namespace

GridInterpolant::GridInterpolant(const std::vector<std::vector<double>>& points,
                                 const std::vector<double>& values)
    : dimension_(points.empty() ? 0 : points.front().size()),
      levels_(grid_levels(points, values.size())), values_(values) {}

double GridInterpolant::operator()(std::span<const double> u) const {
  if (dimension_ == 0) return values_.front();
  // The cell's lower corner and the weight of its upper side, per coordinate.
  std::vector<long> corner(dimension_);
  std::vector<double> weight(dimension_);
  for (size_t j = 0; j < dimension_; ++j) {
    const double x = std::clamp(u[j], 0.0, 1.0) * (levels_ - 1);
    corner[j] = std::min(static_cast<long>(std::floor(x)), static_cast<long>(levels_ - 2));
    weight[j] = x - static_cast<double>(corner[j]);
  }
  double f = 0;
  for (size_t bits = 0; bits < (size_t{1} << dimension_); ++bits) {
    double w = 1;
    size_t index = 0;
    for (size_t j = 0; j < dimension_; ++j) {
      const bool upper = (bits >> j) & 1;
      w *= upper ? weight[j] : 1 - weight[j];
      index = index * static_cast<size_t>(levels_) + static_cast<size_t>(corner[j] + upper);
    }
    if (w != 0) f += w * values_[index];
  }
  return f;
}

std::vector<std::optional<double>>
grid_held_out_errors(const std::vector<std::vector<double>>& points,
                     const std::vector<double>& values) {
  const int levels = grid_levels(points, values.size());
  const size_t d = points.front().size();
  std::vector<std::optional<double>> errors(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    size_t stride = 1;
    for (size_t j = d; j-- > 0;) { // the last coordinate varies fastest
      const long level = static_cast<long>((i / stride) % static_cast<size_t>(levels));
      if (level > 0 && level < levels - 1) {
        const double e = std::abs(0.5 * (values[i - stride] + values[i + stride]) - values[i]);
        errors[i] = std::max(errors[i].value_or(0.0), e);
      }
      stride *= static_cast<size_t>(levels);
    }
  }
  return errors;
}

} // namespace blunt::calibrate
