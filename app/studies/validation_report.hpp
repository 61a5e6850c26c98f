// The written results of a validation set: validation.csv (a row per case and comparison),
// summary.md (the table, the error statistics beside the seed study's, its published figures)
// and report.json.
#pragma once

#include "app/studies/validation_compare.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace blunt {

struct SetTiming {
  double wall_seconds = 0;            // the whole set
  int jobs = 1;                       // processes at a time
  std::vector<std::string> overrides; // --set KEY=VALUE on every case (a variant of the model)
};

// Writes the three files into `dir` and returns summary.md's text.
std::string write_validation_results(const std::filesystem::path& dir, const ValidationSet& set,
                                     const std::vector<CaseRun>& runs,
                                     const std::vector<ComparisonRow>& rows,
                                     const SetTiming& timing);

} // namespace blunt
