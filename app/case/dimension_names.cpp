#include "app/case/dimension_names.hpp"

#include <array>
#include <charconv>
#include <string_view>

namespace blunt {
namespace {

struct DimensionWords {
  Dimension dimension;
  std::string_view noun;    // with its article
  std::string_view example; // in a unit people use for tissue and impactors
};

// rate and angular_velocity share 1/s; the first entry names it.
constexpr auto words = std::to_array<DimensionWords>({
    {dim::none, "a dimensionless number", "0.3"},
    {dim::length, "a length", "\"10 mm\""},
    {dim::mass, "a mass", "\"489 g\""},
    {dim::time, "a time", "\"0.1 ms\""},
    {dim::velocity, "a velocity", "\"6 m/s\""},
    {dim::acceleration, "an acceleration", "\"9.81 m/s^2\""},
    {dim::rate, "a rate", "\"100 1/s\""},
    {dim::pressure, "a pressure", "\"11.5 GPa\""},
    {dim::density, "a density", "\"1060 kg/m^3\""},
    {dim::force, "a force", "\"1 kN\""},
    {dim::energy, "an energy", "\"2 J\""},
    {dim::inertia, "a moment of inertia", "\"0.001 kg*m^2\""},
    {Dimension{2, 0, 0}, "an area", "\"1 mm^2\""},
    {Dimension{3, 0, 0}, "a volume", "\"1 mm^3\""},
    {Dimension{0, 1, -2}, "a stiffness", "\"100 N/m\""},
});

const DimensionWords* find_words(Dimension d) {
  for (const DimensionWords& w : words)
    if (w.dimension == d) return &w;
  return nullptr;
}

} // namespace

std::string describe_dimension(Dimension d) {
  if (d == dim::none) return "a dimensionless number";
  const DimensionWords* w = find_words(d);
  const std::string noun = w ? std::string(w->noun) : std::string("a quantity");
  return noun + " (" + si_unit_name(d) + ")";
}

std::string format_si(double value, Dimension d) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string s(buffer.data(), result.ptr);
  if (d != dim::none) s += " " + si_unit_name(d);
  return s;
}

std::string example_value(Dimension d) {
  if (const DimensionWords* w = find_words(d)) return std::string(w->example);
  return "\"1 " + si_unit_name(d) + "\"";
}

} // namespace blunt
