// Whether adding a candidate effect to a model explains its residual, from held-out errors.
//
// Criterion (stated in every report): a candidate is better than the model it extends when its
// per-case held-out score s_i (mean over targets of the squared relative error, case i left out
// of the fit) is lower on average and the paired one-sided sign-flip permutation test on the
// differences d_i = s_i(model) - s_i(candidate) gives p < alpha (exact over the 2^n sign
// vectors for n <= 18). A chance improvement bought by extra free parameters does not pass: under
// H0 (the effect adds nothing) the held-out differences are symmetric about zero, whatever the
// number of parameters, because each held-out case is predicted from a fit that never saw it.
//
// The residual it leaves is then checked: per target, a two-sided sign-flip test of the mean
// held-out error (a bias), at alpha / targets (Bonferroni). A candidate that improves but leaves
// a bias explains part of the residual only, and is reported so, never as the explanation.
#pragma once

#include <string>
#include <vector>

namespace blunt::calibrate {

struct SelectionOptions {
  double alpha = 0.05;
};

// Per case, the mean over targets of the squared relative error.
std::vector<double> case_scores(const std::vector<std::vector<double>>& errors);

struct ImprovementTest {
  double mean_score_before = 0, mean_score_after = 0;
  double p_value = 1;
  bool significant = false;
};

ImprovementTest test_improvement(const std::vector<std::vector<double>>& held_out_before,
                                 const std::vector<std::vector<double>>& held_out_after,
                                 const SelectionOptions& options = {});

struct BiasTest {
  std::vector<double> mean_error, p_value; // per target
  bool biased = false;                     // some target's p < alpha / targets
};

BiasTest test_bias(const std::vector<std::vector<double>>& held_out,
                   const SelectionOptions& options = {});

} // namespace blunt::calibrate
