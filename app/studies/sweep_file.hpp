// A sweep file: one base case and axes of values for any of its keys; the sweep runs every
// combination (the Cartesian product of the axes, the last axis varying fastest).
//
//   title = "Seed 001 Table 2"
//   case = "../punch/punch_coarse.toml"          # relative to this file
//   jobs = 2                                      # cases at once, one process each
//   threads = 1                                   # OpenMP threads per case
//   [[axis]]
//   key = "punch.direction"                       # any case key (app/case/case_overrides.hpp)
//   values = ["frontal", "lateral", "rear"]
//   [[axis]]
//   key = "punch.speed"
//   values = ["4 m/s", "5 m/s", "6 m/s", "7 m/s", "8 m/s"]
#pragma once

#include "app/case/case_overrides.hpp"
#include "model/core/error.hpp"
#include "model/core/param_spec.hpp"

#include <span>
#include <string>
#include <vector>

namespace blunt {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values; // TOML text of each value
  std::vector<std::string> labels; // the same as plain text, for tables ("4 m/s", "lateral")
  InputLocation where;
};

struct SweepCase {
  std::string id; // "003_lateral_6_m_s": the combination's number and its values
  std::vector<CaseOverride> overrides;
  std::vector<std::string> labels; // one per axis
  std::string case_sha256;         // of the expanded case, as the run's report.json will say
  std::string content_digest;      // what it reads (case_content_digest)
  std::string content_key;         // that run by the sweep's blunt (set by `blunt sweep`)
};

struct Sweep {
  std::string file;
  std::string title;
  std::string base_case; // resolved path
  int jobs = 0;          // 0: one per core
  int threads = 1;
  std::vector<SweepAxis> axes;
  std::vector<SweepCase> cases;
};

// Reads the sweep file and expands and reads every combination's case (parsing only), so that an
// axis naming no case parameter, or a value the case refuses, stops the sweep before it writes
// anything. Throws InputError naming the sweep file, line and key.
Sweep read_sweep_file(const std::string& path);

std::span<const ParamSpec> sweep_keys();
std::span<const ParamSpec> sweep_axis_keys();

} // namespace blunt
