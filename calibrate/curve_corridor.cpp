#include "calibrate/curve_corridor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace blunt::calibrate {

namespace {

double mean_over(const Curve& c, const Range& r) {
  const std::vector<double> grid = uniform_grid(r.start, r.end, (r.end - r.start) / 100);
  double sum = 0;
  for (const double y : resample(c, grid))
    sum += y;
  return sum / static_cast<double>(grid.size());
}

} // namespace

Range corridor_range(const Corridor& c) {
  if (c.lower.x.empty() || c.upper.x.empty()) return {0, -1};
  return {std::max(c.lower.x.front(), c.upper.x.front()),
          std::min(c.lower.x.back(), c.upper.x.back())};
}

Corridor corridor_from_bounds(const Curve& a, const Curve& b) {
  Corridor c{loading_branch(a), loading_branch(b)};
  const Range r = corridor_range(c);
  if (!(r.end > r.start))
    throw std::invalid_argument("corridor: the two bounds share no range of the abscissa");
  if (mean_over(c.lower, r) > mean_over(c.upper, r)) std::swap(c.lower, c.upper);
  return c;
}

Corridor corridor_from_outline(const Curve& outline) {
  std::size_t n = outline.x.size();
  if (n > 1 && outline.x.front() == outline.x.back() && outline.y.front() == outline.y.back())
    --n; // closed explicitly
  if (n < 3) throw std::invalid_argument("corridor outline: needs at least three points");
  // Rotate so that the outline starts at its first point of smallest x.
  const auto begin = outline.x.begin();
  const std::size_t first = static_cast<std::size_t>(std::min_element(begin, begin + n) - begin);
  Curve p;
  for (std::size_t k = 0; k < n; ++k) {
    p.x.push_back(outline.x[(first + k) % n]);
    p.y.push_back(outline.y[(first + k) % n]);
  }
  const double largest = *std::max_element(p.x.begin(), p.x.end());
  std::size_t out_end = 0; // first point of largest x
  while (p.x[out_end] != largest)
    ++out_end;
  std::size_t back_start = out_end; // last point of that run of largest x (a vertical edge)
  while (back_start + 1 < n && p.x[back_start + 1] == largest)
    ++back_start;
  Curve out, back;
  out.x.assign(p.x.begin(), p.x.begin() + static_cast<long>(out_end) + 1);
  out.y.assign(p.y.begin(), p.y.begin() + static_cast<long>(out_end) + 1);
  back.x.push_back(p.x[0]); // the way back, walked forwards in x: the start, then from the end
  back.y.push_back(p.y[0]);
  for (std::size_t k = n; k-- > back_start;) {
    back.x.push_back(p.x[k]);
    back.y.push_back(p.y[k]);
  }
  return corridor_from_bounds(out, back);
}

double share_inside(const Corridor& corridor, const Curve& curve, std::span<const double> grid) {
  const Range r = corridor_range(corridor);
  int counted = 0, inside = 0;
  for (const double x : grid) {
    if (x < r.start || x > r.end) continue;
    const double y = interpolate(curve, x);
    if (std::isnan(y)) continue;
    ++counted;
    if (y >= interpolate(corridor.lower, x) && y <= interpolate(corridor.upper, x)) ++inside;
  }
  return counted == 0 ? std::numeric_limits<double>::quiet_NaN()
                      : static_cast<double>(inside) / counted;
}

} // namespace blunt::calibrate
