// Unit strings to SI. The grammar is deliberately small:
//
//   quantity   := number [unit-expr]
//   unit-expr  := ['1'] ('/' factor | ['*'] factor)...      e.g. "kg/m^3", "1/s", "/s", "kg*m^2"
//   factor     := symbol ['^' integer]
//
// Everything after a '/' is one factor of the denominator ("J/kg/s" is J kg^-1 s^-1). Unknown
// symbols are errors, never guesses: a typo in a case file must not silently become a different
// unit.
#include "model/core/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace blunt {
namespace {

struct UnitSymbol {
  std::string_view symbol;
  double factor; // SI value of one unit
  Dimension dimension;
};

constexpr Dimension power_dim{2, 1, -3}; // W

// One degree in radians; angles are dimensionless (see dim::angle).
constexpr double degree = std::numbers::pi / 180;

// Prefixed units are listed one by one rather than parsed from prefix + base, so that "mm" is
// never read as milli-metre-metre nor "min" as milli-inch. "u" and the micro signs mean 1e-6.
constexpr auto unit_table = std::to_array<UnitSymbol>({
    {"m", 1.0, dim::length},      {"cm", 1e-2, dim::length},      {"mm", 1e-3, dim::length},
    {"um", 1e-6, dim::length},    {"\u00b5m", 1e-6, dim::length}, {"\u03bcm", 1e-6, dim::length},
    {"km", 1e3, dim::length},     {"kg", 1.0, dim::mass},         {"g", 1e-3, dim::mass},
    {"mg", 1e-6, dim::mass},      {"t", 1e3, dim::mass},          {"s", 1.0, dim::time},
    {"ms", 1e-3, dim::time},      {"us", 1e-6, dim::time},        {"\u00b5s", 1e-6, dim::time},
    {"\u03bcs", 1e-6, dim::time}, {"ns", 1e-9, dim::time},        {"Pa", 1.0, dim::pressure},
    {"kPa", 1e3, dim::pressure},  {"MPa", 1e6, dim::pressure},    {"GPa", 1e9, dim::pressure},
    {"N", 1.0, dim::force},       {"kN", 1e3, dim::force},        {"mN", 1e-3, dim::force},
    {"J", 1.0, dim::energy},      {"kJ", 1e3, dim::energy},       {"mJ", 1e-3, dim::energy},
    {"W", 1.0, power_dim},        {"Hz", 1.0, dim::rate},         {"kHz", 1e3, dim::rate},
    {"rad", 1.0, dim::angle},     {"deg", degree, dim::angle},
});

const UnitSymbol* find_symbol(std::string_view s) {
  for (const UnitSymbol& u : unit_table)
    if (u.symbol == s) return &u;
  return nullptr;
}

Dimension scaled(Dimension d, int p) {
  return {d.length * p, d.mass * p, d.time * p};
}
Dimension combined(Dimension a, Dimension b) {
  return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}

// Integer powers by repeated multiplication: exact for the powers of ten in the table where
// std::pow need not be.
double int_power(double x, int p) {
  double r = 1.0;
  for (int i = 0; i < std::abs(p); ++i)
    r *= x;
  return p < 0 ? 1.0 / r : r;
}

bool is_space(char c) {
  return c == ' ' || c == '\t';
}
bool is_symbol_char(char c) {
  // Letters plus the bytes of UTF-8 multi-byte sequences (the micro signs).
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || static_cast<unsigned char>(c) >= 0x80;
}

class UnitParser {
public:
  explicit UnitParser(std::string_view text) : text_(text) {}

  // Parses the whole text as a unit expression; returns false and sets error_ when it cannot.
  bool parse(double& factor, Dimension& dimension) {
    factor = 1.0;
    dimension = dim::none;
    skip_spaces();
    if (at_end()) return true;
    if (peek() == '1' && (pos_ + 1 == text_.size() || !is_digit(text_[pos_ + 1]))) {
      ++pos_; // the "1" of "1/s": a unit-less numerator
      skip_spaces();
      if (at_end()) return true;
      if (peek() != '/') return fail("expected '/' after '1'");
    }
    bool first = true;
    while (true) {
      skip_spaces();
      if (at_end()) return true;
      int sign = 1;
      if (peek() == '/') {
        sign = -1;
        ++pos_;
      } else if (peek() == '*') {
        if (first) return fail("a unit cannot start with '*'");
        ++pos_;
      } else if (!first && !is_symbol_char(peek())) {
        return fail(std::string("unexpected '") + peek() + "'");
      }
      skip_spaces();
      double f = 1.0;
      Dimension d;
      if (!parse_factor(f, d)) return false;
      factor *= sign > 0 ? f : 1.0 / f;
      dimension = combined(dimension, scaled(d, sign));
      first = false;
    }
  }

  const std::string& error() const { return error_; }

private:
  bool parse_factor(double& factor, Dimension& dimension) {
    const std::size_t start = pos_;
    while (!at_end() && is_symbol_char(peek()))
      ++pos_;
    const std::string_view symbol = text_.substr(start, pos_ - start);
    if (symbol.empty()) return fail("expected a unit symbol");
    const UnitSymbol* unit = find_symbol(symbol);
    if (unit == nullptr) return fail("unknown unit '" + std::string(symbol) + "'");
    int power = 1;
    if (!at_end() && peek() == '^') {
      ++pos_;
      const char* first = text_.data() + pos_;
      const char* last = text_.data() + text_.size();
      if (first != last && *first == '+') ++first;
      auto [ptr, ec] = std::from_chars(first, last, power);
      if (ec != std::errc() || ptr == first) return fail("expected an integer power after '^'");
      if (power == 0) return fail("a power of 0 is not allowed");
      pos_ = static_cast<std::size_t>(ptr - text_.data());
    }
    factor = int_power(unit->factor, power);
    dimension = scaled(unit->dimension, power);
    return true;
  }

  bool fail(const std::string& why) {
    error_ = why;
    return false;
  }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  void skip_spaces() {
    while (!at_end() && is_space(peek()))
      ++pos_;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::string error_;
};

// Writes "m^2" style factors; power 1 is bare.
std::string factor_text(std::string_view symbol, int power) {
  std::string s(symbol);
  if (power != 1) s += "^" + std::to_string(power);
  return s;
}

} // namespace

std::string si_unit_name(Dimension d) {
  struct Named {
    Dimension dimension;
    std::string_view name;
  };
  static constexpr auto names = std::to_array<Named>({
      {dim::none, "1"},
      {dim::length, "m"},
      {dim::mass, "kg"},
      {dim::time, "s"},
      {dim::velocity, "m/s"},
      {dim::acceleration, "m/s^2"},
      {dim::rate, "1/s"},
      {dim::pressure, "Pa"},
      {dim::density, "kg/m^3"},
      {dim::force, "N"},
      {dim::energy, "J"},
      {dim::inertia, "kg*m^2"},
      {Dimension{0, 1, -2}, "N/m"}, // stiffness
      {Dimension{2, 0, 0}, "m^2"},
      {Dimension{3, 0, 0}, "m^3"},
      {Dimension{1, 1, -1}, "kg*m/s"}, // momentum
      {Dimension{-1, 1, -1}, "Pa*s"},  // viscosity
      {Dimension{0, 1, -1}, "kg/s"},
      {power_dim, "W"},
  });
  for (const Named& n : names)
    if (n.dimension == d) return std::string(n.name);

  // Generic form "m^a*kg^b*s^c" with negative powers written out: it parses back, where a
  // quotient would not ("a/b*c" reads as a*c/b).
  std::string s;
  auto add = [&](std::string_view symbol, int power) {
    if (power == 0) return;
    if (!s.empty()) s += "*";
    s += factor_text(symbol, power);
  };
  add("m", d.length);
  add("kg", d.mass);
  add("s", d.time);
  return s;
}

std::optional<Quantity> parse_quantity(std::string_view text, std::string& error) {
  std::size_t pos = 0;
  while (pos < text.size() && is_space(text[pos]))
    ++pos;
  std::size_t end = text.size();
  while (end > pos && is_space(text[end - 1]))
    --end;
  text = text.substr(pos, end - pos);
  if (text.empty()) {
    error = "empty value: expected a number with an optional unit, e.g. \"11.5 GPa\"";
    return std::nullopt;
  }

  // std::from_chars rejects a leading '+'; accept it here, since "+5 mm" is an honest number.
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;
  double value = 0;
  auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    error = "the number in '" + std::string(text) +
            "' is out of range for a double (magnitudes from about 2.2e-308 to 1.8e308)";
    return std::nullopt;
  }
  if (ec != std::errc() || ptr == first) {
    error = "'" + std::string(text) + "' does not start with a number";
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    error = "'" + std::string(text) + "' is not a finite number";
    return std::nullopt;
  }

  const std::string_view unit_text = text.substr(static_cast<std::size_t>(ptr - text.data()));
  UnitParser parser(unit_text);
  double factor = 1.0;
  Dimension dimension;
  if (!parser.parse(factor, dimension)) {
    error = "cannot read the unit of '" + std::string(text) + "': " + parser.error();
    return std::nullopt;
  }
  return Quantity{value * factor, dimension};
}

} // namespace blunt
