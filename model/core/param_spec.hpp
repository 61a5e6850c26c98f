// Declaration of one key of a case file: a material parameter, a [run] setting, a contact
// option, a geometry size, a part reference. The single place that drives case-file
// validation (app/case/toml_reader.hpp reads a key through it), the input echo in report.json,
// `blunt help <section>` and the bounds a calibration may search within.
#pragma once

#include "model/core/units.hpp"

#include <array>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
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

// "density" (kg/m^3, > 0): the key every material takes, whatever its law.
inline constexpr ParamSpec density_param_spec{"density",
                                              dim::density,
                                              0,
                                              std::numeric_limits<double>::infinity(),
                                              false,
                                              true,
                                              std::nullopt,
                                              "mass density in the reference state"};

// A value outside its declared range; `key` names the parameter so that the case-file reader can
// point at its line.
class ParamRangeError : public std::invalid_argument {
public:
  ParamRangeError(std::string key, const std::string& what)
      : std::invalid_argument(what), key(std::move(key)) {}
  std::string key;
};

// The one range check of a law's parameters, called by each law's constructor with its own
// declarations: throws ParamRangeError ("law 'elastic': nu = 0.5 is out of range: ...") for the
// first value outside the range of the spec of its name, std::logic_error for a name without
// a spec (a bug in the law).
struct NamedValue {
  std::string_view name;
  double value;
};
void check_ranges(std::string_view law, std::span<const ParamSpec> specs,
                  std::initializer_list<NamedValue> values);
// The same for the density.
void check_density(std::string_view law, double density);

} // namespace blunt
