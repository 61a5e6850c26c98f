// parse_quantity and si_unit_name: conversions to SI (exact to 1e-12 relative), dimensions,
// and rejection of strings that are not a number with a known unit.
#include "model/core/units.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace blunt {
namespace {

Quantity parse_ok(std::string_view text) {
  std::string error;
  auto q = parse_quantity(text, error);
  EXPECT_TRUE(q.has_value()) << "'" << text << "': " << error;
  return q.value_or(Quantity{});
}

void expect_si(std::string_view text, double expected, Dimension d) {
  const auto [value, dimension] = parse_ok(text);
  EXPECT_NEAR(value, expected, 1e-12 * std::abs(expected)) << text;
  EXPECT_EQ(dimension, d) << text << " has dimension " << si_unit_name(dimension);
}

TEST(Units, BaseUnitsAndPrefixes) {
  expect_si("1 m", 1.0, dim::length);
  expect_si("2.5 cm", 0.025, dim::length);
  expect_si("100 mm", 0.1, dim::length);
  expect_si("3 um", 3e-6, dim::length);
  expect_si("1.2 km", 1200.0, dim::length);
  expect_si("489.393 g", 0.489393, dim::mass);
  expect_si("4 mg", 4e-6, dim::mass);
  expect_si("2 kg", 2.0, dim::mass);
  expect_si("1.5 t", 1500.0, dim::mass);
  expect_si("0.1 ms", 1e-4, dim::time);
  expect_si("10 us", 1e-5, dim::time);
  expect_si("7 s", 7.0, dim::time);
  expect_si("11.5 GPa", 11.5e9, dim::pressure);
  expect_si("0.631 kPa", 631.0, dim::pressure);
  expect_si("3 MPa", 3e6, dim::pressure);
  expect_si("42 Pa", 42.0, dim::pressure);
  expect_si("2 kN", 2000.0, dim::force);
  expect_si("5 mN", 5e-3, dim::force);
  expect_si("9 N", 9.0, dim::force);
  expect_si("3 kJ", 3000.0, dim::energy);
  expect_si("4 mJ", 4e-3, dim::energy);
  expect_si("1 J", 1.0, dim::energy);
  expect_si("50 Hz", 50.0, dim::rate);
}

TEST(Units, CompoundUnits) {
  expect_si("7850 kg/m^3", 7850.0, dim::density);
  expect_si("1.06 g/cm^3", 1060.0, dim::density);
  expect_si("1.06e-3 g/mm^3", 1060.0, dim::density);
  expect_si("6 m/s", 6.0, dim::velocity);
  expect_si("6 mm/ms", 6.0, dim::velocity);
  expect_si("9.81 m/s^2", 9.81, dim::acceleration);
  expect_si("0.28e-3 1/s", 0.28e-3, dim::rate);
  expect_si("5 /s", 5.0, dim::rate);
  expect_si("5/s", 5.0, dim::rate);
  expect_si("2 kg*m^2", 2.0, dim::inertia);
  expect_si("3 g*cm^2", 3e-7, dim::inertia);
  expect_si("100 N/m", 100.0, Dimension{0, 1, -2});
  expect_si("1 s^-1", 1.0, dim::rate);
  expect_si("1 kg m^2", 1.0, dim::inertia); // implicit product
  expect_si("1 J/kg/s", 1.0, Dimension{2, 0, -3});
}

TEST(Units, NumbersWithoutUnitsAreDimensionless) {
  expect_si("0.3", 0.3, dim::none);
  expect_si("  -2e3  ", -2000.0, dim::none);
  expect_si("+4", 4.0, dim::none);
  expect_si("1e-3s", 1e-3, dim::time); // the exponent belongs to the number
}

TEST(Units, AnglesAreDimensionlessRadians) {
  expect_si("90 deg", std::numbers::pi / 2, dim::angle);
  expect_si("-45 deg", -std::numbers::pi / 4, dim::angle);
  expect_si("1.5 rad", 1.5, dim::angle);
  expect_si("360 deg/s", 2 * std::numbers::pi, dim::angular_velocity);
  EXPECT_EQ(dim::angle, dim::none);
}

TEST(Units, RejectsBadStrings) {
  for (std::string_view bad :
       {"", "   ", "GPa", "abc", "5 furlongs", "5 GPa/", "5 m^", "5 m^x", "5 m^0", "5 *m", "5 m//s",
        "nan", "inf m", "5 mm-", "5 m^2.5", "5 1 m", "--5", "5 kg/"}) {
    std::string error;
    EXPECT_FALSE(parse_quantity(bad, error).has_value()) << "'" << bad << "' accepted";
    EXPECT_FALSE(error.empty()) << "'" << bad << "' rejected without a reason";
  }
}

TEST(Units, ErrorNamesTheUnknownUnit) {
  std::string error;
  EXPECT_FALSE(parse_quantity("5 Gpa", error));
  EXPECT_NE(error.find("Gpa"), std::string::npos) << error;
}

TEST(Units, SiUnitNames) {
  EXPECT_EQ(si_unit_name(dim::none), "1");
  EXPECT_EQ(si_unit_name(dim::pressure), "Pa");
  EXPECT_EQ(si_unit_name(dim::density), "kg/m^3");
  EXPECT_EQ(si_unit_name(dim::velocity), "m/s");
  EXPECT_EQ(si_unit_name(dim::acceleration), "m/s^2");
  EXPECT_EQ(si_unit_name(dim::rate), "1/s");
  EXPECT_EQ(si_unit_name(dim::force), "N");
  EXPECT_EQ(si_unit_name(dim::energy), "J");
  EXPECT_EQ(si_unit_name(dim::length), "m");
  EXPECT_EQ(si_unit_name(dim::mass), "kg");
  EXPECT_EQ(si_unit_name(dim::time), "s");
  EXPECT_EQ(si_unit_name(dim::inertia), "kg*m^2");
  EXPECT_EQ(si_unit_name(Dimension{-2, 3, -5}), "m^-2*kg^3*s^-5");
}

TEST(Units, EveryUnitNameParsesBackToItsDimension) {
  for (int l = -3; l <= 3; ++l)
    for (int m = -2; m <= 2; ++m)
      for (int t = -3; t <= 3; ++t) {
        const Dimension d{l, m, t};
        const auto [value, dimension] = parse_ok("1 " + si_unit_name(d));
        EXPECT_EQ(dimension, d) << si_unit_name(d);
        EXPECT_DOUBLE_EQ(value, 1.0) << si_unit_name(d);
      }
}

} // namespace
} // namespace blunt
