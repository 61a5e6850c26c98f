// A calibration set (`blunt calibrate SET.toml`): a validation set (its data, case template and
// comparisons), the targets fitted, the covariates the residuals are ranked against, the data
// check's choice, the baseline's free parameters and the candidate effects, each a named group of
// case-key overrides with parameters. Sample: cases/validation/sparks2007_liver_calibration.toml;
// every key is described in docs/calibration.md.
#pragma once

#include "app/case/case_overrides.hpp"
#include "app/studies/calibration_targets.hpp"
#include "app/studies/validation_set.hpp"
#include "calibrate/fidelity_correction.hpp"
#include "calibrate/parameter_space.hpp"
#include "calibrate/surrogate.hpp"
#include "model/core/error.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blunt {

// The baseline's free parameters, or a candidate effect: `set` overrides case keys, their values
// TOML text in which {{parameter}} becomes the parameter's value with its unit ("2.5 kPa").
struct EffectSpec {
  std::string name, summary, signature; // signature: the residual pattern it predicts
  std::vector<calibrate::Parameter> parameters;
  std::vector<CaseOverride> set;
  InputLocation where;
};

// A column of the data table in SI: value = number * factor.
struct DataColumn {
  std::string column;
  double factor = 1;
};

struct CalibrationCovariates {
  std::optional<double> impactor_mass; // kg
  std::optional<DataColumn> speed, organ_mass, peak_strain, peak_force;
  std::string height_part; // the organ whose initial height (as modelled) the runs report
};

// The designed runs at another resolution than the reported ones (`[design]`): the case keys
// that make them coarser, and how their surrogates are brought to the set's own resolution
// (calibrate/fidelity_correction.hpp). Empty `set`: one resolution, every run alike.
struct DesignResolution {
  std::vector<CaseOverride> set;
  calibrate::CorrectionKind correction = calibrate::CorrectionKind::ratio;
  InputLocation where;
};

struct CalibrationSet {
  std::string file, title;
  ValidationSet validation;
  std::vector<CalibrationTarget> targets; // scalar comparisons and curve features
  // How the set is compared, given the physics check of the data (app/calibrate_checks.hpp):
  // every case, or only those consistent with the set-up as modelled.
  enum class Compare { all, consistent } compare = Compare::all;
  CalibrationCovariates covariates;
  int levels = 0; // design points per parameter; 0: 5 for one parameter, 3 for more
  // The surrogate over the designed runs (calibrate/surrogate.hpp).
  calibrate::SurrogateKind surrogate = calibrate::SurrogateKind::quadratic;
  double alpha = 0.05;
  // Cases whose template parameters all agree within this relative difference are reported as
  // near-replicates, with the error floor their scatter sets (calibrate/near_replicates.hpp).
  double replicate_tolerance = 0.05;
  int max_effects = 1; // 2: a second effect is tried when the first leaves a residual
  int threads = 1;     // per run
  DesignResolution design;
  EffectSpec baseline;
  std::vector<EffectSpec> effects;
};

// Reads the set, its validation set and table (or `data_file` instead of the table, which must
// have the same columns), and checks every name, unit, bound and cell the calibration uses.
// Throws InputError naming the file, line or row, and the key or column.
CalibrationSet read_calibration_set(const std::string& path, const std::string& data_file = "");

// "quadratic" or "piecewise_linear"; nullopt for any other name.
std::optional<calibrate::SurrogateKind> surrogate_kind(const std::string& name);

// Keeps only the named effects (all when `names` is empty); an unknown name is an InputError.
void select_effects(CalibrationSet& set, const std::vector<std::string>& names);

// The overrides of `effect` at parameter values `values` (one per parameter, in its unit).
std::vector<CaseOverride> effect_overrides(const EffectSpec& effect,
                                           const std::vector<double>& values);

// The SI value of a data column in a row.
double column_value(const CalibrationSet& set, size_t row, const DataColumn& c);

} // namespace blunt
