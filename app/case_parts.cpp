// [[part]]: name, material, formulation, the geometry (block = { ... } or mesh = { ... }) and,
// for parts of a rigid material, rigid = { ... }.
#include "app/case_sections.hpp"
#include "app/dimension_names.hpp"
#include "app/suggest.hpp"

#include <algorithm>
#include <limits>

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

BlockSource read_block(TableReader& b) {
  BlockSource block;
  block.origin = b.vector("origin", dim::length).value_or(Vec3::Zero());
  const std::optional<Vec3> size = b.vector("size", dim::length);
  if (!size)
    b.fail_missing("size", "missing required key 'size'",
                   "add size = [\"100 mm\", \"10 mm\", \"10 mm\"] (edge lengths along x, y, z)");
  for (int i = 0; i < 3; ++i)
    if (!((*size)[i] > 0))
      b.fail("size",
             "every edge length must be positive, got " + format_si((*size)[i], dim::length) +
                 " along " + std::string(1, "xyz"[i]),
             "give three positive lengths, e.g. size = [\"100 mm\", \"10 mm\", \"10 mm\"]");
  block.size = *size;
  const std::optional<std::array<int, 3>> divisions = b.int_triple("divisions");
  if (!divisions)
    b.fail_missing("divisions", "missing required key 'divisions'",
                   "add divisions = [20, 2, 2] (cells along x, y, z; each cell is split into 6 "
                   "tetrahedra)");
  long long cells = 1;
  for (int n : *divisions) {
    if (n < 1)
      b.fail("divisions", "every division count must be at least 1, got " + std::to_string(n),
             "give three whole numbers >= 1, e.g. divisions = [20, 2, 2]");
    cells *= n;
    if (6 * cells > std::numeric_limits<index_t>::max())
      b.fail("divisions", "the block would have more tetrahedra than blunt can index",
             "use fewer divisions");
  }
  block.divisions = *divisions;
  b.check_unknown_keys();
  return block;
}

MeshSource read_mesh(TableReader& m, const std::filesystem::path& case_dir) {
  MeshSource mesh;
  const std::string file = m.required_string("file", "organ.msh");
  std::filesystem::path resolved(file);
  if (resolved.is_relative()) resolved = case_dir / resolved;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec))
    m.fail("file", "mesh file '" + resolved.string() + "' not found",
           "check the name; a relative path is taken from the case file's directory" +
               (case_dir.empty() ? std::string() : " (" + case_dir.string() + ")"));
  mesh.file = resolved.lexically_normal().string();
  mesh.group = m.string("group").value_or("");
  // The length of one file unit: scale = "1 mm" (or 0.001) for a mesh written in millimetres.
  mesh.scale = m.quantity("scale", dim::length).value_or(1.0);
  if (!(mesh.scale > 0))
    m.fail("scale", "scale must be a positive length",
           "give the length of one unit of the file's coordinates, e.g. scale = \"1 mm\" for a "
           "mesh in millimetres (default: 1 m)");
  m.check_unknown_keys();
  return mesh;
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

  std::optional<TableReader> block = t.table("block");
  std::optional<TableReader> mesh = t.table("mesh");
  if (block && mesh)
    t.fail("mesh", "a part takes either block or mesh, not both", "remove one of them");
  if (!block && !mesh)
    t.fail_missing("block", "part '" + p.name + "' has no geometry",
                   "add block = { origin = [0, 0, 0], size = [\"100 mm\", \"10 mm\", \"10 mm\"], "
                   "divisions = [20, 2, 2] } or mesh = { file = \"part.msh\", group = \"name\" }");
  if (block) p.block = read_block(*block);
  if (mesh) p.mesh = read_mesh(*mesh, case_dir);

  const bool rigid = material.law == "rigid";
  if (rigid) {
    if (std::optional<TableReader> r = t.table("rigid")) p.rigid = read_rigid(*r);
  } else if (t.contains("rigid")) {
    t.fail("rigid",
           "rigid = { ... } is only for parts of a rigid material, and material '" + material.name +
               "' has law '" + material.law + "'",
           "remove rigid from this part, or give it a material with law = \"rigid\"");
  }
  t.check_unknown_keys();
  return p;
}

} // namespace blunt
