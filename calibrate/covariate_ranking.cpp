#include "calibrate/covariate_ranking.hpp"

#include "calibrate/statistics.hpp"

#include <algorithm>

namespace blunt::calibrate {

std::vector<CovariateEffect> rank_covariates(const std::vector<double>& residual,
                                             const std::vector<Covariate>& covariates,
                                             const PermutationOptions& options) {
  std::vector<CovariateEffect> ranked;
  for (const Covariate& c : covariates) {
    CovariateEffect e;
    e.name = c.name;
    e.unit = c.unit;
    const LineFit line = fit_line(c.values, residual);
    e.r2 = line.r2;
    e.slope = line.slope;
    e.intercept = line.intercept;
    e.spearman = spearman(c.values, residual);
    e.p_value = correlation_p_value(c.values, residual, Correlation::pearson,
                                    Alternative::two_sided, options);
    ranked.push_back(e);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const CovariateEffect& a, const CovariateEffect& b) { return a.r2 > b.r2; });
  return ranked;
}

} // namespace blunt::calibrate
