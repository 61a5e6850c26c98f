// [[contact]]: penalty or kinematic contact between the surfaces of two parts, with optional
// Coulomb friction, read through its declarations (app/case/case_keys_contact.cpp).
//
//   [[contact]]
//   name = "plate_liver"
//   parts = ["plate", "liver"]
//   method = "penalty"         # or "kinematic" (one part rigid), "tied" (bonded)
//   friction = { static = 0.5, dynamic = 0.4, decay = "0 s/m" }   # leave out: frictionless
//   penalty_scale = 0.1        # LS-DYNA SLSFAC
//   soft = true                # LS-DYNA SOFT=1, with soft_scale = 0.1 (SOFSCL)
//   initial_penetration = "refuse"   # or "move"
//   released_nodes = "warn"          # or "stop"
#include "app/case/case_sections.hpp"

#include <algorithm>
#include <cctype>

namespace blunt {
namespace {

FrictionCase read_friction(TableReader& f) {
  f.bind(friction_keys());
  FrictionCase fc;
  if (!f.contains("static") && !f.contains("dynamic"))
    f.fail_missing("static", "friction without a coefficient",
                   "give friction = { static = 0.5, dynamic = 0.4 } (dynamic defaults to static), "
                   "or leave friction out for frictionless sliding");
  const std::optional<double> static_mu = f.optional_number("static");
  const std::optional<double> dynamic_mu = f.optional_number("dynamic");
  fc.static_coefficient = static_mu.value_or(dynamic_mu.value_or(0));
  fc.dynamic_coefficient = dynamic_mu.value_or(fc.static_coefficient);
  fc.decay = f.number("decay");
  f.check_unknown_keys();
  return fc;
}

} // namespace

ContactCase read_contact(TableReader& t, const Case& so_far) {
  t.bind(contact_keys());
  ContactCase c;
  c.where = t.where();
  const std::optional<std::vector<std::string>> parts = t.string_list("parts");
  const std::string how = "give parts = [\"impactor\", \"liver\"] (two different parts)";
  if (!parts) t.fail_missing("parts", "missing required key 'parts'", how);
  if (parts->size() != 2)
    t.fail("parts", "a contact pair needs exactly two parts, got " + std::to_string(parts->size()),
           how + "; add one [[contact]] per pair");
  c.part_a = checked_part(t, "parts", (*parts)[0], so_far);
  c.part_b = checked_part(t, "parts", (*parts)[1], so_far);
  if (c.part_a == c.part_b)
    t.fail("parts", "a part cannot be in contact with itself (self-contact is not supported)", how);
  c.name = t.string("name").value_or(c.part_a + "_" + c.part_b);
  const bool name_ok = std::all_of(c.name.begin(), c.name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
  if (!name_ok)
    t.fail("name", "contact name '" + c.name + "' does not fit in a CSV column name",
           "use letters, digits, '_', '-' and '.' only");
  if (std::optional<TableReader> friction = t.table("friction"))
    c.friction = read_friction(*friction);
  c.penalty_scale = t.number("penalty_scale");
  c.soft = t.flag("soft");
  c.soft_scale = t.number("soft_scale");
  c.separate = t.flag("separate");
  c.initial_penetration = t.choice("initial_penetration", "initial_penetration value") == "move"
                              ? ContactCase::InitialPenetration::move
                              : ContactCase::InitialPenetration::refuse;
  const std::string method = t.choice("method", "contact method");
  c.method = method == "kinematic" ? ContactCase::Method::kinematic
             : method == "tied"    ? ContactCase::Method::tied
                                   : ContactCase::Method::penalty;
  c.stop_on_release = t.choice("released_nodes", "released_nodes value") == "stop";
  t.check_unknown_keys();
  return c;
}

} // namespace blunt
