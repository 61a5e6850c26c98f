// What a calibration found, as the report writers (app/studies/calibrate_report.cpp) take it.
#pragma once

#include "app/studies/calibrate_model.hpp"
#include "app/studies/calibrate_runs.hpp"
#include "calibrate/covariate_ranking.hpp"
#include "calibrate/fidelity_correction.hpp"
#include "calibrate/near_replicates.hpp"
#include "calibrate/power_law.hpp"
#include "calibrate/work_bound.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blunt {

struct CalibrationCase {
  std::string id;
  size_t row = 0, slot = 0; // data-table row; index in the cases registered with the models
  std::string dropped;      // why the case is not fitted; empty when it is
  std::vector<double> measured, before_simulated, before_error; // per target
  std::vector<double> covariates;                               // per covariate, SI
  // With a [design]: the baseline at the designed runs' resolution, and the correction from it
  // to before_simulated (calibrate/fidelity_correction.hpp); per target.
  std::vector<double> design_simulated;
  std::vector<calibrate::FidelityCorrection> correction;
  std::optional<calibrate::WorkBoundCheck> check;
  std::vector<RunCurve> before_curves; // the set's curve comparisons rated on the baseline run
};

struct CalibrationOutcome {
  std::string command;
  std::vector<std::string> targets;
  std::vector<std::string> covariate_names, covariate_units;
  std::vector<CalibrationCase> cases; // every case of the set
  std::vector<size_t> used;           // indices into cases, fitted
  // [used case][target]: the reference without a model (calibrate::held_out_mean_errors)
  std::vector<std::vector<double>> no_model_errors;
  // Near-replicates among the used cases (pair indices into `used`) and the floor their scatter
  // puts under any model of the declared inputs; per pair and target, the baseline's own
  // relative difference between the two (how far the model itself tells them apart).
  calibrate::ReplicateFloor replicates;
  std::vector<std::vector<double>> replicate_model_spread;
  double replicate_tolerance = 0.05;
  // How each target scales with the impact energy and the organ mass (those of them the set
  // gives): power laws [target] of the measured values, of the baseline before and of the
  // final model held out (calibrate/power_law.hpp).
  std::vector<std::string> scaling_covariates;
  std::vector<calibrate::PowerLaw> scaling_measured, scaling_before, scaling_after;
  std::vector<CalibrationModel> models; // [0] the baseline, then baseline + each candidate
  std::vector<size_t> candidates_tried; // model indices compared with their base
  std::vector<size_t> base_of;          // per model: the model it extends (itself for [0])
  int chosen = -1;                      // model adopted; -1: none beyond the baseline
  int partial = -1;                     // best model that improves but leaves a residual
  bool unexplained = false;             // a residual remains that no candidate explains
  std::string verdict;                  // one paragraph
  std::vector<std::vector<calibrate::CovariateEffect>> ranking_before, ranking_after;
  std::string after_model;       // the model whose held-out residual ranking_after ranks
  std::vector<RunTally> tallies; // per run phase
  double wall_seconds = 0;
  double alpha = 0.05;
};

} // namespace blunt
