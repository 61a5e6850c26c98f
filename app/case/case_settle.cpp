// [settle]: organs come to rest under gravity before the run (model/data/case.hpp SettleCase),
// read through its declarations (app/case/case_keys_contact.cpp).
//
//   [settle]
//   parts = ["liver"]
//   supports = ["base"]
//   time = "0.2 s"
//   damping = "60 1/s"                        # default: 10 / time
//   gravity = [0, 0, "-9.81 m/s^2"]            # default
//   mass_scaling_dt = "20 us"                  # optional, for a quasi-static settle
#include "app/case/case_sections.hpp"

#include <algorithm>

namespace blunt {

SettleCase read_settle(TableReader& t, const Case& so_far) {
  t.bind(settle_keys());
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
  s.time = t.number("time");
  s.damping = t.optional_number("damping").value_or(10 / s.time); // the declared "10 / time"
  s.gravity = t.vec("gravity");
  s.mass_scaling_dt = t.number("mass_scaling_dt");
  for (const PartCase& p : so_far.parts)
    if (p.place && std::find(s.parts.begin(), s.parts.end(), p.name) != s.parts.end())
      t.fail("parts", "part '" + p.name + "' settles but also has place = { above = ... }",
             "a settling part finds its own place; remove place from it");
  t.check_unknown_keys();
  return s;
}

} // namespace blunt
