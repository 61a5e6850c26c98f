#include "calibrate/curve_rating.hpp"

#include "calibrate/dynamic_time_warping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blunt::calibrate {

namespace {

void check_pair(std::span<const double> reference, std::span<const double> comparison) {
  if (reference.size() != comparison.size() || reference.size() < 2)
    throw std::invalid_argument("ISO/TS 18571 rating: needs two signals of the same length >= 2");
  for (std::size_t i = 0; i < reference.size(); ++i)
    if (!std::isfinite(reference[i]) || !std::isfinite(comparison[i]))
      throw std::invalid_argument("ISO/TS 18571 rating: a sample is not a finite number");
}

double pearson_r(std::span<const double> a, std::span<const double> b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  if (!(saa > 0) || !(sbb > 0)) return 0; // a flat part correlates with nothing
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

// ((eps - e) / eps)^k in [0, 1]: 1 at e = 0, 0 from e = eps on.
double score_of(double e, double eps, double k) {
  if (!(e > 0)) return 1;
  if (e >= eps) return 0;
  return std::pow((eps - e) / eps, k);
}

// The overlapping parts of the signals at shift n (n > 0: comparison lags).
struct Overlap {
  std::span<const double> reference, comparison;
};
Overlap overlap(std::span<const double> t, std::span<const double> c, int n) {
  const auto m = static_cast<std::size_t>(std::abs(n));
  if (n >= 0) return {t.first(t.size() - m), c.subspan(m)};
  return {t.subspan(m), c.first(c.size() - m)};
}

} // namespace

double corridor_score(std::span<const double> t, std::span<const double> c,
                      const IsoParameters& p) {
  check_pair(t, c);
  double t_max = 0;
  for (const double v : t)
    t_max = std::max(t_max, std::abs(v));
  const double inner = p.a0 * t_max, outer = p.b0 * t_max;
  double sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double d = std::abs(c[i] - t[i]);
    if (d <= inner)
      sum += 1;
    else if (d < outer)
      sum += std::pow((outer - d) / (outer - inner), p.kz);
  }
  return sum / static_cast<double>(t.size());
}

PhaseShift phase_shift(std::span<const double> t, std::span<const double> c,
                       const IsoParameters& p) {
  check_pair(t, c);
  const int n = static_cast<int>(t.size());
  const int largest = std::min(n - 2, static_cast<int>(std::floor(p.max_shift * n)));
  PhaseShift best{0, pearson_r(t, c)};
  // Smallest shifts first, and only a strictly larger correlation replaces the best: of equally
  // good shifts the smallest is kept, as the standard asks; at one size, a lag before a lead.
  for (int m = 1; m <= largest; ++m)
    for (const int shift : {m, -m}) {
      const Overlap o = overlap(t, c, shift);
      const double r = pearson_r(o.reference, o.comparison);
      if (r > best.correlation) best = {shift, r};
    }
  return best;
}

double magnitude_error(std::span<const double> t, std::span<const double> c, double dtw_window) {
  check_pair(t, c);
  double difference = 0, size = 0;
  for (const auto& [i, j] : warping_path(c, t, dtw_window)) {
    difference += std::abs(c[i] - t[j]);
    size += std::abs(t[j]);
  }
  return size > 0 ? difference / size : (difference > 0 ? INFINITY : 0);
}

std::vector<double> smoothed_derivative(std::span<const double> y) {
  const std::size_t n = y.size();
  std::vector<double> d(n), s(n);
  for (std::size_t i = 0; i < n; ++i)
    d[i] = i == 0 ? y[1] - y[0] : i == n - 1 ? y[n - 1] - y[n - 2] : (y[i + 1] - y[i - 1]) / 2;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t h = std::min<std::size_t>({4, i, n - 1 - i}); // 9 points, fewer at the ends
    double sum = 0;
    for (std::size_t k = i - h; k <= i + h; ++k)
      sum += d[k];
    s[i] = sum / static_cast<double>(2 * h + 1);
  }
  return s;
}

double slope_error(std::span<const double> t, std::span<const double> c) {
  check_pair(t, c);
  const std::vector<double> dt = smoothed_derivative(t), dc = smoothed_derivative(c);
  double difference = 0, size = 0;
  for (std::size_t i = 0; i < dt.size(); ++i) {
    difference += std::abs(dc[i] - dt[i]);
    size += std::abs(dt[i]);
  }
  return size > 0 ? difference / size : (difference > 0 ? INFINITY : 0);
}

double overall_rating(double corridor, double phase, double magnitude, double slope,
                      const IsoParameters& p) {
  return p.wz * corridor + p.wp * phase + p.wm * magnitude + p.ws * slope;
}

const char* iso18571_grade(double overall) {
  if (overall > 0.94) return "excellent";
  if (overall > 0.80) return "good";
  if (overall > 0.58) return "fair";
  return "poor";
}

IsoRating iso18571_rating(std::span<const double> t, std::span<const double> c,
                          const IsoParameters& p) {
  check_pair(t, c);
  IsoRating r;
  r.samples = static_cast<int>(t.size());
  r.corridor = corridor_score(t, c, p); // on the signals as they are, not shifted
  const PhaseShift s = phase_shift(t, c, p);
  r.shift = s.shift;
  r.correlation = s.correlation;
  const double allowed = p.max_shift * r.samples;
  r.phase = s.shift == 0 ? 1 : score_of(std::abs(s.shift), allowed, p.kp);
  // Magnitude and slope compare the signals after the phase shift (their overlapping parts).
  const Overlap o = overlap(t, c, s.shift);
  r.magnitude_error = magnitude_error(o.reference, o.comparison, p.dtw_window);
  r.magnitude = score_of(r.magnitude_error, p.eps_m, p.km);
  r.slope_error = slope_error(o.reference, o.comparison);
  r.slope = score_of(r.slope_error, p.eps_s, p.ks);
  r.overall = overall_rating(r.corridor, r.phase, r.magnitude, r.slope, p);
  return r;
}

std::vector<double> rating_grid(const Curve& reference, const Curve& comparison,
                                const RatingGrid& grid) {
  if (reference.x.empty() || comparison.x.empty())
    throw std::invalid_argument("ISO/TS 18571 rating: a curve without points");
  const double start = grid.start.value_or(std::max(reference.x.front(), comparison.x.front()));
  const double end = grid.end.value_or(std::min(reference.x.back(), comparison.x.back()));
  return uniform_grid(start, end, grid.step);
}

IsoRating rate_curves(const Curve& reference, const Curve& comparison, const RatingGrid& grid,
                      const IsoParameters& p) {
  const std::vector<double> x = rating_grid(reference, comparison, grid);
  const std::vector<double> t = resample(reference, x), c = resample(comparison, x);
  return iso18571_rating(t, c, p); // NaN outside a curve's range: rejected by check_pair
}

} // namespace blunt::calibrate
