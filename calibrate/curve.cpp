#include "calibrate/curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blunt::calibrate {

Curve monotone(const Curve& c) {
  Curve out;
  for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i)
    if (out.x.empty() || c.x[i] > out.x.back()) {
      out.x.push_back(c.x[i]);
      out.y.push_back(c.y[i]);
    }
  return out;
}

Curve loading_branch(const Curve& c) {
  if (c.x.empty()) return c;
  const auto last = std::max_element(c.x.begin(), c.x.end()); // the first of the largest
  Curve head;
  head.x.assign(c.x.begin(), last + 1);
  head.y.assign(c.y.begin(), c.y.begin() + (last - c.x.begin()) + 1);
  return monotone(head);
}

double interpolate(const Curve& c, double x) {
  if (c.x.empty() || !(x >= c.x.front()) || !(x <= c.x.back()))
    return std::numeric_limits<double>::quiet_NaN();
  const auto hi = std::lower_bound(c.x.begin(), c.x.end(), x);
  const std::size_t j = static_cast<std::size_t>(hi - c.x.begin());
  if (c.x[j] == x || j == 0) return c.y[j];
  const double w = (x - c.x[j - 1]) / (c.x[j] - c.x[j - 1]);
  return c.y[j - 1] + w * (c.y[j] - c.y[j - 1]);
}

std::vector<double> uniform_grid(double start, double end, double step) {
  if (!(step > 0) || !(end >= start))
    throw std::invalid_argument("uniform_grid: needs step > 0 and end >= start");
  const auto n = static_cast<std::size_t>(std::floor((end - start) / step + 1e-9)) + 1;
  std::vector<double> grid(n);
  for (std::size_t i = 0; i < n; ++i)
    grid[i] = start + static_cast<double>(i) * step; // no accumulated rounding
  grid.back() = std::min(grid.back(), end);          // never past `end`, where a curve may stop
  return grid;
}

std::vector<double> resample(const Curve& c, std::span<const double> grid) {
  std::vector<double> y(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i)
    y[i] = interpolate(c, grid[i]);
  return y;
}

Curve mean_curve(std::span<const Curve> runs, double step) {
  double start = -std::numeric_limits<double>::infinity();
  double end = std::numeric_limits<double>::infinity();
  for (const Curve& r : runs) {
    if (r.x.empty()) throw std::invalid_argument("mean_curve: a run without points");
    start = std::max(start, r.x.front());
    end = std::min(end, r.x.back());
  }
  if (runs.empty() || !(end > start))
    throw std::invalid_argument("mean_curve: the runs share no range of x");
  Curve mean;
  mean.x = uniform_grid(start, end, step);
  mean.y.assign(mean.x.size(), 0.0);
  for (const Curve& r : runs) {
    const std::vector<double> y = resample(r, mean.x);
    for (std::size_t i = 0; i < y.size(); ++i)
      mean.y[i] += y[i] / static_cast<double>(runs.size());
  }
  return mean;
}

double peak(const Curve& c) {
  double best = -std::numeric_limits<double>::infinity();
  for (const double v : c.y)
    best = std::max(best, v);
  return best;
}

} // namespace blunt::calibrate
