// [[contact]]: penalty contact between the surfaces of two parts, with optional Coulomb friction.
//
//   [[contact]]
//   name = "plate_liver"
//   parts = ["plate", "liver"]
//   friction = { static = 0.5, dynamic = 0.4, decay = "0 s/m" }   # leave out: frictionless
//   penalty_scale = 0.1        # LS-DYNA SLSFAC
//   soft = true                # LS-DYNA SOFT=1, with soft_scale = 0.1 (SOFSCL)
//   initial_penetration = "refuse"   # or "move"
#include "app/case_sections.hpp"

#include <algorithm>
#include <cctype>

namespace blunt {
namespace {

constexpr Dimension slowness{-1, 0, 1}; // s/m, the unit of the friction decay constant

real coefficient(TableReader& f, std::string_view key, real fallback) {
  const real mu = f.quantity(key, dim::none).value_or(fallback);
  if (!(mu >= 0) || mu > 10)
    f.fail(key, "friction coefficient must lie in [0, 10]",
           "give a number such as 0.5 (dry tissue on steel is about 0.3 to 0.6)");
  return mu;
}

FrictionCase read_friction(TableReader& f) {
  FrictionCase fc;
  if (!f.contains("static") && !f.contains("dynamic"))
    f.fail_missing("static", "friction without a coefficient",
                   "give friction = { static = 0.5, dynamic = 0.4 } (dynamic defaults to static), "
                   "or leave friction out for frictionless sliding");
  fc.static_coefficient = coefficient(f, "static", 0);
  fc.dynamic_coefficient = coefficient(f, "dynamic", fc.static_coefficient);
  if (!f.contains("static")) fc.static_coefficient = fc.dynamic_coefficient;
  fc.decay = f.quantity("decay", slowness).value_or(0.0);
  if (!(fc.decay >= 0))
    f.fail("decay", "decay must not be negative",
           "give the exponential decay constant of the friction coefficient with sliding speed, "
           "e.g. decay = \"10 s/m\" (LS-DYNA DC), or 0");
  f.check_unknown_keys();
  return fc;
}

} // namespace

ContactCase read_contact(TableReader& t, const Case& so_far) {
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

  c.penalty_scale = t.quantity("penalty_scale", dim::none).value_or(c.penalty_scale);
  if (!(c.penalty_scale > 0) || c.penalty_scale > 10)
    t.fail("penalty_scale", "penalty_scale must lie in (0, 10]",
           "the default 0.1 (as LS-DYNA's SLSFAC) suits most pairs; raise it if penetration is "
           "visible, lower it if the contact rings");
  c.soft = t.boolean("soft").value_or(false);
  c.soft_scale = t.quantity("soft_scale", dim::none).value_or(c.soft_scale);
  if (!(c.soft_scale > 0) || c.soft_scale > 1)
    t.fail("soft_scale", "soft_scale must lie in (0, 1]",
           "the default 0.1 (as LS-DYNA's SOFSCL) is stable; values near 1 are not");
  const std::string initial = t.string("initial_penetration").value_or("refuse");
  if (initial == "refuse")
    c.initial_penetration = ContactCase::InitialPenetration::refuse;
  else if (initial == "move")
    c.initial_penetration = ContactCase::InitialPenetration::move;
  else
    t.fail("initial_penetration", "unknown value '" + initial + "'",
           "use \"refuse\" (stop with the parts and depth) or \"move\" (push the penetrating "
           "nodes of deformable parts back onto the other surface before the run)");
  t.check_unknown_keys();
  return c;
}

} // namespace blunt
