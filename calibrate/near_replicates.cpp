#include "calibrate/near_replicates.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace blunt::calibrate {

double relative_difference(double x, double y) {
  const double scale = std::max(std::abs(x), std::abs(y));
  return scale > 0 ? std::abs(x - y) / scale : 0.0;
}

ReplicateFloor near_replicate_floor(const std::vector<std::vector<double>>& inputs,
                                    const std::vector<std::vector<double>>& measured,
                                    double tolerance) {
  const size_t n = measured.size(), targets = n ? measured.front().size() : 0;
  ReplicateFloor r;
  r.mean_absolute.assign(targets, 0.0);
  // Every pair within the tolerance, closest first (ties by index, so the choice is fixed).
  std::vector<std::tuple<double, size_t, size_t>> close;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      double d = 0;
      for (size_t p = 0; p < inputs[i].size(); ++p)
        d = std::max(d, relative_difference(inputs[i][p], inputs[j][p]));
      if (d <= tolerance) close.emplace_back(d, i, j);
    }
  std::sort(close.begin(), close.end());
  std::vector<bool> taken(n, false);
  for (const auto& [d, i, j] : close) {
    if (taken[i] || taken[j]) continue;
    taken[i] = taken[j] = true;
    NearReplicatePair pair{i, j, d, {}};
    for (size_t t = 0; t < targets; ++t) {
      pair.floor.push_back(relative_difference(measured[i][t], measured[j][t]));
      r.mean_absolute[t] += pair.floor.back() / static_cast<double>(n);
    }
    r.pairs.push_back(pair);
  }
  return r;
}

} // namespace blunt::calibrate
