// The residual analysis of a calibration, case by case: the covariates the set gives, which of
// them the residuals follow, the near-replicates among the cases and how each target scales with
// the impact energy and the organ mass (the mathematics is in calibrate/).
#pragma once

#include "app/studies/calibrate_outcome.hpp"
#include "app/studies/calibration_set.hpp"

#include <optional>
#include <vector>

namespace blunt {

// The covariates the set can give: their names and units in `o`.
void describe_covariates(const CalibrationSet& set, CalibrationOutcome& o);

// Case k's covariate values (SI), in describe_covariates' order, and the work-bound check of its
// measurements where the set gives what it needs; h: the height of the set's height part.
void fill_covariates(const CalibrationSet& set, CalibrationCase& k, std::optional<double> h);

// Per target, the covariates that `errors` [used case][target] follow, strongest first.
std::vector<std::vector<calibrate::CovariateEffect>>
rank_residuals(const CalibrationOutcome& o, const std::vector<std::vector<double>>& errors);

// Near-replicates among the used cases and the baseline's own spread over each pair.
void find_replicates(const CalibrationSet& set, CalibrationOutcome& o,
                     const std::vector<std::vector<double>>& measured);

// The power law of `values` [used case][target] on the scaling covariates, per target.
std::vector<calibrate::PowerLaw> scaling_of(const CalibrationOutcome& o,
                                            const std::vector<std::vector<double>>& values);

// Values [used case][target] a model predicts, from its relative errors.
std::vector<std::vector<double>> predicted_by(const CalibrationOutcome& o,
                                              const std::vector<std::vector<double>>& errors);

// The measurements [used case][target].
std::vector<std::vector<double>> measured_of(const CalibrationOutcome& o);

} // namespace blunt
