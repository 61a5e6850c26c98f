#include "calibrate/curve_features.hpp"

#include <algorithm>
#include <cmath>

namespace blunt::calibrate {

std::optional<CurveFeatures> curve_features(const Curve& c, double start, double end, double step) {
  if (c.x.size() < 2 || !(step > 0)) return std::nullopt;
  const double a = std::max(start, c.x.front()), b = std::min(end, c.x.back());
  if (!(b - a >= step)) return std::nullopt;
  std::vector<double> x = uniform_grid(a, b, step);
  if (b - x.back() > 1e-9 * step) x.push_back(b);
  const std::vector<double> y = resample(c, x);
  if (!std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); }))
    return std::nullopt;
  CurveFeatures f;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    f.area += 0.5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i]);
  const std::size_t k = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  f.peak = y[k];
  f.x_of_peak = x[k];
  // The parabola through the largest sample and its neighbours, where they are a grid apart.
  if (k > 0 && k + 1 < x.size() && std::abs(x[k + 1] - x[k] - step) < 1e-9 * step &&
      std::abs(x[k] - x[k - 1] - step) < 1e-9 * step) {
    const double curvature = y[k - 1] - 2 * y[k] + y[k + 1];
    if (curvature < 0) {
      const double d = 0.5 * (y[k - 1] - y[k + 1]) / curvature; // in steps, within [-0.5, 0.5]
      f.x_of_peak = x[k] + d * step;
      f.peak = y[k] - 0.25 * (y[k - 1] - y[k + 1]) * d;
    }
  }
  return f;
}

} // namespace blunt::calibrate
