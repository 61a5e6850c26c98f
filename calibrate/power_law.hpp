// How a target scales with the cases' set-up: the least-squares power law
// y = A x1^b1 x2^b2 ..., fitted as a line in logarithms, log y = log A + sum b_j log x_j.
//
// Fitted to the measured values and to the model's, it says in two numbers per covariate what
// the residual ranking says case by case: an elastic organ struck by a free impactor of energy
// E is a spring, F = sqrt(2 k E), so its peak force goes as E^0.5; one crushed into the steep
// part of a stiffening law goes as E^1 or more. The exponents' standard errors are the ordinary
// least-squares ones, sqrt(s^2 (X^T X)^-1_jj) with s^2 = SS_res / (n - p - 1) (Seber & Lee,
// "Linear Regression Analysis", 2nd ed., sec. 3.5); with 9-14 cases and correlated covariates
// (the heavy kidneys struck slowest) they are wide, and the report gives them.
#pragma once

#include <vector>

namespace blunt::calibrate {

struct PowerLaw {
  double log_prefactor = 0;            // log A (natural)
  std::vector<double> exponents;       // b_j, per covariate
  std::vector<double> standard_errors; // of b_j (the fit needs n >= p + 2 cases)
  double r2 = 0;                       // of the fit in logarithms
  bool valid = false; // false: a value <= 0, too few cases, or covariates without spread
};

// y [case] > 0, x [case][covariate] > 0.
PowerLaw fit_power_law(const std::vector<double>& y, const std::vector<std::vector<double>>& x);

} // namespace blunt::calibrate
