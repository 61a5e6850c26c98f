// Range checks and range text for ParamSpec (see param_spec.hpp).
#include "model/core/param_spec.hpp"

#include "model/core/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace blunt {

namespace {

std::string limit_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return number_text("%.6g", v);
}

bool has_min(const ParamSpec& s) {
  return !(std::isinf(s.min) && s.min < 0);
}
bool has_max(const ParamSpec& s) {
  return !(std::isinf(s.max) && s.max > 0);
}

} // namespace

std::string range_text(const ParamSpec& spec) {
  const bool lo_closed = spec.min_inclusive && has_min(spec);
  const bool hi_closed = spec.max_inclusive && has_max(spec);
  // built by appending: GCC 12 gives a false -Wrestrict for "literal" + std::string chains
  std::string s(lo_closed ? "[" : "(");
  s.append(limit_text(spec.min)).append(", ").append(limit_text(spec.max));
  s.append(hi_closed ? "]" : ")");
  return s;
}

std::string range_violation(const ParamSpec& spec, double value) {
  const std::string name(spec.name);
  if (std::isnan(value)) return name + " is not a number.";
  std::string why;
  if (has_min(spec) && (spec.min_inclusive ? value < spec.min : value <= spec.min))
    why = spec.min_inclusive ? "at least " + limit_text(spec.min)
          : spec.min == 0    ? std::string("positive (greater than 0)")
                             : "greater than " + limit_text(spec.min);
  else if (has_max(spec) && (spec.max_inclusive ? value > spec.max : value >= spec.max))
    why = spec.max_inclusive ? "at most " + limit_text(spec.max)
                             : "less than " + limit_text(spec.max);
  else if (std::isinf(value))
    why = "finite";
  if (why.empty()) return {};
  return name + " = " + limit_text(value) + " is out of range: it must be " + why +
         " (allowed range " + range_text(spec) + ").";
}

void check_ranges(std::string_view law, std::span<const ParamSpec> specs,
                  std::initializer_list<NamedValue> values) {
  for (const NamedValue& v : values) {
    const ParamSpec* spec = find_param(specs, v.name);
    if (!spec)
      throw std::logic_error("law '" + std::string(law) + "' checks undeclared parameter '" +
                             std::string(v.name) + "'");
    const std::string why = range_violation(*spec, v.value);
    if (!why.empty())
      throw ParamRangeError(std::string(v.name), "law '" + std::string(law) + "': " + why);
  }
}

void check_density(std::string_view law, double density) {
  const std::string why = range_violation(density_param_spec, density);
  if (!why.empty()) throw ParamRangeError("density", "law '" + std::string(law) + "': " + why);
}

const ParamSpec* find_param(std::span<const ParamSpec> specs, std::string_view name) {
  for (const ParamSpec& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

} // namespace blunt
