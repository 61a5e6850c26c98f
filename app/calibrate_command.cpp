// `blunt calibrate`: read and check everything, register every designed run (each case parsed
// before anything runs), run what the cache lacks, then check the data, rank the covariates,
// cross-validate each model, select, verify with solver runs at the fitted values, and write.
#include "app/calibrate_command.hpp"

#include "app/calibrate_outcome.hpp"
#include "app/calibrate_report.hpp"
#include "app/calibration_set.hpp"
#include "app/case_overrides.hpp"
#include "app/cli.hpp"
#include "app/command_errors.hpp"
#include "app/output_dir.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

namespace blunt {

namespace fs = std::filesystem;

namespace {

std::vector<double> start_values(const EffectSpec& e) {
  std::vector<double> v;
  for (const calibrate::Parameter& p : e.parameters)
    v.push_back(p.start);
  return v;
}

std::vector<size_t> selected_rows(const CalibrationSet& set) {
  const ValidationSet& v = set.validation;
  std::vector<size_t> rows;
  for (size_t r = 0; r < v.data.rows.size(); ++r) {
    const std::string& id = v.data.rows[r][v.data.column(v.id_column)];
    if (v.cases.empty() || std::find(v.cases.begin(), v.cases.end(), id) != v.cases.end())
      rows.push_back(r);
  }
  return rows;
}

// The covariates the set can give: names and units, then per case the values.
void describe_covariates(const CalibrationSet& set, CalibrationOutcome& o) {
  const CalibrationCovariates& c = set.covariates;
  const bool height = !c.height_part.empty();
  const auto add = [&](bool available, const char* name, const char* unit) {
    if (!available) return;
    o.covariate_names.push_back(name);
    o.covariate_units.push_back(unit);
  };
  add(c.speed.has_value(), "impact_speed", "m/s");
  add(c.speed && c.impactor_mass, "impactor_energy", "J");
  add(c.speed && c.impactor_mass, "impactor_momentum", "kg m/s");
  add(c.organ_mass.has_value(), "organ_mass", "kg");
  add(c.speed && height, "strain_rate", "1/s");
  add(c.peak_strain.has_value(), "peak_strain", "1");
}

void fill_covariates(const CalibrationSet& set, CalibrationCase& k, std::optional<double> h) {
  const CalibrationCovariates& c = set.covariates;
  const std::optional<double> v =
      c.speed ? std::optional<double>(std::abs(column_value(set, k.row, *c.speed))) : std::nullopt;
  if (v) k.covariates.push_back(*v);
  if (v && c.impactor_mass) {
    k.covariates.push_back(0.5 * *c.impactor_mass * *v * *v);
    k.covariates.push_back(*c.impactor_mass * *v);
  }
  if (c.organ_mass) k.covariates.push_back(column_value(set, k.row, *c.organ_mass));
  if (v && !c.height_part.empty()) k.covariates.push_back(h && *h > 0 ? *v / *h : NAN);
  if (c.peak_strain) k.covariates.push_back(column_value(set, k.row, *c.peak_strain));
  if (v && c.impactor_mass && c.peak_force && c.peak_strain && h)
    k.check =
        calibrate::check_work_bound({*c.impactor_mass, *v, column_value(set, k.row, *c.peak_force),
                                     column_value(set, k.row, *c.peak_strain), *h});
}

// Column t of a [case][target] table.
std::vector<double> column_of(const std::vector<std::vector<double>>& table, size_t t) {
  std::vector<double> column;
  for (const auto& row : table)
    column.push_back(row[t]);
  return column;
}

std::vector<std::vector<calibrate::CovariateEffect>>
rank_residuals(const CalibrationOutcome& o, const std::vector<std::vector<double>>& errors) {
  std::vector<calibrate::Covariate> covariates;
  for (size_t k = 0; k < o.covariate_names.size(); ++k) {
    calibrate::Covariate c{o.covariate_names[k], o.covariate_units[k], {}};
    for (const size_t u : o.used)
      c.values.push_back(o.cases[u].covariates[k]);
    if (std::all_of(c.values.begin(), c.values.end(), [](double x) { return std::isfinite(x); }))
      covariates.push_back(c);
  }
  std::vector<std::vector<calibrate::CovariateEffect>> ranking;
  for (size_t t = 0; t < o.targets.size(); ++t) {
    ranking.push_back(calibrate::rank_covariates(column_of(errors, t), covariates));
  }
  return ranking;
}

// Drops the cases where a run of the baseline failed: its start runs (at both resolutions) or a
// designed run of the baseline model, whose parameters every model shares.
void mark_failed_cases(const CalibrationRuns& runs, const CalibrationModel& baseline,
                       const std::vector<size_t>& before, const std::vector<size_t>& design_before,
                       CalibrationOutcome& o) {
  for (CalibrationCase& k : o.cases) {
    if (!k.dropped.empty()) continue;
    std::vector<size_t> all{before[k.slot], design_before[k.slot]};
    for (const auto& point : baseline.runs)
      all.push_back(point[k.slot]);
    for (const size_t r : all)
      if (!runs[r].ok) {
        k.dropped = "a run failed (" + runs[r].note + "): the loop goes on without this case";
        break;
      }
  }
}

// A candidate with a designed run that failed for a fitted case (a parameter value the solver
// refuses for that case, a surface Gmsh cannot mesh at that value) is set aside with the reason,
// and the other models keep every case: one candidate's failure does not cost the others a case.
// Returns whether `m` can be analysed.
bool check_designed_runs(const CalibrationRuns& runs, const CalibrationOutcome& o,
                         CalibrationModel& m) {
  for (const auto& point : m.runs)
    for (const size_t u : o.used)
      if (!runs[point[u]].ok) {
        m.not_analysed =
            "a designed run of " + o.cases[u].id + " failed (" + runs[point[u]].note + ")";
        return false;
      }
  return true;
}

// A sentence naming the candidates set aside by check_designed_runs.
std::string set_aside(const CalibrationOutcome& o) {
  std::string names;
  for (const CalibrationModel& m : o.models)
    if (!m.not_analysed.empty())
      names += (names.empty() ? "" : "; ") + m.name + ": " + m.not_analysed;
  return names.empty() ? "" : " Not analysed, a designed run having failed: " + names + ".";
}

// Near-replicates among the used cases, by the validation set's template parameters (the inputs
// every case is built from), with the baseline's own spread over each pair.
void find_replicates(const CalibrationSet& set, CalibrationOutcome& o,
                     const std::vector<std::vector<double>>& measured) {
  std::vector<std::vector<double>> inputs;
  for (const size_t u : o.used) {
    std::vector<double>& in = inputs.emplace_back();
    for (const TemplateParameter& p : set.validation.parameters)
      if (!p.text) in.push_back(column_value(set, o.cases[u].row, {p.column, p.scale}));
  }
  o.replicate_tolerance = set.replicate_tolerance;
  o.replicates = calibrate::near_replicate_floor(inputs, measured, set.replicate_tolerance);
  for (const calibrate::NearReplicatePair& pair : o.replicates.pairs) {
    std::vector<double>& spread = o.replicate_model_spread.emplace_back();
    for (size_t t = 0; t < o.targets.size(); ++t)
      spread.push_back(
          calibrate::relative_difference(o.cases[o.used[pair.first]].before_simulated[t],
                                         o.cases[o.used[pair.second]].before_simulated[t]));
  }
}

// The power law of `values` [used case][target] on the scaling covariates, per target.
std::vector<calibrate::PowerLaw> scaling_of(const CalibrationOutcome& o,
                                            const std::vector<std::vector<double>>& values) {
  std::vector<size_t> columns;
  for (const std::string& name : o.scaling_covariates)
    for (size_t k = 0; k < o.covariate_names.size(); ++k)
      if (o.covariate_names[k] == name) columns.push_back(k);
  std::vector<std::vector<double>> x;
  for (const size_t u : o.used) {
    std::vector<double>& row = x.emplace_back();
    for (const size_t k : columns)
      row.push_back(o.cases[u].covariates[k]);
  }
  std::vector<calibrate::PowerLaw> laws;
  for (size_t t = 0; t < o.targets.size(); ++t) {
    laws.push_back(calibrate::fit_power_law(column_of(values, t), x));
  }
  return laws;
}

// Values [used case][target] a model predicts, from its relative errors.
std::vector<std::vector<double>> predicted_by(const CalibrationOutcome& o,
                                              const std::vector<std::vector<double>>& errors) {
  std::vector<std::vector<double>> v;
  for (size_t i = 0; i < o.used.size(); ++i) {
    std::vector<double>& row = v.emplace_back();
    for (size_t t = 0; t < o.targets.size(); ++t)
      row.push_back(o.cases[o.used[i]].measured[t] * (1 + errors[i][t]));
  }
  return v;
}

std::vector<std::vector<double>> measured_of(const CalibrationOutcome& o) {
  std::vector<std::vector<double>> m;
  for (const size_t u : o.used)
    m.push_back(o.cases[u].measured);
  return m;
}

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

// Compares each candidate with its base, and decides (calibrate/effect_selection.hpp).
void select(CalibrationOutcome& o, const std::vector<size_t>& candidates, size_t base) {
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

// A sentence for the verdict on each target where the final model's held-out mean absolute
// error is no better than that of no model at all (calibrate::held_out_mean_errors).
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

// The selection's winner, checked at once (check_adopted), so that a second effect is tried on
// top of a candidate demoted there as on one whose residual stays biased.
void check_chosen(CalibrationOutcome& o) {
  if (o.chosen < 0) return;
  o.ranking_after = rank_residuals(o, o.models[static_cast<size_t>(o.chosen)].cv.held_out);
  check_adopted(o);
}

// The designed runs of a model, each case parsed now; a bad override names the effect too.
void register_checked(CalibrationModel& m, CalibrationRuns& runs, const std::vector<size_t>& rows,
                      const DesignResolution& design) {
  try {
    register_design(m, runs, rows, design.set);
  } catch (const InputError& e) {
    const EffectSpec& part = *m.parts.back();
    throw InputError(part.where,
                     part.name + ": a case with its overrides is invalid:\n  " + e.what(),
                     "give the parameter a unit of the key's quantity, within its range");
  }
}

// The baseline at its start values with the [design] keys: the designed runs' resolution. A bad
// design key is named as the design's.
size_t register_design_baseline(const CalibrationSet& set, CalibrationRuns& runs, size_t row,
                                const std::vector<CaseOverride>& baseline) {
  std::vector<CaseOverride> o = set.design.set;
  o.insert(o.end(), baseline.begin(), baseline.end());
  try {
    return runs.add(row, o);
  } catch (const InputError& e) {
    throw InputError(
        set.design.where.file.empty() ? InputLocation{"--design-set", 0, ""} : set.design.where,
        std::string("[design]: a case with the design's keys is invalid:\n  ") + e.what(),
        "give each design key a case-file key and a value of its quantity");
  }
}

// Per used case and target, the correction from the designed runs' resolution to the set's, at
// the baseline's start values (calibrate/fidelity_correction.hpp).
std::vector<std::vector<calibrate::FidelityCorrection>>
corrections_of(const CalibrationOutcome& o) {
  std::vector<std::vector<calibrate::FidelityCorrection>> c;
  for (const size_t u : o.used)
    c.push_back(o.cases[u].correction);
  return c;
}

bool has_curves(const ValidationSet& v) {
  return std::any_of(v.comparisons.begin(), v.comparisons.end(),
                     [](const Comparison& c) { return c.kind == Comparison::Kind::curve; });
}

// A solver run's relative error per target against the case's measurements (NaN where the run
// gave no value).
std::vector<double> solver_errors(const CalibrationRun& r, const CalibrationCase& k) {
  std::vector<double> e;
  for (size_t t = 0; t < k.measured.size(); ++t)
    e.push_back(r.targets[t] ? (*r.targets[t] - k.measured[t]) / k.measured[t] : NAN);
  return e;
}

int job_count(const CalibrateOptions& o) {
  return o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

} // namespace

int calibrate_command(const CalibrateOptions& options, std::ostream& out, std::ostream& err) {
  return with_exit_codes(err, [&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    CalibrationSet set = read_calibration_set(options.set_path, options.data_file);
    select_effects(set, options.effects);
    if (options.levels > 0) set.levels = options.levels;
    if (options.max_effects > 0) set.max_effects = options.max_effects;
    if (!options.surrogate.empty()) set.surrogate = *surrogate_kind(options.surrogate);
    // --set: on every run, as fixed keys of the baseline ahead of its own.
    std::vector<CaseOverride> fixed;
    for (const std::string& o : options.overrides)
      fixed.push_back(parse_override(o));
    set.baseline.set.insert(set.baseline.set.begin(), fixed.begin(), fixed.end());
    // --design-set: on the designed runs only, after the set's [design] keys.
    for (const std::string& o : options.design_overrides)
      set.design.set.push_back(parse_override(o));
    const fs::path out_dir = options.output_dir.empty()
                                 ? fs::path("out") / fs::path(options.set_path).stem()
                                 : fs::path(options.output_dir);
    OutputDirectory dir(out_dir);
    dir.check_replaceable();
    const fs::path cache = options.cache_dir.empty() ? fs::path(out_dir.string() + ".runs")
                                                     : fs::path(options.cache_dir);
    const std::string exe = options.executable.empty() ? "/proc/self/exe" : options.executable;
    const int jobs = job_count(options);

    CalibrationOutcome o;
    o.command = options.command_line;
    o.alpha = set.alpha;
    for (const CalibrationTarget& t : set.targets)
      o.targets.push_back(t.name);
    describe_covariates(set, o);
    const std::vector<size_t> rows = selected_rows(set);
    CalibrationRuns runs(set, cache);
    // The baseline at its start values, at the set's resolution ("before") and at the designed
    // runs' (the same run when the set has no [design]).
    std::vector<size_t> before, design_before;
    for (size_t s = 0; s < rows.size(); ++s) {
      CalibrationCase k;
      k.row = rows[s];
      k.slot = s;
      k.id = set.validation.data.rows[k.row][set.validation.data.column(set.validation.id_column)];
      for (const CalibrationTarget& t : set.targets) // checked when the set was read
        k.measured.push_back(measured_value(set.validation, t, k.row).value_or(NAN));
      o.cases.push_back(k);
      const std::vector<CaseOverride> start =
          effect_overrides(set.baseline, start_values(set.baseline));
      before.push_back(runs.add(k.row, start));
      design_before.push_back(register_design_baseline(set, runs, k.row, start));
    }
    o.models.push_back(make_model(set, {}, set.levels));
    o.base_of.push_back(0);
    for (const EffectSpec& e : set.effects) {
      o.models.push_back(make_model(set, {&e}, set.levels));
      o.base_of.push_back(0);
    }
    for (CalibrationModel& m : o.models)
      register_checked(m, runs, rows, set.design);

    // Everything is parsed: from here on, files are written.
    fs::create_directories(cache);
    out << set.title << ": " << rows.size() << " cases, " << o.models.size() - 1
        << " candidate effects, " << runs.size() << " solver runs (cache " << cache.string()
        << "), " << jobs << " at a time\n";
    o.tallies.push_back(runs.run(exe, jobs, out));
    out << "runs: " << o.tallies.back().cached << " from the cache, " << o.tallies.back().ran
        << " run, " << o.tallies.back().failed << " failed\n";

    mark_failed_cases(runs, o.models[0], before, design_before, o);
    for (CalibrationCase& k : o.cases) {
      const CalibrationRun& r = runs[before[k.slot]];
      const CalibrationRun& coarse = runs[design_before[k.slot]];
      fill_covariates(set, k, r.height);
      k.before_curves = r.curves;
      for (size_t t = 0; t < o.targets.size(); ++t) {
        const double sim = r.targets[t].value_or(NAN);
        k.before_simulated.push_back(sim);
        k.before_error.push_back((sim - k.measured[t]) / k.measured[t]);
        k.design_simulated.push_back(coarse.targets[t].value_or(NAN));
        k.correction.push_back(set.design.set.empty()
                                   ? calibrate::FidelityCorrection{}
                                   : calibrate::fidelity_correction(set.design.correction, sim,
                                                                    k.design_simulated.back()));
      }
      if (k.dropped.empty() && set.compare == CalibrationSet::Compare::consistent && k.check &&
          !k.check->consistent)
        k.dropped = "inconsistent with the set-up as modelled (" + k.check->reason +
                    "); the set compares consistent cases only";
      if (k.dropped.empty()) o.used.push_back(k.slot);
    }
    if (o.used.size() < 3) {
      o.verdict = "Too few cases to calibrate: " + std::to_string(o.used.size()) + " of " +
                  std::to_string(o.cases.size()) + " remain (see the dropped cases).";
      o.models.resize(0);
    } else {
      const std::vector<std::vector<double>> measured = measured_of(o);
      o.no_model_errors = calibrate::held_out_mean_errors(measured);
      find_replicates(set, o, measured);
      std::vector<std::vector<double>> before_errors;
      for (const size_t u : o.used)
        before_errors.push_back(o.cases[u].before_error);
      o.ranking_before = rank_residuals(o, before_errors);
      for (const char* name : {"impactor_energy", "organ_mass"})
        if (std::find(o.covariate_names.begin(), o.covariate_names.end(), name) !=
            o.covariate_names.end())
          o.scaling_covariates.emplace_back(name);
      o.scaling_measured = scaling_of(o, measured);
      o.scaling_before = scaling_of(o, predicted_by(o, before_errors));
      const std::vector<std::vector<calibrate::FidelityCorrection>> correction = corrections_of(o);
      std::vector<size_t> candidates;
      for (size_t k = 0; k < o.models.size(); ++k) {
        if (k > 0 && !check_designed_runs(runs, o, o.models[k])) continue;
        analyse_model(o.models[k], runs, o.used, measured, correction, set.surrogate);
        if (k > 0) candidates.push_back(k);
      }
      o.models[0].bias = calibrate::test_bias(o.models[0].cv.held_out, {set.alpha});
      select(o, candidates, 0);
      check_chosen(o);

      // A second effect on top of a partial one.
      if (o.partial >= 0 && set.max_effects >= 2) {
        const size_t first = static_cast<size_t>(o.partial);
        const EffectSpec* e1 = o.models[first].parts.back();
        std::vector<size_t> pairs;
        for (const EffectSpec& e : set.effects) {
          if (&e == e1) continue;
          o.models.push_back(make_model(set, {e1, &e}, set.levels));
          o.base_of.push_back(first);
          register_checked(o.models.back(), runs, rows, set.design);
          pairs.push_back(o.models.size() - 1);
        }
        o.tallies.push_back(runs.run(exe, jobs, out));
        std::vector<size_t> analysed;
        for (const size_t k : pairs) {
          if (!check_designed_runs(runs, o, o.models[k])) continue;
          analyse_model(o.models[k], runs, o.used, measured, correction, set.surrogate);
          analysed.push_back(k);
        }
        if (!analysed.empty()) {
          const std::string first_verdict = o.verdict;
          o.partial = -1;
          select(o, analysed, first);
          check_chosen(o);
          if (o.chosen < 0 && o.partial < 0) o.partial = static_cast<int>(first);
          o.verdict = first_verdict + " " + o.verdict;
        }
      }

      // Solver runs at the fitted values of the adopted (or best partial) model, at the set's
      // resolution: with a [design], the check of the corrected coarse surrogates too.
      const int verify = o.chosen >= 0 ? o.chosen : o.partial;
      std::vector<size_t> to_verify;
      if (verify >= 0) to_verify.push_back(static_cast<size_t>(verify));
      if (!o.models[0].parameters.empty()) to_verify.push_back(0);
      for (const size_t k : to_verify) {
        CalibrationModel& m = o.models[k];
        const std::vector<CaseOverride> ov = model_overrides(m, m.fitted);
        for (const size_t u : o.used)
          m.verify_runs.push_back(runs.add(o.cases[u].row, ov));
      }
      // With curves, the final model also at each case's held-out fit: its curve rated on a run
      // whose parameters never saw it.
      const bool curves = has_curves(set.validation);
      if (curves && verify >= 0) {
        CalibrationModel& m = o.models[static_cast<size_t>(verify)];
        for (size_t i = 0; i < o.used.size(); ++i)
          m.held_out_runs.push_back(runs.add(
              o.cases[o.used[i]].row, model_overrides(m, parameter_values(m, m.cv.u_without[i]))));
      }
      if (!to_verify.empty()) o.tallies.push_back(runs.run(exe, jobs, out));
      for (const size_t k : to_verify) {
        CalibrationModel& m = o.models[k];
        for (size_t i = 0; i < o.used.size(); ++i) {
          m.verified_errors.push_back(solver_errors(runs[m.verify_runs[i]], o.cases[o.used[i]]));
          m.verified_curves.push_back(runs[m.verify_runs[i]].curves);
        }
        for (size_t i = 0; i < m.held_out_runs.size(); ++i) {
          const CalibrationRun& r = runs[m.held_out_runs[i]];
          m.held_out_solver_errors.push_back(solver_errors(r, o.cases[o.used[i]]));
          m.held_out_curves.push_back(r.curves);
        }
      }
      const size_t after = verify >= 0 ? static_cast<size_t>(verify) : 0;
      o.after_model = o.models[after].name;
      o.ranking_after = rank_residuals(o, o.models[after].cv.held_out);
      o.scaling_after = scaling_of(o, predicted_by(o, o.models[after].cv.held_out));
      o.verdict += against_no_model(o, o.models[after]);
      o.verdict += set_aside(o);
      o.verdict += scaling_mismatch(o);
    }
    o.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const fs::path stage = dir.begin();
    const std::string summary = write_calibration_results(stage, set, o);
    dir.commit();
    out << summary << "results: " << dir.final_dir().string()
        << "/ (calibration.md, calibration.json, residuals.csv)\n";
    return o.models.empty() ? exit_code::unstable : exit_code::ok;
  });
}

} // namespace blunt
