// Physical dimensions and unit strings. A Dimension is the exponent of length, mass and time;
// parse_quantity turns "11.5 GPa", "489.393 g" or "0.1 ms" into an SI value and its dimension.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace blunt {

struct Dimension {
  int length = 0, mass = 0, time = 0;
  constexpr bool operator==(const Dimension&) const = default;
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension mass{0, 1, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension velocity{1, 0, -1};
inline constexpr Dimension acceleration{1, 0, -2};
inline constexpr Dimension rate{0, 0, -1};      // 1/s
inline constexpr Dimension pressure{-1, 1, -2}; // Pa
inline constexpr Dimension density{-3, 1, 0};   // kg/m^3
inline constexpr Dimension force{1, 1, -2};     // N
inline constexpr Dimension energy{2, 1, -2};    // J
inline constexpr Dimension inertia{2, 1, 0};    // kg m^2
inline constexpr Dimension angular_velocity{0, 0, -1};
// Angles are dimensionless in SI (1 rad = 1 m/m), so an angle is a plain number in radians and
// "rad" and "deg" (pi/180) are units of the dimensionless quantity. The alias only names intent;
// it cannot tell an angle from a ratio such as Poisson's (neither could the SI).
inline constexpr Dimension angle = none;
} // namespace dim

// SI unit name of a dimension, e.g. "Pa", "kg/m^3", "m/s"; "1" for dimensionless.
std::string si_unit_name(Dimension d);

struct Quantity {
  double value = 0; // in SI units
  Dimension dimension;
};

// Parses "<number> <unit expression>". Unit expressions are products and quotients of known
// units with integer powers: "GPa", "kg/m^3", "g/cm^3", "mm/ms", "1/s", "kg*m^2", "90 deg",
// "20 rad/s". Returns
// nullopt and fills `error` when the string is not understood.
std::optional<Quantity> parse_quantity(std::string_view text, std::string& error);

} // namespace blunt
