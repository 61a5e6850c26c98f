// Declaration of one key of a case file: a material parameter, a [run] setting, a contact
// option, a geometry size, a part reference. The single place that drives case-file
// validation (app/toml_reader.hpp reads a key through it), the input echo in report.json,
// `blunt help <section>` and the bounds a calibration may search within.
#pragma once

#include "model/core/units.hpp"

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace blunt {

// What a key holds. Numeric kinds carry a dimension and a range (vectors: each component).
enum class KeyKind {
  number,     // a quantity of `dimension` inside [min, max]
  integer,    // a whole number inside [min, max]
  boolean,    // true or false
  text,       // a string
  choice,     // one of `choices`
  vector,     // three quantities of `dimension` (x, y, z), each inside [min, max]
  integers3,  // three whole numbers, each inside [min, max]
  booleans3,  // three booleans (x, y, z)
  texts,      // an array of strings, each one of `choices`
  reference,  // the name of an entry of another section (`refers_to`: "part", "material", ...)
  references, // an array of such names
  table,      // a table `[key]` or `key = { ... }`, declared by the section `refers_to`
  tables,     // an array of tables `[[key]]`, declared by the section `refers_to`
};

struct ParamSpec {
  std::string_view name; // case-file key, e.g. "E", "c10", "penalty_scale"
  Dimension dimension;   // physical dimension; dim::none for ratios and non-numeric keys
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;           // false: value must be strictly greater than min
  bool max_inclusive = true;           // false: value must be strictly less than max
  std::optional<double> default_value; // numbers and integers; see required()
  std::string_view description;        // one line, shown by `blunt help` and in the echo
  KeyKind kind = KeyKind::number;
  // What an absent key means, in words ("tet4", "from density and volume", "10 / time"), for
  // keys whose default is not a plain number; empty when the number or vector default says it.
  std::string_view default_text = {};
  std::span<const std::string_view> choices = {}; // choice and texts
  std::string_view refers_to = {};                // reference(s): kind of entry; table(s): section
  std::optional<std::array<double, 3>> default_vector = std::nullopt; // vector
};

// A key is required unless it has a default value, a default vector or a default in words.
constexpr bool required(const ParamSpec& s) {
  return !s.default_value && !s.default_vector && s.default_text.empty();
}
// number, integer, vector and integers3 keys have a range.
constexpr bool has_range(const ParamSpec& s) {
  return s.kind == KeyKind::number || s.kind == KeyKind::integer || s.kind == KeyKind::vector ||
         s.kind == KeyKind::integers3;
}

// Validated parameter values in SI, keyed by ParamSpec::name.
using ParamValues = std::map<std::string, double, std::less<>>;

// Returns an empty string when `value` is inside the spec's range, else a sentence saying why not.
std::string range_violation(const ParamSpec& spec, double value);

// Human-readable range, e.g. "(0, 0.5)" or "[0, inf)".
std::string range_text(const ParamSpec& spec);

// The spec called `name` in `specs`, nullptr when there is none.
const ParamSpec* find_param(std::span<const ParamSpec> specs, std::string_view name);

} // namespace blunt
