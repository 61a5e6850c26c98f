// The results of `blunt calibrate`: calibration.md (for people), calibration.json (everything,
// for programs), residuals.csv (each case's residual per target and stage beside its covariates,
// for the plots of residual against covariate), and report.json (provenance, which marks the
// folder as blunt's own).
#pragma once

#include "app/studies/calibrate_outcome.hpp"
#include "app/studies/calibration_set.hpp"

#include <filesystem>
#include <string>

namespace blunt {

// Writes the files into `dir` and returns the short summary printed on stdout.
std::string write_calibration_results(const std::filesystem::path& dir, const CalibrationSet& set,
                                      const CalibrationOutcome& o);

} // namespace blunt
