#include "app/studies/calibrate_verdict.hpp"

#include "app/studies/calibrate_residuals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace blunt {
namespace {

std::string rms_text(const std::vector<std::vector<double>>& errors) {
  double sum = 0;
  size_t n = 0;
  for (const auto& e : errors)
    for (const double x : e) {
      sum += x * x;
      ++n;
    }
  char s[32];
  std::snprintf(s, sizeof s, "%.1f %%", n ? 100 * std::sqrt(sum / n) : 0.0);
  return s;
}

// An adopted model is the explanation only if its held-out residual follows no covariate (a
// permutation p below alpha over the number of targets times covariates, Bonferroni) and no
// parameter sits at a bound (where the data would push it further, unseen). Otherwise it
// explains part of the residual at most, and is reported so.
void check_adopted(CalibrationOutcome& o) {
  const CalibrationModel& m = o.models[static_cast<size_t>(o.chosen)];
  std::string why;
  for (size_t p = 0; p < m.parameters.size(); ++p)
    if (m.cv.all.u[p] < 1e-6 || m.cv.all.u[p] > 1 - 1e-6)
      why += (why.empty() ? "" : "; ") + m.parameters[p].name + " sits at a bound";
  size_t tests = 0;
  for (const auto& r : o.ranking_after)
    tests += r.size();
  for (size_t t = 0; t < o.ranking_after.size(); ++t)
    for (const calibrate::CovariateEffect& e : o.ranking_after[t])
      if (e.p_value < o.alpha / static_cast<double>(std::max<size_t>(tests, 1))) {
        char p[32];
        std::snprintf(p, sizeof p, "%.2g", e.p_value);
        why += (why.empty() ? "" : "; ") + std::string("its held-out ") + o.targets[t] +
               " residual still follows " + e.name + " (p = " + p + ")";
      }
  if (why.empty()) return;
  const CalibrationModel& base = o.models[o.base_of[static_cast<size_t>(o.chosen)]];
  o.partial = o.chosen;
  o.chosen = -1;
  o.unexplained = true;
  char p[32];
  std::snprintf(p, sizeof p, "%.2g", m.improvement.p_value);
  o.verdict = "Nothing in the library explains the residual: " + m.name +
              " lowers the held-out error from " + rms_text(base.cv.held_out) + " to " +
              rms_text(m.cv.held_out) + " RMS (paired sign-flip p = " + p +
              ") without a bias of the mean, but " + why +
              ", so it explains part of the residual at most and is not adopted.";
}

} // namespace

// A sentence naming the candidates set aside by check_designed_runs.
std::string set_aside(const CalibrationOutcome& o) {
  std::string names;
  for (const CalibrationModel& m : o.models)
    if (!m.not_analysed.empty())
      names += (names.empty() ? "" : "; ") + m.name + ": " + m.not_analysed;
  return names.empty() ? "" : " Not analysed, a designed run having failed: " + names + ".";
}

// Compares each candidate with its base, and decides (calibrate/effect_selection.hpp).
void select_candidate(CalibrationOutcome& o, const std::vector<size_t>& candidates, size_t base) {
  calibrate::SelectionOptions options{o.alpha};
  int best = -1;
  for (const size_t k : candidates) {
    CalibrationModel& m = o.models[k];
    m.improvement = calibrate::test_improvement(o.models[base].cv.held_out, m.cv.held_out, options);
    m.bias = calibrate::test_bias(m.cv.held_out, options);
    o.candidates_tried.push_back(k);
    if (m.improvement.significant &&
        (best < 0 || m.improvement.mean_score_after < o.models[best].improvement.mean_score_after))
      best = static_cast<int>(k);
  }
  const CalibrationModel& b = o.models[base];
  if (best < 0) {
    o.unexplained = b.bias.biased;
    o.verdict = b.bias.biased
                    ? "Nothing in the library explains the residual: no candidate lowers the "
                      "held-out error of " +
                          b.name + " (" + rms_text(b.cv.held_out) +
                          " RMS) beyond chance, and its held-out error is biased."
                    : "No effect added: no candidate lowers the held-out error of " + b.name +
                          " (" + rms_text(b.cv.held_out) +
                          " RMS) beyond chance, and its residual shows no bias.";
    return;
  }
  const CalibrationModel& m = o.models[best];
  char p[32];
  std::snprintf(p, sizeof p, "%.2g", m.improvement.p_value);
  if (!m.bias.biased) {
    o.chosen = best;
    o.unexplained = false;
    o.verdict = "Adopted " + m.name + ": it lowers the held-out error from " +
                rms_text(b.cv.held_out) + " to " + rms_text(m.cv.held_out) +
                " RMS (paired sign-flip p = " + p + ") and leaves no bias.";
    return;
  }
  o.partial = best;
  o.unexplained = true;
  o.verdict = "Nothing in the library explains the residual: " + m.name +
              " lowers the held-out error from " + rms_text(b.cv.held_out) + " to " +
              rms_text(m.cv.held_out) + " RMS (p = " + p +
              "), but its held-out error is still biased, so it explains part of the residual "
              "at most and is not adopted.";
}

// A sentence per target and scaling covariate where the final model's exponent lies more than
// two standard errors of the measured one away from it (calibrate/power_law.hpp): how the data
// and the model scale differently, which is what a missing effect must change.
std::string scaling_mismatch(const CalibrationOutcome& o) {
  std::string s;
  for (size_t t = 0; t < o.targets.size() && t < o.scaling_after.size(); ++t) {
    const calibrate::PowerLaw &measured = o.scaling_measured[t], &model = o.scaling_after[t];
    if (!measured.valid || !model.valid) continue;
    for (size_t c = 0; c < o.scaling_covariates.size(); ++c) {
      const double a = measured.exponents[c], se = measured.standard_errors[c],
                   b = model.exponents[c];
      if (!(std::abs(b - a) > 2 * se)) continue;
      char text[300];
      std::snprintf(text, sizeof text,
                    " The measured %s goes as %s^%.2f +- %.2f, %s held out as %s^%.2f.",
                    o.targets[t].c_str(), o.scaling_covariates[c].c_str(), a, se,
                    o.after_model.c_str(), o.scaling_covariates[c].c_str(), b);
      s += text;
    }
  }
  return s;
}

// A sentence for the verdict on each target where the final model's held-out mean absolute
// error is no better than that of no model at all (calibrate::held_out_mean_errors).
std::string against_no_model(const CalibrationOutcome& o, const CalibrationModel& m) {
  std::string s;
  for (size_t t = 0; t < o.targets.size(); ++t) {
    double model = 0, none = 0;
    for (size_t i = 0; i < o.no_model_errors.size(); ++i) {
      model += std::abs(m.cv.held_out[i][t]);
      none += std::abs(o.no_model_errors[i][t]);
    }
    if (!(model >= none)) continue;
    const double n = static_cast<double>(o.no_model_errors.size());
    char text[200];
    std::snprintf(text, sizeof text,
                  " Held out, %s predicts %s no better than no model: %.1f %% mean absolute "
                  "error against %.1f %% for the other cases' geometric mean.",
                  m.name.c_str(), o.targets[t].c_str(), 100 * model / n, 100 * none / n);
    s += text;
  }
  return s;
}

// The selection's winner, checked at once (check_adopted), so that a second effect is tried on
// top of a candidate demoted there as on one whose residual stays biased.
void check_chosen(CalibrationOutcome& o) {
  if (o.chosen < 0) return;
  o.ranking_after = rank_residuals(o, o.models[static_cast<size_t>(o.chosen)].cv.held_out);
  check_adopted(o);
}

} // namespace blunt
