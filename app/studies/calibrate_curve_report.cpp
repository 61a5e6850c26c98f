#include "app/studies/calibrate_curve_report.hpp"

#include <cmath>
#include <cstdio>

namespace blunt {

using nlohmann::ordered_json;

namespace {

constexpr const char* not_fitted =
    "The ISO/TS 18571 rating is reported, not fitted: it is not a smooth function of the "
    "parameters (an integer phase shift, a time-warping path, scores clipped at 0 and 1), so a "
    "surrogate over a few designed runs would not follow it, and it is no relative error to weigh "
    "beside the other targets. The fit sees a curve through its scalar targets (peak, time or "
    "deflection of the peak, impulse or work over the interval), measured on the test mean and "
    "simulated on the filtered curve by the same code; the rating of a held-out case is then "
    "that of a run whose parameters never saw the case's curve.";

std::vector<size_t> curve_comparisons(const CalibrationSet& set) {
  std::vector<size_t> k;
  for (size_t c = 0; c < set.validation.comparisons.size(); ++c)
    if (set.validation.comparisons[c].kind == Comparison::Kind::curve) k.push_back(c);
  return k;
}

// The targets a curve comparison gives the fit.
std::vector<std::string> curve_targets(const CalibrationSet& set, size_t comparison) {
  std::vector<std::string> names;
  for (const CalibrationTarget& t : set.targets)
    if (t.comparison == comparison && t.feature != CurveFeature::none) names.push_back(t.name);
  return names;
}

const RunCurve* find(const std::vector<RunCurve>& curves, size_t comparison) {
  for (const RunCurve& c : curves)
    if (c.comparison == comparison) return &c;
  return nullptr;
}

// The model whose solver runs give "after": the adopted one, or the best partial one.
const CalibrationModel* final_model(const CalibrationOutcome& o) {
  const int k = o.chosen >= 0 ? o.chosen : o.partial;
  return k >= 0 && static_cast<size_t>(k) < o.models.size() ? &o.models[static_cast<size_t>(k)]
                                                            : nullptr;
}

ordered_json rated_json(const RunCurve* c) {
  if (!c) return nullptr;
  return {{"rating", c->rating ? ordered_json(*c->rating) : ordered_json(nullptr)},
          {"peak_N", c->rating ? ordered_json(c->simulated_peak) : ordered_json(nullptr)},
          {"note", c->note}};
}

std::string rating_text(const RunCurve* c) {
  if (!c || !c->rating) return "-";
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", *c->rating);
  return s;
}

std::string peak_text(const RunCurve* c) {
  if (!c || !c->rating) return "-";
  char s[32];
  std::snprintf(s, sizeof s, "%.4g", c->simulated_peak);
  return s;
}

// The ids of the used cases other than the i-th: what the fit without case i saw.
std::vector<std::string> others(const CalibrationOutcome& o, size_t i) {
  std::vector<std::string> ids;
  for (size_t j = 0; j < o.used.size(); ++j)
    if (j != i) ids.push_back(o.cases[o.used[j]].id);
  return ids;
}

} // namespace

ordered_json curves_json(const CalibrationSet& set, const CalibrationOutcome& o) {
  const std::vector<size_t> curves = curve_comparisons(set);
  if (curves.empty() || o.models.empty()) return nullptr;
  const CalibrationModel* m = final_model(o);
  ordered_json list = ordered_json::array();
  for (const size_t c : curves)
    list.push_back(
        {{"name", set.validation.comparisons[c].name}, {"targets", curve_targets(set, c)}});
  ordered_json cases = ordered_json::array();
  for (size_t i = 0; i < o.used.size(); ++i) {
    const CalibrationCase& k = o.cases[o.used[i]];
    ordered_json per = ordered_json::object();
    for (const size_t c : curves) {
      const RunCurve* before = find(k.before_curves, c);
      ordered_json e = {
          {"measured_peak_N", before ? ordered_json(before->measured_peak) : ordered_json(nullptr)},
          {"before", rated_json(before)}};
      if (m && i < m->verified_curves.size())
        e["at_fit"] = rated_json(find(m->verified_curves[i], c));
      if (m && i < m->held_out_curves.size())
        e["held_out"] = rated_json(find(m->held_out_curves[i], c));
      per[set.validation.comparisons[c].name] = e;
    }
    cases.push_back({{"case", k.id}, {"curves", per}, {"held_out_fit_saw", others(o, i)}});
  }
  std::vector<std::string> all;
  for (const size_t u : o.used)
    all.push_back(o.cases[u].id);
  return {
      {"comparisons", list},          {"rating_fitted", false},
      {"why_not_fitted", not_fitted}, {"model", m ? ordered_json(m->name) : ordered_json(nullptr)},
      {"full_fit_saw", all},          {"cases", cases}};
}

void md_curves(std::ostream& md, const CalibrationSet& set, const CalibrationOutcome& o) {
  const std::vector<size_t> curves = curve_comparisons(set);
  if (curves.empty() || o.models.empty()) return;
  const CalibrationModel* m = final_model(o);
  md << "\n## Curves (ISO/TS 18571 rating and peak force, reported)\n\n" << not_fitted << "\n\n";
  for (const size_t c : curves) {
    const std::string& name = set.validation.comparisons[c].name;
    const std::vector<std::string> targets = curve_targets(set, c);
    md << "### " << name << "\n\n";
    if (targets.empty()) {
      md << "Not a target: no fit saw this curve.\n\n";
    } else {
      md << "Targets:";
      for (const std::string& t : targets)
        md << " " << t;
      md << ". The fit at the full fit saw the curves of all " << o.used.size()
         << " fitted cases; each held-out fit saw every fitted case's curve but its own.\n\n";
    }
    if (!m) {
      md << "No model beyond the baseline was adopted or explains part of the residual: the "
            "baseline's ratings stand.\n\n";
    } else {
      md << "After: " << m->name << ", the solver at the full fit and at the case's held-out "
         << "fit.\n\n";
    }
    md << "| case | rating before | at the full fit | held out | peak N measured | before | at "
          "the full fit | held out | the held-out fit saw |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (size_t i = 0; i < o.used.size(); ++i) {
      const CalibrationCase& k = o.cases[o.used[i]];
      const RunCurve* before = find(k.before_curves, c);
      const RunCurve* fit =
          m && i < m->verified_curves.size() ? find(m->verified_curves[i], c) : nullptr;
      const RunCurve* held =
          m && i < m->held_out_curves.size() ? find(m->held_out_curves[i], c) : nullptr;
      char measured[32] = "-";
      if (before) std::snprintf(measured, sizeof measured, "%.4g", before->measured_peak);
      md << "| " << k.id << " | " << rating_text(before) << " | " << rating_text(fit) << " | "
         << rating_text(held) << " | " << measured << " | " << peak_text(before) << " | "
         << peak_text(fit) << " | " << peak_text(held) << " | "
         << (targets.empty() ? std::string("-")
                             : "the " + std::to_string(o.used.size() - 1) + " others, not " + k.id)
         << " |\n";
    }
    md << "\n";
  }
}

} // namespace blunt
