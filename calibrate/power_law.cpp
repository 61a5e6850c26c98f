#include "calibrate/power_law.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace blunt::calibrate {

PowerLaw fit_power_law(const std::vector<double>& y, const std::vector<std::vector<double>>& x) {
  PowerLaw law;
  const auto n = static_cast<Eigen::Index>(y.size());
  const auto p = static_cast<Eigen::Index>(x.empty() ? 0 : x.front().size());
  if (n < p + 2) return law;
  Eigen::MatrixXd a(n, p + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    if (!(y[k] > 0) || x[k].size() != static_cast<size_t>(p)) return law;
    b(i) = std::log(y[k]);
    a(i, 0) = 1;
    for (Eigen::Index j = 0; j < p; ++j) {
      if (!(x[k][static_cast<size_t>(j)] > 0)) return law;
      a(i, j + 1) = std::log(x[k][static_cast<size_t>(j)]);
    }
  }
  const Eigen::MatrixXd normal = a.transpose() * a;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(normal);
  if (lu.rank() < p + 1) return law; // a covariate without spread, or two proportional
  const Eigen::VectorXd coef = lu.solve(a.transpose() * b);
  const Eigen::VectorXd residual = b - a * coef;
  const double ss_res = residual.squaredNorm();
  const double ss_tot = (b.array() - b.mean()).matrix().squaredNorm();
  const Eigen::MatrixXd inverse = lu.inverse();
  const double dof = static_cast<double>(n - p - 1);
  const double s2 = dof > 0 ? ss_res / dof : std::numeric_limits<double>::quiet_NaN();
  law.log_prefactor = coef(0);
  for (Eigen::Index j = 0; j < p; ++j) {
    law.exponents.push_back(coef(j + 1));
    law.standard_errors.push_back(std::sqrt(s2 * inverse(j + 1, j + 1)));
  }
  law.r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 1;
  law.valid = true;
  return law;
}

} // namespace blunt::calibrate
