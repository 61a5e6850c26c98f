#include "calibrate/parameter_space.hpp"

#include <cmath>

namespace blunt::calibrate {

double value_at(const Parameter& p, double u) {
  if (p.log_scale) return p.lower * std::pow(p.upper / p.lower, u);
  return p.lower + u * (p.upper - p.lower);
}

double unit_coordinate(const Parameter& p, double value) {
  if (p.upper == p.lower) return 0;
  if (p.log_scale) return std::log(value / p.lower) / std::log(p.upper / p.lower);
  return (value - p.lower) / (p.upper - p.lower);
}

std::vector<std::vector<double>> grid_design(size_t parameters, int levels) {
  std::vector<std::vector<double>> points{{}};
  for (size_t d = 0; d < parameters; ++d) {
    std::vector<std::vector<double>> next;
    for (const auto& p : points)
      for (int l = 0; l < levels; ++l) {
        std::vector<double> q = p;
        q.push_back(static_cast<double>(l) / (levels - 1));
        next.push_back(q);
      }
    points = next;
  }
  return points;
}

} // namespace blunt::calibrate
