// [[part]]: name, material, formulation, the geometry (block, mesh, surface or shape: see
// case_geometry.cpp) and, for parts of a rigid material, rigid = { ... }; read through their
// declarations (app/case/case_keys_parts.cpp).
#include "app/case/case_sections.hpp"
#include "app/case/suggest.hpp"

namespace blunt {
namespace {

const MaterialCase* find_material(const Case& c, const std::string& name) {
  for (const MaterialCase& m : c.materials)
    if (m.name == name) return &m;
  return nullptr;
}

const MaterialCase& resolve_material(TableReader& t, const Case& c) {
  const std::string name = t.required_string("material", "steel");
  if (const MaterialCase* m = find_material(c, name)) return *m;
  std::vector<std::string> names;
  std::string list;
  for (const MaterialCase& m : c.materials) {
    names.push_back(m.name);
    list += (list.empty() ? "'" : ", '") + m.name + "'";
  }
  const std::string suggestion = closest_match(name, names);
  t.fail("material", "unknown material '" + name + "'",
         (suggestion.empty() ? "" : "did you mean '" + suggestion + "'? ") +
             "materials defined in this file: " + list + "; or add a [[material]] with name = \"" +
             name + "\"");
}

Formulation read_formulation(TableReader& t) {
  return t.choice("formulation", "formulation") == "tet4_anp" ? Formulation::tet4_anp
                                                              : Formulation::tet4;
}

RigidStopCase read_stop(TableReader& t, const Case& so_far) {
  t.bind(stop_keys());
  RigidStopCase stop;
  stop.where = t.where();
  stop.travel = t.optional_number("travel");
  stop.compression = t.optional_number("compression");
  stop.direction = t.optional_vec("direction");
  if (stop.travel.has_value() == stop.compression.has_value())
    t.fail(stop.travel ? "compression" : "travel",
           "a stop needs exactly one of travel and compression",
           "give travel = \"30 mm\", or compression = 0.3 with of = \"<the struck part>\"");
  if (stop.compression)
    stop.of = checked_part(t, "of", t.required_string("of", "liver"), so_far);
  else if (t.contains("of"))
    t.fail("of",
           "of sets the height that compression is a fraction of, and there is no "
           "compression here",
           "remove of, or give compression instead of travel");
  if (stop.direction && !(stop.direction->norm() > 0))
    t.fail("direction", "the stop's direction is zero", "give a direction such as [0, 0, -1]");
  t.check_unknown_keys();
  return stop;
}

RigidCase read_rigid(TableReader& r, const Case& so_far) {
  r.bind(rigid_keys());
  RigidCase rigid;
  rigid.mass = r.optional_number("mass");
  rigid.velocity = r.vec("velocity");
  rigid.angular_velocity = r.vec("angular_velocity");
  rigid.center = r.optional_vec("center");
  rigid.inertia = r.optional_vec("inertia");
  rigid.free_translation = r.flags("free_translation");
  rigid.free_rotation = r.flags("free_rotation");
  if (std::optional<TableReader> stop = r.table("stop")) rigid.stop = read_stop(*stop, so_far);
  r.check_unknown_keys();
  return rigid;
}

PlacementCase read_place(TableReader& place, const Case& so_far) {
  place.bind(place_keys());
  PlacementCase pl;
  pl.where = place.where();
  pl.above = checked_part(place, "above", place.required_string("above", "liver"), so_far);
  pl.gap = place.number("gap");
  place.check_unknown_keys();
  return pl;
}

} // namespace

PartCase read_part(TableReader& t, const Case& so_far, const std::filesystem::path& case_dir) {
  t.bind(part_keys());
  PartCase p;
  p.where = t.where();
  p.name = t.required_string("name", "bar");
  const MaterialCase& material = resolve_material(t, so_far);
  p.material = material.name;
  p.formulation = read_formulation(t);

  read_geometry(t, p, case_dir);

  const bool rigid = material.law == "rigid";
  if (rigid) {
    if (std::optional<TableReader> r = t.table("rigid")) p.rigid = read_rigid(*r, so_far);
  } else if (t.contains("rigid")) {
    t.fail("rigid",
           "rigid = { ... } is only for parts of a rigid material, and material '" + material.name +
               "' has law '" + material.law + "'",
           "remove rigid from this part, or give it a material with law = \"rigid\"");
  }
  if (std::optional<TableReader> place = t.table("place")) p.place = read_place(*place, so_far);
  t.check_unknown_keys();
  return p;
}

} // namespace blunt
