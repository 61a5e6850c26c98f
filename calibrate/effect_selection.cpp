#include "calibrate/effect_selection.hpp"

#include "calibrate/permutation_test.hpp"
#include "calibrate/statistics.hpp"

namespace blunt::calibrate {

std::vector<double> case_scores(const std::vector<std::vector<double>>& errors) {
  std::vector<double> s;
  for (const auto& e : errors) {
    double sum = 0;
    for (const double x : e)
      sum += x * x;
    s.push_back(e.empty() ? 0 : sum / static_cast<double>(e.size()));
  }
  return s;
}

ImprovementTest test_improvement(const std::vector<std::vector<double>>& held_out_before,
                                 const std::vector<std::vector<double>>& held_out_after,
                                 const SelectionOptions& options) {
  ImprovementTest t;
  const std::vector<double> before = case_scores(held_out_before);
  const std::vector<double> after = case_scores(held_out_after);
  std::vector<double> d;
  for (size_t i = 0; i < before.size() && i < after.size(); ++i)
    d.push_back(before[i] - after[i]);
  t.mean_score_before = mean(before);
  t.mean_score_after = mean(after);
  t.p_value = sign_flip_p_value(d, Alternative::greater);
  t.significant = mean(d) > 0 && t.p_value < options.alpha;
  return t;
}

BiasTest test_bias(const std::vector<std::vector<double>>& held_out,
                   const SelectionOptions& options) {
  BiasTest b;
  const size_t targets = held_out.empty() ? 0 : held_out.front().size();
  for (size_t t = 0; t < targets; ++t) {
    std::vector<double> e;
    for (const auto& row : held_out)
      e.push_back(row[t]);
    b.mean_error.push_back(mean(e));
    b.p_value.push_back(sign_flip_p_value(e, Alternative::two_sided));
    if (b.p_value.back() < options.alpha / static_cast<double>(targets)) b.biased = true;
  }
  return b;
}

} // namespace blunt::calibrate
