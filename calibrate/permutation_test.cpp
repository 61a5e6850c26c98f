#include "calibrate/permutation_test.hpp"

#include "calibrate/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace blunt::calibrate {
namespace {

// SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): a small generator whose output is fixed by its
// definition, unlike std::uniform_int_distribution's, so p-values agree across libraries.
class SplitMix64 {
public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) by rejection (no modulo bias).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t v;
    do
      v = next();
    while (v >= limit);
    return v % n;
  }

private:
  std::uint64_t state_;
};

std::uint64_t factorial_capped(size_t n, std::uint64_t cap) {
  std::uint64_t f = 1;
  for (size_t k = 2; k <= n; ++k) {
    if (f > cap / k) return cap + 1;
    f *= k;
  }
  return f;
}

bool at_least_as_extreme(double value, double observed, Alternative a) {
  // A relative tolerance, so that permutations equal to the observed one in exact arithmetic
  // count as equal despite rounding.
  const double tol = 1e-12 * std::max(1.0, std::abs(observed));
  if (a == Alternative::two_sided) return std::abs(value) >= std::abs(observed) - tol;
  return value >= observed - tol;
}

} // namespace

double correlation_p_value(std::span<const double> x, std::span<const double> y, Correlation kind,
                           Alternative alternative, const PermutationOptions& options) {
  const size_t n = x.size();
  if (n < 3 || y.size() != n) return 1;
  // Spearman is Pearson on ranks: rank once, then permute the ranks.
  std::vector<double> xs(x.begin(), x.end()), ys(y.begin(), y.end());
  if (kind == Correlation::spearman) {
    xs = ranks(x);
    ys = ranks(y);
  }
  const double observed = pearson(xs, ys);
  const std::uint64_t total = factorial_capped(n, options.exact_limit);
  if (total <= options.exact_limit) {
    std::vector<size_t> p(n);
    std::iota(p.begin(), p.end(), size_t{0});
    std::vector<double> permuted(n);
    std::uint64_t count = 0, seen = 0;
    do {
      for (size_t i = 0; i < n; ++i)
        permuted[i] = ys[p[i]];
      count += at_least_as_extreme(pearson(xs, permuted), observed, alternative);
      ++seen;
    } while (std::next_permutation(p.begin(), p.end()));
    return static_cast<double>(count) / static_cast<double>(seen);
  }
  SplitMix64 rng(options.seed);
  std::vector<double> permuted = ys;
  long count = 0;
  for (long k = 0; k < options.permutations; ++k) {
    for (size_t i = n - 1; i > 0; --i) // Fisher-Yates
      std::swap(permuted[i], permuted[rng.below(i + 1)]);
    count += at_least_as_extreme(pearson(xs, permuted), observed, alternative);
  }
  return (1.0 + static_cast<double>(count)) / (1.0 + static_cast<double>(options.permutations));
}

double sign_flip_p_value(std::span<const double> d, Alternative alternative,
                         const PermutationOptions& options) {
  const size_t n = d.size();
  if (n == 0) return 1;
  const double observed = mean(d);
  const auto flipped_mean = [&](auto sign_of) {
    double s = 0;
    for (size_t i = 0; i < n; ++i)
      s += sign_of(i) ? -d[i] : d[i];
    return s / static_cast<double>(n);
  };
  if (n < 63 && (std::uint64_t{1} << n) <= options.exact_limit) {
    const std::uint64_t total = std::uint64_t{1} << n;
    std::uint64_t count = 0;
    for (std::uint64_t mask = 0; mask < total; ++mask)
      count += at_least_as_extreme(flipped_mean([&](size_t i) { return (mask >> i) & 1; }),
                                   observed, alternative);
    return static_cast<double>(count) / static_cast<double>(total);
  }
  SplitMix64 rng(options.seed);
  long count = 0;
  std::vector<bool> flip(n);
  for (long k = 0; k < options.permutations; ++k) {
    for (size_t i = 0; i < n; ++i)
      flip[i] = rng.next() >> 63;
    count +=
        at_least_as_extreme(flipped_mean([&](size_t i) { return flip[i]; }), observed, alternative);
  }
  return (1.0 + static_cast<double>(count)) / (1.0 + static_cast<double>(options.permutations));
}

} // namespace blunt::calibrate
