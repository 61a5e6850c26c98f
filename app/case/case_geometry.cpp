// The geometry of a [[part]]: exactly one of block = { ... } (a generated box), mesh = { ... } (a
// Gmsh .msh file), surface = { ... } (a closed triangle surface meshed by blunt) and
// shape = { ... } (a built-in cylinder, plate or fist). What can be checked without reading the
// files or meshing is checked here, so the error names the key; the rest is checked when the
// model is built.
#include "app/case/case_sections.hpp"
#include "app/case/dimension_names.hpp"
#include "app/case/suggest.hpp"

#include <array>
#include <limits>

namespace blunt {
namespace {

constexpr std::array<std::string_view, 4> kSources{"block", "mesh", "surface", "shape"};

std::string resolve_file(TableReader& t, const std::filesystem::path& case_dir,
                         const std::string& what, std::string_view example) {
  const std::string file = t.required_string("file", example);
  std::filesystem::path resolved(file);
  if (resolved.is_relative()) resolved = case_dir / resolved;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec))
    t.fail("file", what + " '" + resolved.string() + "' not found",
           "check the name; a relative path is taken from the case file's directory" +
               (case_dir.empty() ? std::string() : " (" + case_dir.string() + ")"));
  return resolved.lexically_normal().string();
}

// A direction, normalized (its length does not matter).
Vec3 direction(TableReader& t, std::string_view key, const std::string& fix) {
  const Vec3 v = t.vec(key);
  if (!(v.norm() > 0)) t.fail(key, std::string(key) + " must not be the zero vector", fix);
  return v.normalized();
}

BlockSource read_block(TableReader& b) {
  b.bind(block_keys());
  BlockSource block;
  block.origin = b.vec("origin");
  block.size = b.vec("size");
  block.divisions = b.whole3("divisions");
  long long cells = 1;
  for (int n : block.divisions) {
    cells *= n;
    if (6 * cells > std::numeric_limits<index_t>::max())
      b.fail("divisions", "the block would have more tetrahedra than blunt can index",
             "use fewer divisions");
  }
  b.check_unknown_keys();
  return block;
}

MeshSource read_mesh(TableReader& m, const std::filesystem::path& case_dir) {
  m.bind(mesh_keys());
  MeshSource mesh;
  mesh.file = resolve_file(m, case_dir, "mesh file", "organ.msh");
  mesh.group = m.string("group").value_or("");
  mesh.scale = m.number("scale");
  m.check_unknown_keys();
  return mesh;
}

SurfaceSource read_surface(TableReader& s, const std::filesystem::path& case_dir) {
  s.bind(surface_keys());
  SurfaceSource surface;
  surface.where = s.where("file");
  surface.file = resolve_file(s, case_dir, "surface file", "liver.stl");
  surface.scale = s.number("scale");
  surface.element_size = s.number("element_size");
  surface.mass = s.optional_number("mass");
  if (s.choice("orient", "surface orientation") == "principal")
    surface.orient = SurfaceSource::Orient::principal;
  try {
    surface.rotate = s.vec("rotate");
  } catch (const InputError& e) { // the reader's fix speaks of dimensionless numbers
    throw InputError(e.where(), e.problem(),
                     "give three angles, about x, then y, then z, e.g. rotate = [\"90 deg\", 0, "
                     "\"-30 deg\"] (plain numbers are radians)");
  }
  surface.bottom_center = s.optional_vec("bottom_center");
  surface.height_scale = s.number("height_scale");
  surface.height_exponent = s.number("height_exponent");
  surface.reference_mass = s.optional_number("reference_mass");
  if (surface.height_exponent != 0 && !(surface.mass && surface.reference_mass))
    s.fail("height_exponent", "a height_exponent needs both mass and reference_mass",
           "give mass = \"73 g\" and reference_mass = \"60 g\" (the mass at which the shape "
           "is the file's), or set height_exponent = 0");
  s.check_unknown_keys();
  return surface;
}

// The kind's own keys: each shape declares its own (app/case/case_keys_parts.cpp).
ShapeSource read_shape(TableReader& s) {
  ShapeSource out;
  out.where = s.where("kind");
  const std::string kind = s.required_string("kind", "cylinder");
  if (shape_keys(kind).empty()) {
    std::vector<std::string> kinds;
    for (std::string_view k : shape_kinds())
      kinds.emplace_back(k);
    const std::string suggestion = closest_match(kind, kinds);
    s.fail("kind", "unknown shape kind '" + kind + "'",
           (suggestion.empty() ? "" : "did you mean '" + suggestion + "'? ") +
               "known kinds: cylinder (base_center, axis, radius, height), plate (center, size), "
               "fist (center, size, edge_radius, facing), sphere (center, radius); each takes "
               "element_size (`blunt help part` lists them). For another "
               "solid, mesh it elsewhere and give surface = { file = ... }");
  }
  s.bind(shape_keys(kind));
  if (kind == "cylinder") {
    CylinderShape c;
    c.base_center = s.vec("base_center");
    c.axis =
        direction(s, "axis", "give the direction from the base to the top, e.g. axis = [0, 0, 1]");
    c.radius = s.number("radius");
    c.height = s.number("height");
    c.edge_radius = s.number("edge_radius");
    if (!(c.edge_radius < std::min(c.radius, c.height)))
      s.fail("edge_radius",
             "edge_radius " + format_si(c.edge_radius, dim::length) +
                 " does not fit: it must be below both the radius and the height (" +
                 format_si(std::min(c.radius, c.height), dim::length) + ")",
             "use a smaller edge_radius");
    out.shape = c;
  } else if (kind == "plate") {
    BoxShape b;
    b.center = s.vec("center");
    b.size = s.vec("size");
    out.shape = b;
  } else if (kind == "fist") {
    FistShape f;
    f.center = s.vec("center");
    f.size = s.vec("size");
    f.edge_radius = s.number("edge_radius");
    if (!(2 * f.edge_radius < f.size.minCoeff()))
      s.fail("edge_radius",
             "edge_radius " + format_si(f.edge_radius, dim::length) +
                 " does not fit: it must be below half the smallest of width, height and depth (" +
                 format_si(f.size.minCoeff() / 2, dim::length) + ")",
             "use a smaller edge_radius or a larger size");
    f.facing = direction(s, "facing",
                         "give the outward normal of the knuckle face, e.g. facing = [-1, 0, 0] "
                         "for a fist that strikes towards -x");
    out.shape = f;
  } else {
    SphereShape b;
    b.center = s.vec("center");
    b.radius = s.number("radius");
    out.shape = b;
  }
  out.element_size = s.number("element_size");
  s.check_unknown_keys();
  return out;
}

} // namespace

void read_geometry(TableReader& t, PartCase& p, const std::filesystem::path& case_dir) {
  std::vector<std::string_view> given;
  for (std::string_view key : kSources)
    if (t.contains(key)) given.push_back(key);
  if (given.size() > 1)
    t.fail(given[1],
           "a part takes exactly one geometry (block, mesh, surface or shape), and part '" +
               p.name + "' has both " + std::string(given[0]) + " and " + std::string(given[1]),
           "keep one of them; put a second solid in a [[part]] of its own");
  if (given.empty()) {
    t.fail_missing("block", "part '" + p.name + "' has no geometry",
                   "add one of block = { origin = [0, 0, 0], size = [\"100 mm\", \"10 mm\", "
                   "\"10 mm\"], divisions = [20, 2, 2] }, mesh = { file = \"part.msh\" }, "
                   "surface = { file = \"organ.stl\", scale = \"1 mm\", element_size = \"8 mm\" } "
                   "or shape = { kind = \"cylinder\", radius = \"60 mm\", height = \"50 mm\", "
                   "element_size = \"10 mm\" }");
  }
  if (std::optional<TableReader> block = t.table("block")) p.block = read_block(*block);
  if (std::optional<TableReader> mesh = t.table("mesh")) p.mesh = read_mesh(*mesh, case_dir);
  if (std::optional<TableReader> surface = t.table("surface"))
    p.surface = read_surface(*surface, case_dir);
  if (std::optional<TableReader> shape = t.table("shape")) p.shape = read_shape(*shape);
}

} // namespace blunt
