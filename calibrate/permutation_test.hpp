// Permutation tests for small samples, whose p-values hold without any assumption on the
// distribution of the data (Good, "Permutation, Parametric and Bootstrap Tests of Hypotheses",
// 3rd ed., Springer 2005, ch. 3).
//
// - correlation_p_value: H0 "y does not depend on x"; every pairing of the y's with the x's is
//   equally likely under H0. Exact (all n! permutations) when n! <= options.exact_limit, else
//   options.permutations random ones drawn from a fixed seed, with p = (1 + k) / (1 + N)
//   (k: permutations at least as extreme), which never understates p.
// - sign_flip_p_value: H0 "the paired differences d_i are symmetric about 0"; every sign vector
//   is equally likely. Exact (2^n) when 2^n <= exact_limit, else random as above.
//
// Both are deterministic: the same data give the same p, on any machine.
#pragma once

#include <cstdint>
#include <span>

namespace blunt::calibrate {

enum class Correlation { pearson, spearman };
enum class Alternative {
  two_sided, // |statistic| at least as large as observed
  greater    // statistic at least as large as observed (positive association, positive mean)
};

struct PermutationOptions {
  std::uint64_t exact_limit = 400000; // 9! = 362880: exact up to 9 cases, 2^18 sign vectors
  long permutations = 20000;          // random permutations otherwise (>= 10^4)
  std::uint64_t seed = 20261217;
};

double correlation_p_value(std::span<const double> x, std::span<const double> y, Correlation kind,
                           Alternative alternative, const PermutationOptions& options = {});

// Statistic: the mean of d.
double sign_flip_p_value(std::span<const double> d, Alternative alternative,
                         const PermutationOptions& options = {});

} // namespace blunt::calibrate
