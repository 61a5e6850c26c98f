// The comparison of a validation set's runs with its measurements: one row per case and
// comparison, from each run's histories.csv and report.json.
#pragma once

#include "app/studies/validation_curves.hpp"
#include "app/studies/validation_fractures.hpp"
#include "app/studies/validation_runner.hpp"
#include "app/studies/validation_set.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blunt {

struct ComparisonRow {
  std::string id, comparison, note;
  double measured = 0;
  std::optional<double> simulated, seed;
  // A curve comparison: the rating and what its plot needs (measured and simulated above are
  // the peaks of the test mean and of the simulated curve).
  std::optional<CurveOutcome> curve = std::nullopt;
  // A fracture comparison: the ribs broken and the tests' shares (measured above is the tests'
  // share of subjects in the run's count class, simulated the count).
  std::optional<FractureOutcome> fractures = std::nullopt;
};

// Per run (in order), one row per comparison of the set. A failed run gets rows without a
// simulated value, noting the exit status and the log.
std::vector<ComparisonRow> compare_runs(const ValidationSet& set, const std::vector<CaseRun>& runs);

} // namespace blunt
