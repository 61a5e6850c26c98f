#include "calibrate/bounded_minimise.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

namespace blunt::calibrate {
namespace {

double call(unsigned n, const double* x, double*, void* data) {
  const Objective& f = *static_cast<const Objective*>(data);
  return f(std::span<const double>(x, n));
}

} // namespace

Minimum minimise_in_unit_box(const Objective& f, const std::vector<std::vector<double>>& starts) {
  Minimum best;
  best.value = INFINITY;
  for (const std::vector<double>& start : starts) {
    const unsigned n = static_cast<unsigned>(start.size());
    if (n == 0) {
      const double v = f(start);
      if (v < best.value) best = {start, v};
      continue;
    }
    nlopt::opt opt(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(call, const_cast<Objective*>(&f));
    opt.set_xtol_abs(1e-7);
    opt.set_ftol_rel(1e-12);
    opt.set_maxeval(2000);
    opt.set_initial_step(0.1);
    std::vector<double> x = start;
    for (double& v : x)
      v = std::clamp(v, 0.0, 1.0);
    double value = f(x);
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) { // roundoff-limited: x and value hold the best point
    }
    if (value < best.value) best = {x, value};
  }
  return best;
}

} // namespace blunt::calibrate
