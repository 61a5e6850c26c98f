// Declaration of one material (or other) parameter: the single place that drives case-file
// validation, the input echo in report.json and `blunt help materials`.
#pragma once

#include "model/core/units.hpp"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace blunt {

struct ParamSpec {
  std::string_view name; // case-file key, e.g. "E", "c10", "sigma_y"
  Dimension dimension;   // physical dimension; dim::none for ratios
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;           // false: value must be strictly greater than min
  bool max_inclusive = true;           // false: value must be strictly less than max
  std::optional<double> default_value; // nullopt: the key is required
  std::string_view description;        // one line, shown by `blunt help materials`
};

// Validated parameter values in SI, keyed by ParamSpec::name.
using ParamValues = std::map<std::string, double, std::less<>>;

// Returns an empty string when `value` is inside the spec's range, else a sentence saying why not.
std::string range_violation(const ParamSpec& spec, double value);

// Human-readable range, e.g. "(0, 0.5)" or "[0, inf)".
std::string range_text(const ParamSpec& spec);

} // namespace blunt
