// [[perfusion]] and [[capsule]]: the candidate effects on a part's boundary, read through their
// declarations (app/case/case_keys_effects.cpp); see docs/effects.md.
//
//   [[perfusion]]
//   name = "liver_blood"
//   part = "liver"
//   pressure = "1.3 kPa"        # p0 at the reference volume
//   bulk_modulus = "200 kPa"    # p = p0 + K (V0 - V) / V0
//
//   [[capsule]]
//   name = "glisson"
//   part = "liver"
//   thickness = "0.02 mm"
//   E = "160 MPa"
//   failure_strain = 0.3
#include "app/case/case_sections.hpp"

#include <algorithm>
#include <cctype>

namespace blunt {
namespace {

std::string column_name(TableReader& t) {
  const std::string name = t.required_string("name", "liver_blood");
  const bool ok = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
  if (!ok)
    t.fail("name", "name '" + name + "' does not fit in a CSV column name",
           "use letters, digits, '_', '-' and '.' only");
  return name;
}

// The part named at `key`, which must exist and be deformable: a rigid body neither deforms
// nor holds a fluid, and has no boundary faces of tetrahedra to carry a membrane.
std::string deformable_part(TableReader& t, const Case& so_far) {
  const std::string name = checked_part(t, "part", t.required_string("part", "liver"), so_far);
  const auto part = std::find_if(so_far.parts.begin(), so_far.parts.end(),
                                 [&](const PartCase& p) { return p.name == name; });
  const auto material =
      std::find_if(so_far.materials.begin(), so_far.materials.end(), [&](const MaterialCase& m) {
        return part != so_far.parts.end() && m.name == part->material;
      });
  if (material != so_far.materials.end() && material->law == "rigid")
    t.fail("part", "part '" + name + "' is rigid (material '" + material->name + "')",
           "name a deformable part: the effect acts on the boundary faces of its tetrahedra");
  return name;
}

} // namespace

PerfusionCase read_perfusion(TableReader& t, const Case& so_far) {
  t.bind(perfusion_keys());
  PerfusionCase p;
  p.where = t.where();
  p.name = column_name(t);
  p.part = deformable_part(t, so_far);
  p.pressure = t.number("pressure");
  p.bulk_modulus = t.number("bulk_modulus");
  t.check_unknown_keys();
  return p;
}

CapsuleCase read_capsule(TableReader& t, const Case& so_far) {
  t.bind(capsule_keys());
  CapsuleCase c;
  c.where = t.where();
  c.name = column_name(t);
  c.part = deformable_part(t, so_far);
  c.thickness = t.number("thickness");
  c.E = t.number("E");
  c.density = t.number("density");
  c.failure_strain = t.optional_number("failure_strain");
  t.check_unknown_keys();
  return c;
}

} // namespace blunt
