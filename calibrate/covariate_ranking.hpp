// Which covariates the residual of a target follows: per covariate, the least-squares line of
// the residual on it (its R^2 is the share of the residual's variance the covariate explains),
// Spearman's rho, and the permutation p-value of that R^2 (two-sided Pearson, exact or 2e4
// permutations: calibrate/permutation_test.hpp). Ranked by R^2, largest first.
#pragma once

#include "calibrate/permutation_test.hpp"

#include <string>
#include <vector>

namespace blunt::calibrate {

struct Covariate {
  std::string name, unit; // unit: of the values as given, for reports
  std::vector<double> values;
};

struct CovariateEffect {
  std::string name, unit;
  double r2 = 0, slope = 0, intercept = 0; // residual = intercept + slope * covariate
  double spearman = 0;
  double p_value = 1; // H0: the residual does not depend on the covariate
};

std::vector<CovariateEffect> rank_covariates(const std::vector<double>& residual,
                                             const std::vector<Covariate>& covariates,
                                             const PermutationOptions& options = {});

} // namespace blunt::calibrate
