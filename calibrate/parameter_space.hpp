// The free parameters of a calibration and its designed runs. The optimiser and the surrogate
// work in unit coordinates u in [0, 1]^d; each parameter maps u to its value linearly or, for a
// parameter whose bounds span decades (a Prony modulus from 0.1 to 100 kPa), logarithmically.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace blunt::calibrate {

struct Parameter {
  std::string name, unit; // value = number in `unit` ("kPa"), as the case file takes it
  double lower = 0, upper = 1, start = 0;
  bool log_scale = false; // needs 0 < lower
  // The value at which the effect is absent, i.e. the model is its baseline (a Prony modulus
  // 0, a stiffness at the template's value); declared for every effect parameter, it may lie
  // outside the bounds (0 on a log scale). NaN for the baseline's own parameters.
  double neutral = std::numeric_limits<double>::quiet_NaN();
};

double value_at(const Parameter& p, double u);
double unit_coordinate(const Parameter& p, double value);

// Full factorial design: `levels` evenly spaced unit coordinates per parameter (0 and 1
// included), the first parameter varying slowest. levels >= 2.
std::vector<std::vector<double>> grid_design(size_t parameters, int levels);

} // namespace blunt::calibrate
