// [settle]: organs come to rest under gravity before the run (model/data/case.hpp SettleCase).
//
//   [settle]
//   parts = ["liver"]
//   supports = ["base"]
//   time = "0.2 s"
//   damping = "60 1/s"                        # default: 10 / time
//   gravity = [0, 0, "-9.81 m/s^2"]            # default
//   mass_scaling_dt = "20 us"                  # optional, for a quasi-static settle
#include "app/case_sections.hpp"

#include <algorithm>

namespace blunt {

SettleCase read_settle(TableReader& t, const Case& so_far) {
  SettleCase s;
  s.where = t.where();
  const std::optional<std::vector<std::string>> parts = t.string_list("parts");
  if (!parts || parts->empty())
    t.fail_missing("parts", "[settle] names no parts to settle",
                   "add parts = [\"liver\"] (the deformable parts that come to rest)");
  for (const std::string& p : *parts)
    s.parts.push_back(checked_part(t, "parts", p, so_far));
  for (const std::string& p : t.string_list("supports").value_or(std::vector<std::string>{})) {
    if (std::find(s.parts.begin(), s.parts.end(), p) != s.parts.end())
      t.fail("supports", "part '" + p + "' is in both parts and supports", "name it once");
    s.supports.push_back(checked_part(t, "supports", p, so_far));
  }
  const std::optional<double> time = t.quantity("time", dim::time);
  if (!time || !(*time > 0))
    t.fail_missing("time", "[settle] needs a positive time",
                   "add time = \"0.2 s\" (a few periods of the organ's sagging motion)");
  s.time = *time;
  s.damping = t.quantity("damping", dim::rate).value_or(10 / s.time);
  if (!(s.damping >= 0))
    t.fail("damping", "damping must not be negative",
           "give a mass damping rate, e.g. damping = \"50 1/s\" (about twice the lowest "
           "natural frequency in rad/s damps it critically)");
  s.gravity = t.vector("gravity", dim::acceleration).value_or(s.gravity);
  s.mass_scaling_dt = t.quantity("mass_scaling_dt", dim::time).value_or(0.0);
  if (!(s.mass_scaling_dt >= 0))
    t.fail("mass_scaling_dt", "mass_scaling_dt must not be negative",
           "give a target time step such as \"20 us\", or leave it out");
  for (const PartCase& p : so_far.parts)
    if (p.place && std::find(s.parts.begin(), s.parts.end(), p.name) != s.parts.end())
      t.fail("parts", "part '" + p.name + "' settles but also has place = { above = ... }",
             "a settling part finds its own place; remove place from it");
  t.check_unknown_keys();
  return s;
}

} // namespace blunt
