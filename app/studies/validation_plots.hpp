// Plots of a validation set (gnuplot, render/plot.hpp), into <results>/figures/: per
// comparison, simulated against measured for every case (with the line y = x, and the seed
// study's own simulated values where the set has them), and the residual (simulated - measured)
// against each of the set's covariates (its template parameters' columns).
#pragma once

#include "app/studies/validation_compare.hpp"
#include "app/studies/validation_runner.hpp"
#include "app/studies/validation_set.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace blunt {

// Returns the files written (relative to `dir`) and, in `notes`, what was left out and why
// (no gnuplot, no simulated value, a column that is not numeric). Never throws.
std::vector<std::string> write_validation_plots(const std::filesystem::path& dir,
                                                const ValidationSet& set,
                                                const std::vector<CaseRun>& runs,
                                                const std::vector<ComparisonRow>& rows,
                                                std::vector<std::string>& notes);

} // namespace blunt
