// The results of a sweep, one row per case, read back from each case's report.json, and written
// as sweep.csv, sweep.md and sweep.json. With an axis whose key ends in "speed", the lowest speed
// that injured the organ is given for every combination of the other axes.
#pragma once

#include "app/studies/sweep_file.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace blunt {

struct SweepRow {
  const SweepCase* sweep_case = nullptr;
  std::string status; // "done", "stopped: <reason>", "failed (exit N)", "resumed"
  bool has_report = false;
  nlohmann::json report; // the case's report.json (null without one)
  double wall_seconds = 0;
};

void write_sweep_results(const std::filesystem::path& dir, const Sweep& sweep,
                         const std::vector<SweepRow>& rows);

// The markdown table alone (sweep.md holds it with a heading and the lowest injurious speeds).
std::string sweep_markdown(const Sweep& sweep, const std::vector<SweepRow>& rows);

} // namespace blunt
