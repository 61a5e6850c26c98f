// The accessors of a TableReader bound to its section's declarations (see toml_reader.hpp):
// each reads its key through the declaration, so kind, dimension, range and default are checked
// here, in one place.
#include "app/case/dimension_names.hpp"
#include "app/case/suggest.hpp"
#include "app/case/toml_reader.hpp"

#include <cmath>
#include <stdexcept>

namespace blunt {
namespace {

constexpr std::array<std::string_view, 3> axis_names{"x", "y", "z"};

std::string comma_list(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items)
    s += (s.empty() ? "" : ", ") + item;
  return s;
}

} // namespace

void TableReader::fail_required(const ParamSpec& spec) const {
  std::string example = example_value(spec.dimension);
  if (spec.kind == KeyKind::vector) example = "[" + example + ", 0, 0]";
  if (spec.kind == KeyKind::integers3) example = "[2, 2, 2]";
  if (spec.kind == KeyKind::choice && !spec.choices.empty())
    example = "\"" + std::string(spec.choices.front()) + "\"";
  const bool bounded = std::isfinite(spec.min) || std::isfinite(spec.max);
  const std::string range =
      has_range(spec) && bounded
          ? " (range " + range_text(spec) +
                (spec.dimension == dim::none ? std::string() : " " + si_unit_name(spec.dimension)) +
                ")"
          : std::string();
  fail_missing(spec.name,
               "missing required key '" + std::string(spec.name) + "' (" +
                   std::string(spec.description) + ")",
               "add " + std::string(spec.name) + " = " + example + range + " to this table");
}

void TableReader::fail_range(const ParamSpec& spec, const std::string& violation,
                             std::string_view component) const {
  fail(spec.name,
       (component.empty() ? std::string() : "component " + std::string(component) + ": ") +
           violation,
       "give " + std::string(spec.name) + " (" + std::string(spec.description) + ") " +
           (component.empty() ? "a value" : "components") + " in " + range_text(spec) +
           (spec.dimension == dim::none ? std::string() : " " + si_unit_name(spec.dimension)));
}

double TableReader::param_unranged(const ParamSpec& spec) {
  const std::optional<double> given = quantity(spec.name, spec.dimension);
  if (given) return *given;
  if (!spec.default_value) fail_required(spec);
  return *spec.default_value;
}

double TableReader::param(const ParamSpec& spec) {
  const double value = param_unranged(spec);
  if (!contains(spec.name)) return value; // the default
  const std::string violation = range_violation(spec, value);
  if (!violation.empty()) fail_range(spec, violation, {});
  return value;
}

void TableReader::bind(std::span<const ParamSpec> keys) {
  bound_.push_back(keys);
  for (const ParamSpec& s : keys)
    declare(s.name);
}

const ParamSpec* TableReader::find_bound(std::string_view key) const {
  for (std::span<const ParamSpec> keys : bound_)
    if (const ParamSpec* s = find_param(keys, key)) return s;
  return nullptr;
}

const ParamSpec& TableReader::spec(std::string_view key) const {
  if (const ParamSpec* s = find_bound(key)) return *s;
  throw std::logic_error("no declaration of key '" + key_path(key) + "'");
}

double TableReader::number(std::string_view key) {
  return param(spec(key));
}

std::optional<double> TableReader::optional_number(std::string_view key) {
  const ParamSpec& s = spec(key);
  if (!contains(key)) return std::nullopt;
  return param(s);
}

long long TableReader::whole(std::string_view key) {
  const ParamSpec& s = spec(key);
  const std::optional<long long> given = integer(key);
  if (!given) {
    if (s.default_value) return static_cast<long long>(*s.default_value);
    fail_required(s);
  }
  const std::string violation = range_violation(s, static_cast<double>(*given));
  if (!violation.empty()) fail_range(s, violation, {});
  return *given;
}

std::optional<Vec3> TableReader::optional_vec(std::string_view key) {
  const ParamSpec& s = spec(key);
  const std::optional<Vec3> given = vector(key, s.dimension);
  if (!given) return std::nullopt;
  for (int i = 0; i < 3; ++i) {
    const std::string violation = range_violation(s, (*given)[i]);
    if (!violation.empty()) fail_range(s, violation, axis_names[i]);
  }
  return given;
}

Vec3 TableReader::vec(std::string_view key) {
  const ParamSpec& s = spec(key);
  if (const std::optional<Vec3> given = optional_vec(key)) return *given;
  if (!s.default_vector) fail_required(s);
  const auto& d = *s.default_vector;
  return Vec3(d[0], d[1], d[2]);
}

std::array<int, 3> TableReader::whole3(std::string_view key) {
  const ParamSpec& s = spec(key);
  const std::optional<std::array<int, 3>> given = int_triple(key);
  if (!given) fail_required(s);
  for (int i = 0; i < 3; ++i) {
    const std::string violation = range_violation(s, (*given)[i]);
    if (!violation.empty()) fail_range(s, violation, axis_names[i]);
  }
  return *given;
}

bool TableReader::flag(std::string_view key) {
  const ParamSpec& s = spec(key);
  if (const std::optional<bool> given = boolean(key)) return *given;
  if (!s.default_value) fail_required(s);
  return *s.default_value != 0;
}

std::array<bool, 3> TableReader::flags(std::string_view key) {
  const ParamSpec& s = spec(key);
  if (const std::optional<std::array<bool, 3>> given = bool_triple(key)) return *given;
  if (!s.default_vector) fail_required(s);
  const auto& d = *s.default_vector;
  return {d[0] != 0, d[1] != 0, d[2] != 0};
}

std::string TableReader::choice(std::string_view key, std::string_view noun) {
  const ParamSpec& s = spec(key);
  std::optional<std::string> given = string(key);
  if (!given) {
    if (s.default_text.empty()) fail_required(s);
    return std::string(s.default_text);
  }
  std::vector<std::string> names;
  for (std::string_view c : s.choices) {
    if (c == *given) return *given;
    names.emplace_back(c);
  }
  const std::string suggestion = closest_match(*given, names);
  fail(key, "unknown " + std::string(noun) + " '" + *given + "'",
       (suggestion.empty() ? "" : "did you mean '" + suggestion + "'? ") + "use one of " +
           comma_list(names) + " (" + std::string(s.description) + ")");
}

} // namespace blunt
