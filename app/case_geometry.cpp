// The geometry of a [[part]]: exactly one of block = { ... } (a generated box), mesh = { ... } (a
// Gmsh .msh file), surface = { ... } (a closed triangle surface meshed by blunt) and
// shape = { ... } (a built-in cylinder, plate or fist). What can be checked without reading the
// files or meshing is checked here, so the error names the key; the rest is checked when the
// model is built.
#include "app/case_sections.hpp"
#include "app/dimension_names.hpp"
#include "app/suggest.hpp"

#include <array>
#include <limits>

namespace blunt {
namespace {

constexpr std::array<std::string_view, 4> kSources{"block", "mesh", "surface", "shape"};

// Built-in fist: a round-number assumption for an adult male clenched fist (9 cm across the
// knuckles, 10 cm high, 8 cm from the knuckle face back), not a measured anthropometric
// figure; the edges are rounded at 2 cm. Only its surface meets the target, so for a rigid fist
// the coarse 10 mm element keeps the tetrahedra few (a few thousand).
const Vec3 kFistSize{0.090, 0.100, 0.080};
constexpr real kFistEdgeRadius = 0.020;
constexpr real kFistElementSize = 0.010;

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

real file_scale(TableReader& t) {
  // The length of one file unit: scale = "1 mm" (or 0.001) for a file written in millimetres.
  const real scale = t.quantity("scale", dim::length).value_or(1.0);
  if (!(scale > 0))
    t.fail("scale", "scale must be a positive length",
           "give the length of one unit of the file's coordinates, e.g. scale = \"1 mm\" for a "
           "file in millimetres (default: 1 m)");
  return scale;
}

// A length that must be positive; `fallback` when absent, an error when absent without one.
real positive_length(TableReader& t, std::string_view key, std::optional<real> fallback,
                     const std::string& meaning, std::string_view example) {
  const std::optional<double> value = t.quantity(key, dim::length);
  const std::string fix = "give " + meaning + ", e.g. " + std::string(key) + " = " +
                          std::string(example) + " (plain numbers are in m)";
  if (!value) {
    if (fallback) return *fallback;
    t.fail_missing(key, "missing required key '" + std::string(key) + "'", "add it: " + fix);
  }
  if (!(*value > 0))
    t.fail(key,
           std::string(key) + " must be a positive length, got " + format_si(*value, dim::length),
           fix);
  return *value;
}

Vec3 positive_lengths(TableReader& t, std::string_view key, std::optional<Vec3> fallback,
                      const std::string& meaning, std::string_view example) {
  const std::optional<Vec3> value = t.vector(key, dim::length);
  const std::string fix = "give " + meaning + ", e.g. " + std::string(key) + " = " +
                          std::string(example) + " (plain numbers are in m)";
  if (!value) {
    if (fallback) return *fallback;
    t.fail_missing(key, "missing required key '" + std::string(key) + "'", "add it: " + fix);
  }
  for (int i = 0; i < 3; ++i)
    if (!((*value)[i] > 0))
      t.fail(key,
             "every component must be a positive length, got " +
                 format_si((*value)[i], dim::length) + " for component " + "xyz"[i],
             fix);
  return *value;
}

// A direction, normalized (its length does not matter).
Vec3 direction(TableReader& t, std::string_view key, const Vec3& fallback, const std::string& fix) {
  const Vec3 v = t.vector(key, dim::none).value_or(fallback);
  if (!(v.norm() > 0)) t.fail(key, std::string(key) + " must not be the zero vector", fix);
  return v.normalized();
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
  mesh.file = resolve_file(m, case_dir, "mesh file", "organ.msh");
  mesh.group = m.string("group").value_or("");
  mesh.scale = file_scale(m);
  m.check_unknown_keys();
  return mesh;
}

SurfaceSource read_surface(TableReader& s, const std::filesystem::path& case_dir) {
  SurfaceSource surface;
  surface.where = s.where("file");
  surface.file = resolve_file(s, case_dir, "surface file", "liver.stl");
  surface.scale = file_scale(s);
  surface.element_size =
      positive_length(s, "element_size", std::nullopt,
                      "the edge length of the tetrahedra in final (scaled) metres", "\"8 mm\"");
  if (const std::optional<double> mass = s.quantity("mass", dim::mass)) {
    if (!(*mass > 0))
      s.fail("mass", "mass must be positive, got " + format_si(*mass, dim::mass),
             "give the organ's mass, e.g. mass = \"1.588 kg\", or leave mass out to keep the "
             "file's size");
    surface.mass = *mass;
  }
  try {
    surface.rotate = s.vector("rotate", dim::angle).value_or(Vec3::Zero());
  } catch (const InputError& e) { // the reader's fix speaks of dimensionless numbers
    throw InputError(e.where(), e.problem(),
                     "give three angles, about x, then y, then z, e.g. rotate = [\"90 deg\", 0, "
                     "\"-30 deg\"] (plain numbers are radians)");
  }
  surface.bottom_center = s.vector("bottom_center", dim::length);
  s.check_unknown_keys();
  return surface;
}

ShapeSource read_shape(TableReader& s) {
  ShapeSource out;
  out.where = s.where("kind");
  const std::string kind = s.required_string("kind", "cylinder");
  if (kind == "cylinder") {
    CylinderShape c;
    c.base_center = s.vector("base_center", dim::length).value_or(Vec3::Zero());
    c.axis = direction(s, "axis", Vec3::UnitZ(),
                       "give the direction from the base to the top, e.g. axis = [0, 0, 1]");
    c.radius = positive_length(s, "radius", std::nullopt, "the radius", "\"60 mm\"");
    c.height = positive_length(s, "height", std::nullopt, "the length along the axis", "\"50 mm\"");
    out.shape = c;
    out.element_size = positive_length(s, "element_size", std::nullopt,
                                       "the edge length of the tetrahedra", "\"10 mm\"");
  } else if (kind == "plate") {
    BoxShape b;
    b.center = s.vector("center", dim::length).value_or(Vec3::Zero());
    b.size = positive_lengths(s, "size", std::nullopt, "the edge lengths along x, y and z",
                              "[\"150 mm\", \"150 mm\", \"10 mm\"]");
    out.shape = b;
    out.element_size = positive_length(s, "element_size", std::nullopt,
                                       "the edge length of the tetrahedra", "\"10 mm\"");
  } else if (kind == "fist") {
    FistShape f;
    f.center = s.vector("center", dim::length).value_or(Vec3::Zero());
    f.size = positive_lengths(s, "size", kFistSize,
                              "width across the knuckles, height and depth (default 90, 100 and "
                              "80 mm)",
                              "[\"90 mm\", \"100 mm\", \"80 mm\"]");
    f.edge_radius = positive_length(s, "edge_radius", kFistEdgeRadius,
                                    "the radius of the rounded edges (default 20 mm)", "\"20 mm\"");
    if (!(2 * f.edge_radius < f.size.minCoeff()))
      s.fail("edge_radius",
             "edge_radius " + format_si(f.edge_radius, dim::length) +
                 " does not fit: it must be below half the smallest of width, height and depth (" +
                 format_si(f.size.minCoeff() / 2, dim::length) + ")",
             "use a smaller edge_radius or a larger size");
    f.facing = direction(s, "facing", -Vec3::UnitX(),
                         "give the outward normal of the knuckle face, e.g. facing = [-1, 0, 0] "
                         "for a fist that strikes towards -x");
    out.shape = f;
    out.element_size =
        positive_length(s, "element_size", kFistElementSize,
                        "the edge length of the tetrahedra (default 10 mm)", "\"10 mm\"");
  } else if (kind == "sphere") {
    SphereShape b;
    b.center = s.vector("center", dim::length).value_or(Vec3::Zero());
    b.radius = positive_length(s, "radius", std::nullopt, "the radius", "\"50 mm\"");
    out.shape = b;
    out.element_size = positive_length(s, "element_size", std::nullopt,
                                       "the edge length of the tetrahedra", "\"5 mm\"");
  } else {
    const std::string suggestion = closest_match(kind, {"cylinder", "plate", "fist", "sphere"});
    s.fail("kind", "unknown shape kind '" + kind + "'",
           (suggestion.empty() ? "" : "did you mean '" + suggestion + "'? ") +
               "known kinds: cylinder (base_center, axis, radius, height), plate (center, size), "
               "fist (center, size, edge_radius, facing), sphere (center, radius); each takes "
               "element_size. For another "
               "solid, mesh it elsewhere and give surface = { file = ... }");
  }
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
