// Short constexpr constructors for key declarations (the material laws' parameters, the case-file
// sections of app/case_keys_*.cpp), so that each key reads as one line:
//   number("penalty_scale", dim::none, open_closed(0, 10), 0.1, "...").
#pragma once

#include "model/core/param_spec.hpp"

#include <array>
#include <limits>
#include <optional>
#include <string_view>

namespace blunt::key_builders {

inline constexpr double inf = std::numeric_limits<double>::infinity();

struct Bounds {
  double min = -inf, max = inf;
  bool min_inclusive = true, max_inclusive = true;
};
inline constexpr Bounds any{};
inline constexpr Bounds positive{0, inf, false, true};
inline constexpr Bounds non_negative{0, inf, true, true};
inline constexpr Bounds unit_interval{0, 1, true, true};
inline constexpr Bounds poisson{-1, 0.5, false, false};      // (-1, 0.5)
inline constexpr Bounds poisson_rubber{0, 0.5, true, false}; // [0, 0.5): nearly incompressible
constexpr Bounds closed(double lo, double hi) {
  return {lo, hi, true, true};
}
constexpr Bounds open_closed(double lo, double hi) { // (lo, hi]
  return {lo, hi, false, true};
}

inline constexpr std::optional<double> no_default = std::nullopt; // the key is required

// A quantity with a default number (or `required`).
constexpr ParamSpec number(std::string_view name, Dimension d, Bounds b,
                           std::optional<double> default_value, std::string_view description) {
  return {name, d, b.min, b.max, b.min_inclusive, b.max_inclusive, default_value, description};
}
// A quantity that may be absent, meaning `absent` (in words).
constexpr ParamSpec optional_number(std::string_view name, Dimension d, Bounds b,
                                    std::string_view absent, std::string_view description) {
  ParamSpec s = number(name, d, b, std::nullopt, description);
  s.default_text = absent;
  return s;
}
constexpr ParamSpec integer(std::string_view name, Bounds b, std::optional<double> default_value,
                            std::string_view description) {
  ParamSpec s = number(name, dim::none, b, default_value, description);
  s.kind = KeyKind::integer;
  return s;
}
// Three components of dimension `d`, each inside `b`; `default_vector` nullopt: required, unless
// `absent` says what an absent vector means.
constexpr ParamSpec vector(std::string_view name, Dimension d, Bounds b,
                           std::optional<std::array<double, 3>> default_vector,
                           std::string_view description, std::string_view absent = {}) {
  ParamSpec s = number(name, d, b, std::nullopt, description);
  s.kind = KeyKind::vector;
  s.default_vector = default_vector;
  s.default_text = absent;
  return s;
}
constexpr ParamSpec integers3(std::string_view name, Bounds b, std::string_view description) {
  ParamSpec s = number(name, dim::none, b, std::nullopt, description);
  s.kind = KeyKind::integers3;
  return s;
}
constexpr ParamSpec boolean(std::string_view name, bool default_value,
                            std::string_view description) {
  ParamSpec s = number(name, dim::none, any, default_value ? 1.0 : 0.0, description);
  s.kind = KeyKind::boolean;
  return s;
}
constexpr ParamSpec booleans3(std::string_view name, std::array<bool, 3> default_value,
                              std::string_view description) {
  ParamSpec s = number(name, dim::none, any, std::nullopt, description);
  s.kind = KeyKind::booleans3;
  s.default_vector = std::array<double, 3>{
      default_value[0] ? 1.0 : 0.0, default_value[1] ? 1.0 : 0.0, default_value[2] ? 1.0 : 0.0};
  return s;
}
// A string; `absent` empty: required.
constexpr ParamSpec text(std::string_view name, std::string_view absent,
                         std::string_view description) {
  ParamSpec s = number(name, dim::none, any, std::nullopt, description);
  s.kind = KeyKind::text;
  s.default_text = absent;
  return s;
}
// One of `choices`; `default_choice` empty: required.
constexpr ParamSpec choice(std::string_view name, std::span<const std::string_view> choices,
                           std::string_view default_choice, std::string_view description) {
  ParamSpec s = text(name, default_choice, description);
  s.kind = KeyKind::choice;
  s.choices = choices;
  return s;
}
// An array of strings from `choices`.
constexpr ParamSpec texts(std::string_view name, std::span<const std::string_view> choices,
                          std::string_view absent, std::string_view description) {
  ParamSpec s = choice(name, choices, absent, description);
  s.kind = KeyKind::texts;
  return s;
}
// The name of an entry of another section (`to`: "part", "material", ...).
constexpr ParamSpec reference(std::string_view name, std::string_view to, std::string_view absent,
                              std::string_view description) {
  ParamSpec s = text(name, absent, description);
  s.kind = KeyKind::reference;
  s.refers_to = to;
  return s;
}
constexpr ParamSpec references(std::string_view name, std::string_view to, std::string_view absent,
                               std::string_view description) {
  ParamSpec s = reference(name, to, absent, description);
  s.kind = KeyKind::references;
  return s;
}
// A sub-table declared by the section `section`.
constexpr ParamSpec table(std::string_view name, std::string_view section, std::string_view absent,
                          std::string_view description) {
  ParamSpec s = text(name, absent, description);
  s.kind = KeyKind::table;
  s.refers_to = section;
  return s;
}
constexpr ParamSpec tables(std::string_view name, std::string_view section, std::string_view absent,
                           std::string_view description) {
  ParamSpec s = table(name, section, absent, description);
  s.kind = KeyKind::tables;
  return s;
}

} // namespace blunt::key_builders
