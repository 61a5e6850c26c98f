#include "app/studies/calibrate_report.hpp"

#include "app/output/report.hpp"
#include "app/studies/calibrate_curve_report.hpp"
#include "app/studies/calibrate_plots.hpp"
#include "blunt_version.hpp"
#include "calibrate/statistics.hpp"
#include "model/core/number_text.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace blunt {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr const char* criterion =
    "Each model's free parameters are fitted by BOBYQA/COBYLA (NLopt) within their bounds to the "
    "sum of squared relative errors over cases and targets, on surrogates of the "
    "designed runs, under leave-one-out cross-validation. A candidate is adopted when its "
    "per-case held-out score (mean squared relative error over the targets) is lower than the "
    "model it extends on average with a paired one-sided sign-flip permutation test p < alpha "
    "(exact over 2^n sign vectors), and its held-out error shows no bias in any target "
    "(two-sided sign-flip test of the mean, p < alpha / targets), its held-out residual follows "
    "no covariate (permutation p < alpha / (targets x covariates)) and no parameter sits at a "
    "bound. A candidate that improves but fails one of these is reported as explaining part of "
    "the residual, not adopted.";

constexpr const char* surrogate_text =
    "per case and target, over a full-factorial grid of designed runs in the parameters' unit "
    "coordinates (5 levels for one parameter, 3 per parameter for more, unless the set says "
    "`levels`), either a full quadratic response surface fitted by least squares, checked by "
    "refitting without each design point in turn and predicting it, or a piecewise-linear "
    "(multilinear) interpolant of the grid, which follows a kink, checked by predicting each "
    "point interior along an axis from its two neighbours; the set's `surrogate` (or "
    "--surrogate) picks one, and both kinds' errors are reported. "
    "The error reported is the largest over cases, targets and points, relative to the measured "
    "value";

double pct(double fraction) {
  return 100 * fraction;
}

std::string f1(double v) {
  return std::isfinite(v) ? number_text("%.1f", v) : "-";
}

std::string g4(double v) {
  return std::isfinite(v) ? number_text("%.4g", v) : "-";
}

std::vector<double> target_column(const std::vector<std::vector<double>>& e, size_t t) {
  std::vector<double> c;
  for (const auto& row : e)
    if (std::isfinite(row[t])) c.push_back(row[t]);
  return c;
}

ordered_json summary_json(const calibrate::ErrorSummary& s) {
  return {{"cases", s.count},
          {"mean_signed_pct", pct(s.mean_signed)},
          {"mean_absolute_pct", pct(s.mean_absolute)},
          {"rms_pct", pct(s.rms)}};
}

ordered_json summaries_json(const CalibrationOutcome& o,
                            const std::vector<std::vector<double>>& errors) {
  ordered_json j = ordered_json::object();
  for (size_t t = 0; t < o.targets.size(); ++t)
    j[o.targets[t]] = summary_json(calibrate::summarize_errors(target_column(errors, t)));
  return j;
}

ordered_json power_law_json(const CalibrationOutcome& o,
                            const std::vector<calibrate::PowerLaw>& laws) {
  ordered_json j = ordered_json::object();
  for (size_t t = 0; t < laws.size() && t < o.targets.size(); ++t) {
    const calibrate::PowerLaw& law = laws[t];
    if (!law.valid) {
      j[o.targets[t]] = nullptr;
      continue;
    }
    ordered_json e = ordered_json::object(), se = ordered_json::object();
    for (size_t c = 0; c < o.scaling_covariates.size(); ++c) {
      e[o.scaling_covariates[c]] = law.exponents[c];
      se[o.scaling_covariates[c]] = law.standard_errors[c];
    }
    j[o.targets[t]] = {{"log_prefactor", law.log_prefactor},
                       {"exponents", e},
                       {"standard_errors", se},
                       {"r2", law.r2}};
  }
  return j;
}

ordered_json replicates_json(const CalibrationOutcome& o) {
  ordered_json pairs = ordered_json::array();
  for (size_t p = 0; p < o.replicates.pairs.size(); ++p) {
    const calibrate::NearReplicatePair& pair = o.replicates.pairs[p];
    ordered_json floor = ordered_json::object(), spread = ordered_json::object();
    for (size_t t = 0; t < o.targets.size(); ++t) {
      floor[o.targets[t]] = pct(pair.floor[t]);
      spread[o.targets[t]] = pct(o.replicate_model_spread[p][t]);
    }
    pairs.push_back({{"cases", {o.cases[o.used[pair.first]].id, o.cases[o.used[pair.second]].id}},
                     {"input_difference_pct", pct(pair.input_difference)},
                     {"floor_pct", floor},
                     {"baseline_spread_pct", spread}});
  }
  ordered_json floor = ordered_json::object();
  for (size_t t = 0; t < o.targets.size(); ++t)
    floor[o.targets[t]] = pct(o.replicates.mean_absolute[t]);
  return {{"tolerance_pct", pct(o.replicate_tolerance)},
          {"pairs", pairs},
          {"mean_absolute_floor_pct", floor}};
}

ordered_json ranking_json(const CalibrationOutcome& o,
                          const std::vector<std::vector<calibrate::CovariateEffect>>& r) {
  ordered_json j = ordered_json::object();
  for (size_t t = 0; t < r.size(); ++t) {
    ordered_json list = ordered_json::array();
    for (const calibrate::CovariateEffect& e : r[t])
      list.push_back({{"covariate", e.name},
                      {"unit", e.unit},
                      {"r2", e.r2},
                      {"slope_per_unit", e.slope},
                      {"spearman", e.spearman},
                      {"p_value", e.p_value}});
    j[o.targets[t]] = list;
  }
  return j;
}

std::vector<std::vector<double>> before_errors(const CalibrationOutcome& o) {
  std::vector<std::vector<double>> e;
  for (const size_t u : o.used)
    e.push_back(o.cases[u].before_error);
  return e;
}

ordered_json model_json(const CalibrationOutcome& o, size_t k) {
  const CalibrationModel& m = o.models[k];
  ordered_json params = ordered_json::array();
  for (size_t p = 0; p < m.parameters.size(); ++p) {
    const calibrate::Parameter& q = m.parameters[p];
    params.push_back(
        {{"name", q.name},
         {"unit", q.unit},
         {"lower", q.lower},
         {"upper", q.upper},
         {"start", q.start},
         {"neutral", std::isfinite(q.neutral) ? ordered_json(q.neutral) : ordered_json(nullptr)},
         {"scale", q.log_scale ? "log" : "linear"},
         {"fitted", m.fitted[p]},
         {"standard_error", m.standard_error[p]}});
  }
  ordered_json held = ordered_json::array();
  for (size_t i = 0; i < o.used.size(); ++i) {
    ordered_json e = ordered_json::object();
    for (size_t t = 0; t < o.targets.size(); ++t)
      e[o.targets[t]] = pct(m.cv.held_out[i][t]);
    held.push_back({{"case", o.cases[o.used[i]].id}, {"error_pct", e}});
  }
  ordered_json j = {
      {"name", m.name},
      {"extends", o.models[o.base_of[k]].name},
      {"parameters", params},
      {"design_points", m.design.size()},
      {"surrogate", calibrate::surrogate_name(m.surrogate)},
      {"surrogate_held_out_error_pct", std::isfinite(m.surrogate_error)
                                           ? ordered_json(pct(m.surrogate_error))
                                           : ordered_json(nullptr)},
      {"other_surrogate_held_out_error_pct", std::isfinite(m.other_surrogate_error)
                                                 ? ordered_json(pct(m.other_surrogate_error))
                                                 : ordered_json(nullptr)},
      {"held_out", held},
      {"held_out_summary", summaries_json(o, m.cv.held_out)},
      {"fitted_summary_surrogate", summaries_json(o, m.fitted_errors)}};
  if (k != 0)
    j["improvement"] = {{"mean_score_base", m.improvement.mean_score_before},
                        {"mean_score", m.improvement.mean_score_after},
                        {"p_value", m.improvement.p_value},
                        {"significant", m.improvement.significant}};
  ordered_json bias = ordered_json::object();
  for (size_t t = 0; t < m.bias.p_value.size(); ++t)
    bias[o.targets[t]] = {{"mean_error_pct", pct(m.bias.mean_error[t])},
                          {"p_value", m.bias.p_value[t]}};
  j["bias"] = {{"biased", m.bias.biased}, {"per_target", bias}};
  if (!m.verified_errors.empty()) j["solver_at_fit_summary"] = summaries_json(o, m.verified_errors);
  if (!m.held_out_solver_errors.empty())
    j["solver_held_out_summary"] = summaries_json(o, m.held_out_solver_errors);
  return j;
}

void write_csv(const fs::path& path, const CalibrationOutcome& o) {
  std::ofstream csv(path);
  csv << "case,target,stage,model,measured,simulated,error_pct";
  for (size_t c = 0; c < o.covariate_names.size(); ++c)
    csv << ',' << o.covariate_names[c];
  csv << '\n';
  csv.precision(8);
  const auto row = [&](const CalibrationCase& k, size_t t, const std::string& stage,
                       const std::string& model, double error) {
    csv << k.id << ',' << o.targets[t] << ',' << stage << ',' << model << ',' << k.measured[t]
        << ',' << k.measured[t] * (1 + error) << ',' << pct(error);
    for (const double c : k.covariates)
      csv << ',' << c;
    csv << '\n';
  };
  for (const size_t u : o.used)
    for (size_t t = 0; t < o.targets.size(); ++t)
      row(o.cases[u], t, "before", "baseline", o.cases[u].before_error[t]);
  for (const CalibrationModel& m : o.models)
    for (size_t i = 0; i < o.used.size() && m.analysed; ++i)
      for (size_t t = 0; t < o.targets.size(); ++t) {
        row(o.cases[o.used[i]], t, "held_out", m.name, m.cv.held_out[i][t]);
        if (!m.verified_errors.empty())
          row(o.cases[o.used[i]], t, "solver_at_fit", m.name, m.verified_errors[i][t]);
      }
}

// The power laws of each target on the impact energy and the organ mass: the measurements, the
// baseline before and the final model held out (calibrate/power_law.hpp).
void md_scaling(std::ostream& md, const CalibrationOutcome& o) {
  if (o.scaling_covariates.empty() || o.scaling_measured.empty()) return;
  md << "\n### How each target scales (least-squares power law, in logarithms)\n\n"
        "An elastic organ struck by a free impactor is a spring: its peak force goes as "
        "impactor_energy^0.5; one crushed into the steep part of a stiffening law, as "
        "impactor_energy^1 or more. Exponents +- their standard errors.\n\n| target | values |";
  for (const std::string& c : o.scaling_covariates)
    md << " exponent on " << c << " |";
  md << " R^2 |\n|---|---|";
  for (size_t c = 0; c < o.scaling_covariates.size(); ++c)
    md << "---:|";
  md << "---:|\n";
  for (size_t t = 0; t < o.targets.size(); ++t) {
    const std::pair<const char*, const std::vector<calibrate::PowerLaw>*> rows[] = {
        {"measured", &o.scaling_measured},
        {"baseline, before", &o.scaling_before},
        {"held out", &o.scaling_after}};
    for (const auto& [label, laws] : rows) {
      if (t >= laws->size()) continue;
      const calibrate::PowerLaw& law = (*laws)[t];
      md << "| " << o.targets[t] << " | "
         << (std::string(label) == "held out" ? o.after_model + ", held out" : label) << " |";
      for (size_t c = 0; c < o.scaling_covariates.size(); ++c)
        md << " "
           << (law.valid ? g4(law.exponents[c]) + " +- " + g4(law.standard_errors[c])
                         : std::string("-"))
           << " |";
      md << " " << (law.valid ? g4(law.r2) : std::string("-")) << " |\n";
    }
  }
}

// The near-replicates (calibrate/near_replicates.hpp): pairs of cases built from nearly the same
// inputs, and the error their scatter leaves to any model of those inputs.
void md_replicates(std::ostream& md, const CalibrationOutcome& o) {
  md << "\n### Near-replicates (every template parameter within " << g4(pct(o.replicate_tolerance))
     << " %)\n\n";
  if (o.replicates.pairs.empty()) {
    md << "None: no two fitted cases were built from inputs this close.\n";
    return;
  }
  md << "| cases | largest input difference |";
  for (const std::string& t : o.targets)
    md << " " << t << " measured | scatter floor | baseline's own spread |";
  md << "\n|---|---:|";
  for (size_t t = 0; t < o.targets.size(); ++t)
    md << "---|---:|---:|";
  md << "\n";
  for (size_t p = 0; p < o.replicates.pairs.size(); ++p) {
    const calibrate::NearReplicatePair& pair = o.replicates.pairs[p];
    const CalibrationCase &a = o.cases[o.used[pair.first]], &b = o.cases[o.used[pair.second]];
    md << "| " << a.id << " & " << b.id << " | " << f1(pct(pair.input_difference)) << " % |";
    for (size_t t = 0; t < o.targets.size(); ++t)
      md << " " << g4(a.measured[t]) << " / " << g4(b.measured[t]) << " | "
         << f1(pct(pair.floor[t])) << " % | " << f1(pct(o.replicate_model_spread[p][t])) << " % |";
    md << "\n";
  }
  md << "\nA model of these inputs that gives the two cases of a pair one value errs, summed over "
        "the pair, by at least the scatter floor |a - b| / max(|a|, |b|), whatever its "
        "parameters. Over the "
     << o.used.size() << " fitted cases that is a mean absolute error of at least";
  for (size_t t = 0; t < o.targets.size(); ++t)
    md << (t ? "," : "") << " " << f1(pct(o.replicates.mean_absolute[t])) << " % in "
       << o.targets[t];
  md << ". The baseline's own spread shows how far the model tells the pair apart (when it is "
        "well under the floor, the floor holds for the model to within about that spread).\n";
}

void md_summary_rows(std::ostream& md, const CalibrationOutcome& o, const std::string& label,
                     const std::vector<std::vector<double>>& errors) {
  for (size_t t = 0; t < o.targets.size(); ++t) {
    const calibrate::ErrorSummary s = calibrate::summarize_errors(target_column(errors, t));
    md << "| " << label << " | " << o.targets[t] << " | " << s.count << " | "
       << f1(pct(s.mean_signed)) << " % | " << f1(pct(s.mean_absolute)) << " % | " << f1(pct(s.rms))
       << " % |\n";
  }
}

void md_ranking(std::ostream& md, const CalibrationOutcome& o,
                const std::vector<std::vector<calibrate::CovariateEffect>>& r) {
  for (size_t t = 0; t < r.size(); ++t) {
    md << "\n"
       << o.targets[t] << ":\n\n| covariate | R^2 | slope (per unit) | Spearman | p |\n"
       << "|---|---:|---:|---:|---:|\n";
    for (const calibrate::CovariateEffect& e : r[t])
      md << "| " << e.name << " (" << e.unit << ") | " << g4(e.r2) << " | " << g4(e.slope) << " | "
         << g4(e.spearman) << " | " << g4(e.p_value) << " |\n";
  }
}

// The header of a per-case table with the same columns for every target: "| case |", then per
// target `columns` (each " <target> " prefixed to the first) and `alignment`.
void md_per_target_header(std::ostream& md, const CalibrationOutcome& o, const std::string& columns,
                          const std::string& alignment) {
  md << "| case |";
  for (const std::string& t : o.targets)
    md << " " << t << " " << columns;
  md << "\n|---|";
  for (size_t t = 0; t < o.targets.size(); ++t)
    md << alignment;
  md << "\n";
}

std::string design_keys(const CalibrationSet& set) {
  std::string keys;
  for (const CaseOverride& d : set.design.set)
    keys += (keys.empty() ? "`" : ", `") + d.key + " = " + d.value + "`";
  return keys;
}

// The designed runs' resolution against the set's, at the baseline (calibrate/
// fidelity_correction.hpp): how far the coarse runs are off, and the correction applied.
void md_design(std::ostream& md, const CalibrationSet& set, const CalibrationOutcome& o) {
  if (set.design.set.empty()) return;
  const bool ratio = set.design.correction == calibrate::CorrectionKind::ratio;
  md << "\n### The designed runs' resolution\n\n"
     << "The surrogates' designed runs have the set's `[design]` keys (" << design_keys(set)
     << "); the baseline before and the solver at the fit do not. "
     << (ratio ? "Per case and target, the designed runs' values are scaled by the set's baseline "
                 "over the design's (the scaling factor of global-local approximation, Haftka "
                 "1991), so the two agree at the baseline; what the design's resolution does to "
                 "one effect more than to the baseline shows in the solver runs at the fit."
               : "`correction = \"none\"`: the designed runs' values are taken as they are.")
     << "\n\n";
  md_per_target_header(md, o, "at the design's resolution | the set's | correction |",
                       "---:|---:|---|");
  for (const size_t u : o.used) {
    const CalibrationCase& k = o.cases[u];
    md << "| " << k.id << " |";
    for (size_t t = 0; t < o.targets.size(); ++t) {
      const calibrate::FidelityCorrection& c = k.correction[t];
      md << " " << g4(k.design_simulated[t]) << " | " << g4(k.before_simulated[t]) << " | "
         << (c.shift != 0 ? "+ " + g4(c.shift) : "x " + g4(c.scale)) << " |";
    }
    md << "\n";
  }
}

// The report in sections, each writing its Markdown and its part of calibration.json side by
// side. The Markdown follows the sections' order; calibration.json keeps its keys in the order
// of kJsonKeys, whichever section fills them.
struct Report {
  std::ostream& md;
  ordered_json& j;
  const CalibrationSet& set;
  const CalibrationOutcome& o;
};

constexpr const char* kJsonKeys[] = {"title",
                                     "set",
                                     "command",
                                     "verdict",
                                     "adopted",
                                     "adopted_effects",
                                     "partial",
                                     "unexplained_residual",
                                     "criterion",
                                     "alpha",
                                     "surrogate",
                                     "targets",
                                     "covariates",
                                     "run_phases",
                                     "wall_seconds",
                                     "compare",
                                     "design",
                                     "cases",
                                     "no_model_summary",
                                     "near_replicates",
                                     "scaling",
                                     "before_summary",
                                     "ranking_before",
                                     "models",
                                     "ranking_after",
                                     "curves",
                                     "provenance"};

// The title, the verdict and how it was decided; what was fitted against what.
void verdict_section(Report& r) {
  const CalibrationOutcome& o = r.o;
  r.md << "# Calibration: " << r.set.title << "\n\n";
  if (!o.command.empty()) r.md << "Command: `" << o.command << "`\n\n";
  r.md << "## Verdict\n\n" << o.verdict << "\n\n";
  r.md << "Criterion (alpha = " << o.alpha << "): " << criterion
       << "\n\nSurrogate: " << surrogate_text << ".\n\n";

  ordered_json& j = r.j;
  j["title"] = r.set.title;
  j["set"] = r.set.file;
  j["command"] = o.command;
  j["verdict"] = o.verdict;
  j["adopted"] = o.chosen >= 0 ? ordered_json(o.models[o.chosen].name) : ordered_json(nullptr);
  ordered_json adopted_effects = ordered_json::array();
  if (o.chosen >= 0)
    for (size_t p = 1; p < o.models[o.chosen].parts.size(); ++p)
      adopted_effects.push_back(o.models[o.chosen].parts[p]->name);
  j["adopted_effects"] = adopted_effects;
  j["partial"] = o.partial >= 0 ? ordered_json(o.models[o.partial].name) : ordered_json(nullptr);
  j["unexplained_residual"] = o.unexplained;
  j["criterion"] = criterion;
  j["alpha"] = o.alpha;
  j["surrogate"] = surrogate_text;
  j["targets"] = o.targets;
  ordered_json covariates = ordered_json::array();
  for (size_t c = 0; c < o.covariate_names.size(); ++c)
    covariates.push_back({{"name", o.covariate_names[c]}, {"unit", o.covariate_units[c]}});
  j["covariates"] = covariates;
}

// The solver runs of each phase, from the cache or run, and the whole calibration's time.
void runs_section(Report& r) {
  const CalibrationOutcome& o = r.o;
  r.md << "## Runs\n\n";
  for (size_t p = 0; p < o.tallies.size(); ++p)
    r.md << "- phase " << p + 1 << ": " << o.tallies[p].total << " solver runs, "
         << o.tallies[p].cached << " from the cache, " << o.tallies[p].ran << " run in "
         << f1(o.tallies[p].wall_seconds) << " s, " << o.tallies[p].failed << " failed\n";
  r.md << "- whole calibration: " << f1(o.wall_seconds) << " s\n";
  if (!r.set.design.set.empty())
    r.md << "- the designed runs at the design's resolution (" << design_keys(r.set)
         << "), the baseline before and the solver at the fit at the set's own\n";
  r.md << "\n";

  ordered_json runs = ordered_json::array();
  for (const RunTally& t : o.tallies)
    runs.push_back({{"runs", t.total},
                    {"cached", t.cached},
                    {"ran", t.ran},
                    {"failed", t.failed},
                    {"wall_seconds", t.wall_seconds}});
  r.j["run_phases"] = runs;
  r.j["wall_seconds"] = o.wall_seconds;
}

// Every case: the work-bound check of its measurements, whether it is fitted, and (in the JSON)
// its measurements, the baseline's values and errors, covariates and design correction.
void cases_section(Report& r) {
  const CalibrationSet& set = r.set;
  const CalibrationOutcome& o = r.o;
  std::ostream& md = r.md;
  md << "## Cases and the data check\n\n"
     << "Work bound: the impactor's energy m v^2 / 2 against the most work the measured force "
        "could do over the measured compression of the organ as modelled, F eps h. Compared: "
     << (set.compare == CalibrationSet::Compare::all ? "every case (`compare = \"all\"`)"
                                                     : "only consistent cases "
                                                       "(`compare = \"consistent\"`)")
     << ".\n\n| case | energy J | bound J | ratio | check | would reconcile it | fitted |\n"
     << "|---|---:|---:|---:|---|---|---|\n";
  for (const CalibrationCase& k : o.cases) {
    md << "| " << k.id << " | ";
    if (k.check) {
      md << f1(k.check->energy) << " | " << f1(k.check->work_bound) << " | " << g4(k.check->ratio)
         << " | " << (k.check->consistent ? "consistent" : "INCONSISTENT") << " | ";
      if (!k.check->consistent)
        md << "an arrest taking " << f1(k.check->energy_not_absorbed)
           << " J, or a height >= " << f1(1e3 * k.check->height_needed)
           << " mm, or a force >= " << f1(k.check->force_needed) << " N";
    } else {
      md << "- | - | - | not checked | ";
    }
    md << " | " << (k.dropped.empty() ? "yes" : "no: " + k.dropped) << " |\n";
  }

  r.j["compare"] = set.compare == CalibrationSet::Compare::all ? "all" : "consistent";
  if (!set.design.set.empty()) {
    ordered_json keys = ordered_json::object();
    for (const CaseOverride& d : set.design.set)
      keys[d.key] = d.value;
    r.j["design"] = {{"set", keys},
                     {"correction", calibrate::correction_name(set.design.correction)}};
  }
  ordered_json cases = ordered_json::array();
  for (const CalibrationCase& k : o.cases) {
    ordered_json c = {{"id", k.id}, {"fitted", k.dropped.empty()}, {"dropped", k.dropped}};
    ordered_json m = ordered_json::object(), s = ordered_json::object(), e = ordered_json::object(),
                 cov = ordered_json::object();
    for (size_t t = 0; t < o.targets.size(); ++t) {
      m[o.targets[t]] = k.measured[t];
      if (t < k.before_simulated.size() && std::isfinite(k.before_simulated[t])) {
        s[o.targets[t]] = k.before_simulated[t];
        e[o.targets[t]] = pct(k.before_error[t]);
      }
    }
    for (size_t v = 0; v < k.covariates.size(); ++v)
      if (std::isfinite(k.covariates[v])) cov[o.covariate_names[v]] = k.covariates[v];
    c["measured"] = m;
    c["before_simulated"] = s;
    c["before_error_pct"] = e;
    c["covariates"] = cov;
    if (!set.design.set.empty() && k.dropped.empty()) {
      ordered_json d = ordered_json::object();
      for (size_t t = 0; t < o.targets.size(); ++t)
        d[o.targets[t]] = {{"at_design_resolution", k.design_simulated[t]},
                           {"scale", k.correction[t].scale},
                           {"shift", k.correction[t].shift}};
      c["design_correction"] = d;
    }
    if (k.check)
      c["work_bound"] = {{"energy_J", k.check->energy},
                         {"bound_J", k.check->work_bound},
                         {"ratio", k.check->ratio},
                         {"consistent", k.check->consistent},
                         {"reason", k.check->reason},
                         {"arrest_would_take_J", k.check->energy_not_absorbed},
                         {"height_needed_m", k.check->height_needed},
                         {"force_needed_N", k.check->force_needed}};
    cases.push_back(c);
  }
  r.j["cases"] = cases;
}

// The near-replicates and the floor their scatter puts under any model.
void replicates_section(Report& r) {
  md_replicates(r.md, r.o);
  r.j["near_replicates"] = replicates_json(r.o);
}

// The baseline's residual per case, the design's resolution against the set's, and what the
// residual follows.
void residual_before_section(Report& r) {
  const CalibrationOutcome& o = r.o;
  std::ostream& md = r.md;
  md << "\n## Residuals before (baseline at its start values)\n\n";
  md_per_target_header(md, o, "measured | simulated | error % |", "---:|---:|---:|");
  for (const size_t u : o.used) {
    const CalibrationCase& k = o.cases[u];
    md << "| " << k.id << " |";
    for (size_t t = 0; t < o.targets.size(); ++t)
      md << " " << g4(k.measured[t]) << " | " << g4(k.before_simulated[t]) << " | "
         << f1(pct(k.before_error[t])) << " |";
    md << "\n";
  }
  md_design(md, r.set, o);
  md << "\n### What the residual follows (before)\n";
  md_ranking(md, o, o.ranking_before);

  r.j["before_summary"] = summaries_json(o, before_errors(o));
  r.j["ranking_before"] = ranking_json(o, o.ranking_before);
}

// Each model: its effects, fitted parameters, surrogate, comparison with its base and bias.
void models_section(Report& r) {
  const CalibrationOutcome& o = r.o;
  std::ostream& md = r.md;
  md << "\n## Models\n\n";
  ordered_json models = ordered_json::array();
  for (size_t k = 0; k < o.models.size(); ++k) {
    const CalibrationModel& m = o.models[k];
    if (!m.analysed)
      models.push_back({{"name", m.name}, {"analysed", false}, {"why", m.not_analysed}});
    else
      models.push_back(model_json(o, k));
    md << "### " << m.name << "\n\n";
    if (!m.analysed) {
      md << "Not analysed: " << m.not_analysed << ".\n\n";
      continue;
    }
    for (const EffectSpec* p : m.parts)
      if (!p->summary.empty() || !p->signature.empty())
        md << "- " << p->name << ": " << p->summary
           << (p->signature.empty() ? "" : " Predicted signature: " + p->signature) << "\n";
    for (size_t p = 0; p < m.parameters.size(); ++p) {
      const calibrate::Parameter& q = m.parameters[p];
      md << "- " << q.name << " = " << g4(m.fitted[p]) << " +- " << g4(m.standard_error[p]) << " "
         << q.unit << " (jackknife over the leave-one-out fits; bounds [" << g4(q.lower) << ", "
         << g4(q.upper) << "], start " << g4(q.start)
         << (std::isfinite(q.neutral) ? ", neutral " + g4(q.neutral) : std::string()) << ")\n";
    }
    for (size_t p = 0; p < m.parameters.size(); ++p)
      if (m.cv.all.u[p] < 1e-6 || m.cv.all.u[p] > 1 - 1e-6)
        md << "- " << m.parameters[p].name
           << " is at a bound: the data push it beyond, so the fit is limited by the bound and "
              "its standard error says nothing\n";
    if (!m.parameters.empty()) {
      const bool quadratic = m.surrogate == calibrate::SurrogateKind::quadratic;
      md << "- " << m.design.size() << " design points per case; "
         << calibrate::surrogate_name(m.surrogate) << " surrogate, held-out error ";
      if (std::isfinite(m.surrogate_error))
        md << f1(pct(m.surrogate_error)) << " % of the measured value at most";
      else
        md << (quadratic
                   ? "not checked (no design point to spare: the quadratic interpolates the runs)"
                   : "not checked (2 levels: no point between two others)");
      md << " (the " << (quadratic ? "piecewise-linear" : "quadratic") << " one: ";
      if (std::isfinite(m.other_surrogate_error))
        md << f1(pct(m.other_surrogate_error)) << " %)\n";
      else
        md << "not checked)\n";
    }
    if (k != 0)
      md << "- against " << o.models[o.base_of[k]].name << ": mean held-out score "
         << g4(m.improvement.mean_score_before) << " -> " << g4(m.improvement.mean_score_after)
         << ", sign-flip p = " << g4(m.improvement.p_value)
         << (m.improvement.significant ? " (significant)" : " (not significant)") << "\n";
    md << "- held-out bias:";
    for (size_t t = 0; t < m.bias.p_value.size(); ++t)
      md << " " << o.targets[t] << " " << f1(pct(m.bias.mean_error[t])) << " % (p "
         << g4(m.bias.p_value[t]) << ")";
    md << (m.bias.biased ? " -- biased" : " -- no bias") << "\n\n";
  }
  r.j["models"] = models;
}

// The error of every model before and after, against no model and the replicates' floor, and
// per case for the final model.
void errors_section(Report& r) {
  const CalibrationOutcome& o = r.o;
  std::ostream& md = r.md;
  md << "## Error before and after\n\n| model | target | cases | mean signed | mean absolute | "
        "RMS |\n|---|---|---:|---:|---:|---:|\n";
  md_summary_rows(md, o, "no model (the others' geometric mean), held out", o.no_model_errors);
  md_summary_rows(md, o, "before (baseline, start values)", before_errors(o));
  for (const CalibrationModel& m : o.models) {
    if (!m.analysed) continue;
    md_summary_rows(md, o, m.name + ", held out", m.cv.held_out);
    if (!m.verified_errors.empty())
      md_summary_rows(md, o, m.name + ", solver at the full fit", m.verified_errors);
    if (!m.held_out_solver_errors.empty())
      md_summary_rows(md, o, m.name + ", solver at each held-out fit", m.held_out_solver_errors);
  }
  if (!o.replicates.pairs.empty())
    for (size_t t = 0; t < o.targets.size(); ++t)
      md << "| floor: the near-replicates' scatter (any model of the inputs) | " << o.targets[t]
         << " | " << o.used.size() << " | - | >= " << f1(pct(o.replicates.mean_absolute[t]))
         << " % | - |\n";
  md << "\nThe first row is the reference without a model: each case predicted, held out, by the "
        "geometric mean of the other cases' measured values. A model above it has learnt "
        "nothing from the cases' set-ups that the measurements' average does not hold.\n";
  const int shown = o.chosen >= 0 ? o.chosen : o.partial;
  if (shown >= 0) {
    const CalibrationModel& m = o.models[shown];
    md << "\nPer case, " << m.name << " (held out: fitted without the case):\n\n";
    md_per_target_header(md, o, "before % | held out % | solver at fit % |", "---:|---:|---:|");
    for (size_t i = 0; i < o.used.size(); ++i) {
      md << "| " << o.cases[o.used[i]].id << " |";
      for (size_t t = 0; t < o.targets.size(); ++t)
        md << " " << f1(pct(o.cases[o.used[i]].before_error[t])) << " | "
           << f1(pct(m.cv.held_out[i][t])) << " | "
           << (m.verified_errors.empty() ? "-" : f1(pct(m.verified_errors[i][t]))) << " |";
      md << "\n";
    }
  }
  r.j["no_model_summary"] = summaries_json(o, o.no_model_errors);
}

// The curves' ratings before and after (app/studies/calibrate_curve_report.hpp).
void curves_section(Report& r) {
  md_curves(r.md, r.set, r.o);
  if (const ordered_json curves = curves_json(r.set, r.o); !curves.is_null())
    r.j["curves"] = curves;
}

// What the final model's held-out residual follows, how the targets scale, and the figures.
void residual_after_section(Report& r) {
  const CalibrationOutcome& o = r.o;
  std::ostream& md = r.md;
  md << "\n### What the held-out residual of " << o.after_model << " follows\n";
  md_ranking(md, o, o.ranking_after);
  md_scaling(md, o);
  md << "\nresiduals.csv holds every residual with the case's covariates; the figures plot them "
        "(before: the baseline at its start values; held out: "
     << o.after_model << ").\n\n";
  for (const std::string& t : o.targets)
    md << "![" << t << " residual against the covariates](residual_" << t << ".png)\n";

  r.j["ranking_after"] = {{"model", o.after_model}, {"ranking", ranking_json(o, o.ranking_after)}};
  r.j["scaling"] = {
      {"covariates", o.scaling_covariates},
      {"measured", power_law_json(o, o.scaling_measured)},
      {"before", power_law_json(o, o.scaling_before)},
      {"after", {{"model", o.after_model}, {"laws", power_law_json(o, o.scaling_after)}}}};
}

} // namespace

std::string write_calibration_results(const fs::path& dir, const CalibrationSet& set,
                                      const CalibrationOutcome& o) {
  ordered_json j = ordered_json::object();
  for (const char* key : kJsonKeys)
    j[key] = ordered_json(ordered_json::value_t::discarded);
  std::ostringstream md;
  Report r{md, j, set, o};
  verdict_section(r);
  runs_section(r);
  cases_section(r);
  if (!o.models.empty()) {
    replicates_section(r);
    residual_before_section(r);
    models_section(r);
    errors_section(r);
    curves_section(r);
    residual_after_section(r);
  }
  j["provenance"] = {{"version", version_string}, {"git", git_hash}};
  for (const char* key : kJsonKeys)
    if (j[key].is_discarded()) j.erase(key);
  write_json_file((dir / "calibration.json").string(), j);
  write_json_file((dir / "report.json").string(),
                  {{"calibration", "calibration.json"}, {"provenance", j["provenance"]}});
  std::ofstream(dir / "calibration.md") << md.str();
  write_csv(dir / "residuals.csv", o);
  const std::string plots = o.models.empty() ? "" : write_residual_plots(dir, o);

  std::ostringstream summary;
  summary << o.verdict << '\n';
  if (!plots.empty()) summary << plots << '\n';
  if (!o.models.empty()) {
    const auto line = [&](const std::string& label, const std::vector<std::vector<double>>& e) {
      for (size_t t = 0; t < o.targets.size(); ++t) {
        const calibrate::ErrorSummary s = calibrate::summarize_errors(target_column(e, t));
        summary << "  " << label << ", " << o.targets[t] << ": mean signed "
                << f1(pct(s.mean_signed)) << " %, mean absolute " << f1(pct(s.mean_absolute))
                << " %, RMS " << f1(pct(s.rms)) << " %\n";
      }
    };
    line("before", before_errors(o));
    const int shown = o.chosen >= 0 ? o.chosen : o.partial;
    if (shown >= 0) line(o.models[shown].name + ", held out", o.models[shown].cv.held_out);
  }
  return summary.str();
}

} // namespace blunt
