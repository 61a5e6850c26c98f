// [[part]]: name, material, formulation, the geometry (block, mesh, surface or shape: see
// case_geometry.cpp) and, for parts of a rigid material, rigid = { ... }.
#include "app/case_sections.hpp"
#include "app/suggest.hpp"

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
  const std::string f = t.string("formulation").value_or("tet4");
  if (f == "tet4") return Formulation::tet4;
  if (f == "tet4_anp") return Formulation::tet4_anp;
  t.fail("formulation", "unknown formulation '" + f + "'",
         "use \"tet4\" (linear tetrahedron) or \"tet4_anp\" (averaged nodal pressure, free of "
         "volumetric locking; use it for nearly incompressible tissue, nu >= 0.45)");
}

void check_positive_components(TableReader& r, std::string_view key, const Vec3& v) {
  for (int i = 0; i < 3; ++i)
    if (!(v[i] > 0))
      r.fail(key, "component " + std::string(1, "xyz"[i]) + " must be positive",
             "give three positive principal moments of inertia, e.g. " + std::string(key) +
                 " = [\"0.001 kg*m^2\", \"0.001 kg*m^2\", \"0.002 kg*m^2\"], or leave " +
                 std::string(key) + " out to compute them from the mesh");
}

RigidCase read_rigid(TableReader& r) {
  RigidCase rigid;
  if (std::optional<double> mass = r.quantity("mass", dim::mass)) {
    if (!(*mass > 0))
      r.fail("mass", "mass must be positive",
             "give the impactor's mass, e.g. mass = \"489.393 g\", or leave it out to compute it "
             "from density and volume");
    rigid.mass = *mass;
  }
  rigid.velocity = r.vector("velocity", dim::velocity).value_or(Vec3::Zero());
  rigid.angular_velocity =
      r.vector("angular_velocity", dim::angular_velocity).value_or(Vec3::Zero());
  rigid.center = r.vector("center", dim::length);
  rigid.inertia = r.vector("inertia", dim::inertia);
  if (rigid.inertia) check_positive_components(r, "inertia", *rigid.inertia);
  rigid.free_translation = r.bool_triple("free_translation").value_or(rigid.free_translation);
  rigid.free_rotation = r.bool_triple("free_rotation").value_or(rigid.free_rotation);
  r.check_unknown_keys();
  return rigid;
}

} // namespace

PartCase read_part(TableReader& t, const Case& so_far, const std::filesystem::path& case_dir) {
  PartCase p;
  p.where = t.where();
  p.name = t.required_string("name", "bar");
  const MaterialCase& material = resolve_material(t, so_far);
  p.material = material.name;
  p.formulation = read_formulation(t);

  read_geometry(t, p, case_dir);

  const bool rigid = material.law == "rigid";
  if (rigid) {
    if (std::optional<TableReader> r = t.table("rigid")) p.rigid = read_rigid(*r);
  } else if (t.contains("rigid")) {
    t.fail("rigid",
           "rigid = { ... } is only for parts of a rigid material, and material '" + material.name +
               "' has law '" + material.law + "'",
           "remove rigid from this part, or give it a material with law = \"rigid\"");
  }
  if (std::optional<TableReader> place = t.table("place")) {
    PlacementCase pl;
    pl.where = place->where();
    pl.above = checked_part(*place, "above", place->required_string("above", "liver"), so_far);
    pl.gap = place->quantity("gap", dim::length).value_or(0.0);
    if (!(pl.gap >= 0))
      place->fail("gap", "gap must not be negative",
                  "give the clearance above the other part, e.g. gap = \"0.5 mm\"");
    place->check_unknown_keys();
    p.place = pl;
  }
  t.check_unknown_keys();
  return p;
}

} // namespace blunt
