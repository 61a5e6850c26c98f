#include "app/studies/calibrate_residuals.hpp"

#include <algorithm>
#include <cmath>

namespace blunt {
namespace {

// Column t of a [case][target] table.
std::vector<double> column_of(const std::vector<std::vector<double>>& table, size_t t) {
  std::vector<double> column;
  for (const auto& row : table)
    column.push_back(row[t]);
  return column;
}

} // namespace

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

} // namespace blunt
