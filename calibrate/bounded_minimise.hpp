// Bounded derivative-free minimisation in unit coordinates [0, 1]^d with NLopt: BOBYQA (Powell
// 2009, bound-constrained quadratic models) for d >= 2, COBYLA (Powell 1994) for d = 1, where
// BOBYQA's interpolation set needs two dimensions. Started from each given point in turn (the
// objective here is a cheap surrogate), the best result kept: a fixed, deterministic order.
#pragma once

#include <functional>
#include <span>
#include <vector>

namespace blunt::calibrate {

struct Minimum {
  std::vector<double> u;
  double value = 0;
};

using Objective = std::function<double(std::span<const double> u)>;

Minimum minimise_in_unit_box(const Objective& f, const std::vector<std::vector<double>>& starts);

} // namespace blunt::calibrate
