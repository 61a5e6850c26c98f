#include "calibrate/cross_validation.hpp"

#include "calibrate/statistics.hpp"

#include <cmath>
#include <numeric>

namespace blunt::calibrate {

std::vector<double> relative_errors(const FitProblem& p, size_t case_index,
                                    std::span<const double> u) {
  std::vector<double> e;
  for (size_t t = 0; t < p.measured[case_index].size(); ++t) {
    const double m = p.measured[case_index][t];
    e.push_back((p.predict(case_index, t, u) - m) / m);
  }
  return e;
}

Minimum fit_cases(const FitProblem& p, const std::vector<size_t>& cases) {
  const Objective f = [&](std::span<const double> u) {
    double s = 0;
    for (const size_t c : cases)
      for (const double e : relative_errors(p, c, u))
        s += e * e;
    return s;
  };
  std::vector<std::vector<double>> starts = p.starts;
  if (starts.empty()) starts.push_back(std::vector<double>(p.parameters, 0.5));
  return minimise_in_unit_box(f, starts);
}

double jackknife_standard_error(const std::vector<double>& estimates) {
  const double n = static_cast<double>(estimates.size());
  if (estimates.size() < 2) return 0;
  const double m = mean(estimates);
  double s = 0;
  for (const double x : estimates)
    s += (x - m) * (x - m);
  return std::sqrt((n - 1) / n * s);
}

CrossValidation leave_one_out(const FitProblem& p) {
  CrossValidation cv;
  const size_t n = p.measured.size();
  std::vector<size_t> all(n);
  std::iota(all.begin(), all.end(), size_t{0});
  cv.all = fit_cases(p, all);
  for (size_t i = 0; i < n; ++i) {
    std::vector<size_t> others;
    for (const size_t c : all)
      if (c != i) others.push_back(c);
    const Minimum m = fit_cases(p, others);
    cv.u_without.push_back(m.u);
    cv.held_out.push_back(relative_errors(p, i, m.u));
  }
  for (size_t d = 0; d < p.parameters; ++d) {
    std::vector<double> estimates;
    for (const auto& u : cv.u_without)
      estimates.push_back(u[d]);
    cv.jackknife_se_u.push_back(jackknife_standard_error(estimates));
  }
  return cv;
}

std::vector<std::vector<double>>
held_out_mean_errors(const std::vector<std::vector<double>>& measured) {
  const size_t n = measured.size(), targets = n ? measured.front().size() : 0;
  std::vector<std::vector<double>> errors(n, std::vector<double>(targets, NAN));
  if (n < 2) return errors;
  for (size_t t = 0; t < targets; ++t) {
    bool positive = true;
    for (const auto& m : measured)
      positive = positive && m[t] > 0;
    // Sums over all cases once, then each case's own term taken out (in logs when positive).
    double sum = 0;
    for (const auto& m : measured)
      sum += positive ? std::log(m[t]) : m[t];
    for (size_t i = 0; i < n; ++i) {
      const double own = positive ? std::log(measured[i][t]) : measured[i][t];
      const double others = (sum - own) / static_cast<double>(n - 1);
      const double predicted = positive ? std::exp(others) : others;
      errors[i][t] = (predicted - measured[i][t]) / measured[i][t];
    }
  }
  return errors;
}

} // namespace blunt::calibrate
