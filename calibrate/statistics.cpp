#include "calibrate/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace blunt::calibrate {

double mean(std::span<const double> x) {
  if (x.empty()) return 0;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

std::vector<double> ranks(std::span<const double> x) {
  std::vector<size_t> order(x.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]])
      ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1; // ranks i+1..j+1
    for (size_t k = i; k <= j; ++k)
      r[order[k]] = average;
    i = j + 1;
  }
  return r;
}

namespace {

// Means and centred sums of products of two samples: what correlation and the line fit share.
struct CentredSums {
  double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
};

CentredSums centred_sums(std::span<const double> x, std::span<const double> y) {
  CentredSums s;
  s.mx = mean(x);
  s.my = mean(y);
  for (size_t i = 0; i < x.size(); ++i) {
    s.sxy += (x[i] - s.mx) * (y[i] - s.my);
    s.sxx += (x[i] - s.mx) * (x[i] - s.mx);
    s.syy += (y[i] - s.my) * (y[i] - s.my);
  }
  return s;
}

} // namespace

double pearson(std::span<const double> x, std::span<const double> y) {
  const CentredSums s = centred_sums(x, y);
  if (!(s.sxx > 0) || !(s.syy > 0)) return 0;
  return s.sxy / std::sqrt(s.sxx * s.syy);
}

double spearman(std::span<const double> x, std::span<const double> y) {
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  return pearson(rx, ry);
}

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  LineFit f;
  const auto [mx, my, sxy, sxx, syy] = centred_sums(x, y);
  f.slope = sxx > 0 ? sxy / sxx : 0;
  f.intercept = my - f.slope * mx;
  double ss_res = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (f.intercept + f.slope * x[i]);
    ss_res += r * r;
  }
  f.r2 = syy > 0 ? 1 - ss_res / syy : 0;
  return f;
}

ErrorSummary summarize_errors(std::span<const double> errors) {
  ErrorSummary s;
  s.count = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  double sum = 0, abs_sum = 0, sq = 0;
  for (const double e : errors) {
    sum += e;
    abs_sum += std::abs(e);
    sq += e * e;
  }
  const double n = static_cast<double>(errors.size());
  s.mean_signed = sum / n;
  s.mean_absolute = abs_sum / n;
  s.rms = std::sqrt(sq / n);
  return s;
}

} // namespace blunt::calibrate
