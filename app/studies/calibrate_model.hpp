// One model of a calibration: the baseline plus zero, one or two candidate effects, with its
// free parameters, its designed runs (a full-factorial grid in the parameters' unit coordinates,
// app/studies/calibrate_runs.hpp), a surrogate per case and target fitted to them (quadratic or
// piecewise-linear, calibrate/surrogate.hpp), and its leave-one-out fit
// (calibrate/cross_validation.hpp).
#pragma once

#include "app/studies/calibrate_runs.hpp"
#include "app/studies/calibration_set.hpp"
#include "calibrate/cross_validation.hpp"
#include "calibrate/effect_selection.hpp"
#include "calibrate/fidelity_correction.hpp"
#include "calibrate/surrogate.hpp"

#include <string>
#include <vector>

namespace blunt {

struct CalibrationModel {
  std::string name;                     // "baseline", "baseline + fast_viscoelasticity"
  std::vector<const EffectSpec*> parts; // the baseline first, then the effects
  std::vector<calibrate::Parameter> parameters;
  std::vector<std::vector<double>> design; // unit coordinates of the designed runs
  std::vector<std::vector<size_t>> runs;   // [design point][case slot] run index

  // Results (analyse_model):
  bool analysed = false;
  std::string not_analysed; // why not: the first designed run of a fitted case that failed
  calibrate::CrossValidation cv;
  std::vector<double> fitted, standard_error;     // in the parameters' units
  std::vector<std::vector<double>> fitted_errors; // [case][target] at the full fit (surrogate)
  // The surrogate used, and the largest held-out design-point error / |measured| over all cases
  // and targets, of it and of the other kind; NaN when that kind could check no point (3 levels
  // of one parameter for the quadratic, 2 levels for the piecewise-linear).
  calibrate::SurrogateKind surrogate = calibrate::SurrogateKind::quadratic;
  double surrogate_error = 0, other_surrogate_error = 0;
  calibrate::ImprovementTest improvement; // against the model it extends
  calibrate::BiasTest bias;
  std::vector<size_t> verify_runs;                    // [case slot] solver runs at `fitted`
  std::vector<std::vector<double>> verified_errors;   // [case][target] from those runs
  std::vector<std::vector<RunCurve>> verified_curves; // [case] the curves rated on those runs
  // With curve comparisons in the set: per case slot, the solver run at the parameters fitted
  // without that case (cv.u_without), its curves and target errors: a case's curve rated on a
  // run whose fit never saw it.
  std::vector<size_t> held_out_runs;
  std::vector<std::vector<RunCurve>> held_out_curves;
  std::vector<std::vector<double>> held_out_solver_errors;
};

// The baseline alone or with `effects`; parameters in the order of the parts.
CalibrationModel make_model(const CalibrationSet& set,
                            const std::vector<const EffectSpec*>& effects, int levels);

std::vector<double> parameter_values(const CalibrationModel& m, const std::vector<double>& u);
std::vector<CaseOverride> model_overrides(const CalibrationModel& m,
                                          const std::vector<double>& values);

// Registers the model's designed runs for the rows `rows` (one slot each), each with the
// `resolution` keys (the set's [design]) ahead of the model's own.
void register_design(CalibrationModel& m, CalibrationRuns& runs, const std::vector<size_t>& rows,
                     const std::vector<CaseOverride>& resolution);

// Fits surrogates of the kind `choice` and the leave-one-out fit on the case slots `used`, against
// `measured` ([used case][target]), to the designed runs' values brought to the set's resolution
// by `correction` ([used case][target]; the identity when the runs are at that resolution).
void analyse_model(CalibrationModel& m, const CalibrationRuns& runs,
                   const std::vector<size_t>& used,
                   const std::vector<std::vector<double>>& measured,
                   const std::vector<std::vector<calibrate::FidelityCorrection>>& correction,
                   calibrate::SurrogateKind choice);

} // namespace blunt
