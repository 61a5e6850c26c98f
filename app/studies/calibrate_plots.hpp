// The residual-against-covariate plots of `blunt calibrate` (PNG, drawn by gnuplot): per target
// one figure, residual_<target>.png, a panel per covariate with each case's relative residual
// before (the baseline at its start values) and held out after (the adopted model, or the best
// partial one, or the baseline fitted), read from residuals.csv. The gnuplot script is written
// beside them (plots.gp) so a user can restyle the figures; without gnuplot on the PATH only the
// script is written and the summary says so.
#pragma once

#include "app/studies/calibrate_outcome.hpp"

#include <filesystem>
#include <string>

namespace blunt {

// Writes plots.gp into `dir` (which holds residuals.csv) and runs gnuplot there. Returns one
// line for the summary: the figures made, or why none were.
std::string write_residual_plots(const std::filesystem::path& dir, const CalibrationOutcome& o);

} // namespace blunt
