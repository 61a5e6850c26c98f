// Descriptive statistics of small samples (9-14 cases): means, ranks, Pearson and Spearman
// correlation, the least-squares line and its R^2, and the error summary blunt reports for a
// set of relative errors (mean signed, mean absolute, RMS).
#pragma once

#include <span>
#include <vector>

namespace blunt::calibrate {

double mean(std::span<const double> x);

// Ranks 1..n, ties sharing their average rank (the convention of Spearman's rho with ties).
std::vector<double> ranks(std::span<const double> x);

// Pearson's r; 0 when either sample has no spread.
double pearson(std::span<const double> x, std::span<const double> y);

// Spearman's rho: Pearson's r of the ranks.
double spearman(std::span<const double> x, std::span<const double> y);

struct LineFit {
  double intercept = 0, slope = 0;
  double r2 = 0; // fraction of the variance of y the line explains, 1 - SS_res / SS_tot
};

// Ordinary least squares y = intercept + slope x.
LineFit fit_line(std::span<const double> x, std::span<const double> y);

struct ErrorSummary {
  int count = 0;
  double mean_signed = 0, mean_absolute = 0, rms = 0; // same unit as the errors
};

ErrorSummary summarize_errors(std::span<const double> errors);

} // namespace blunt::calibrate
