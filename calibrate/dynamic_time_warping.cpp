#include "calibrate/dynamic_time_warping.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace blunt::calibrate {

namespace {

enum Step : std::uint8_t { none, vertical, horizontal, diagonal };

} // namespace

std::vector<std::pair<std::size_t, std::size_t>>
warping_path(std::span<const double> x, std::span<const double> y, double window) {
  const std::size_t n = x.size();
  if (n == 0 || y.size() != n)
    throw std::invalid_argument("warping_path: needs two signals of the same, non-zero length");
  const auto r = std::min<std::size_t>(
      n, std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(window * n))));
  const std::size_t band = 2 * r - 1; // cells j = i - r + 1 ... i + r - 1 of row i
  const auto cell = [&](std::size_t i, std::size_t j) { return i * band + (j + r - 1 - i); };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::uint8_t> steps(n * band, none);
  std::vector<double> previous(n, inf), current(n, inf);
  const auto in_band = [&](std::size_t i, std::size_t j) { return (i > j ? i - j : j - i) < r; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j0 = i + 1 > r ? i + 1 - r : 0, j1 = std::min(n, i + r);
    // Cells outside the band of a row are never read (in_band), so nothing is reset.
    for (std::size_t j = j0; j < j1; ++j) {
      const double cost = (x[i] - y[j]) * (x[i] - y[j]);
      if (i == 0 && j == 0) {
        current[j] = cost;
        continue;
      }
      double best = inf;
      Step step = none;
      if (i > 0 && in_band(i - 1, j) && previous[j] < best) best = previous[j], step = vertical;
      if (j > j0 && current[j - 1] < best) best = current[j - 1], step = horizontal;
      if (i > 0 && j > 0 && in_band(i - 1, j - 1) && previous[j - 1] < best)
        best = previous[j - 1], step = diagonal;
      current[j] = best + cost;
      steps[cell(i, j)] = step;
    }
    std::swap(previous, current);
  }
  std::vector<std::pair<std::size_t, std::size_t>> path;
  std::size_t i = n - 1, j = n - 1;
  path.emplace_back(i, j);
  while (i > 0 || j > 0) {
    switch (steps[cell(i, j)]) {
    case vertical:
      --i;
      break;
    case horizontal:
      --j;
      break;
    case diagonal:
      --i, --j;
      break;
    default:
      throw std::logic_error("warping_path: a cell without a predecessor");
    }
    path.emplace_back(i, j);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace blunt::calibrate
