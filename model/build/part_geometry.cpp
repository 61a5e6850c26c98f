#include "model/build/part_geometry.hpp"

#include "model/core/error.hpp"
#include "model/io/surface_reader.hpp"
#include "model/mesh/gmsh_tets.hpp"
#include "model/mesh/mesh_estimate.hpp"
#include "model/mesh/shape_mesher.hpp"
#include "model/mesh/surface_check.hpp"
#include "model/mesh/surface_transform.hpp"
#include "model/mesh/volume_mesher.hpp"

#include <cmath>

namespace blunt {
namespace {

// The library's error (which names the surface file or the shape) under the case-file entry
// that asked for it: "case.toml:12: key 'part[1].surface.file': liver.obj: <problem>".
InputError at_case_entry(const InputLocation& entry, const InputError& e) {
  const std::string place =
      e.where().file + (e.where().line > 0 ? ":" + std::to_string(e.where().line) : "");
  return InputError(entry, place.empty() ? e.problem() : place + ": " + e.problem(), e.fix());
}

// The same, under the key beside the entry's that the error names (e.where().key):
// "part[1].shape.kind" becomes "part[1].shape.radius".
InputError at_case_key(const InputLocation& entry, const InputError& e) {
  InputLocation where = entry;
  const std::size_t dot = where.key.rfind('.');
  if (dot != std::string::npos && !e.where().key.empty())
    where.key = where.key.substr(0, dot + 1) + e.where().key;
  return at_case_entry(where, e);
}

} // namespace

TriangleSurface load_surface_part(const PartCase& part, real density) {
  const SurfaceSource& src = *part.surface;
  try {
    check_length_in_range(src.file, "element_size", "the element size", src.element_size);
    TriangleSurface surface = read_surface(src.file, src.scale);
    require_closed_manifold(surface, src.file); // before its enclosed volume means anything
    if (src.mass) scale_to_mass(surface, density, *src.mass, src.file);
    if (src.orient == SurfaceSource::Orient::principal) orient_principal(surface);
    if (src.rotate != Vec3::Zero()) rotate_about_centroid(surface, src.rotate);
    if (src.height_scale != 1 || src.height_exponent != 0) {
      real s = src.height_scale; // with an exponent, both masses are there (checked on reading)
      if (src.height_exponent != 0)
        s *= std::pow(*src.mass / *src.reference_mass, src.height_exponent);
      stretch_about_centroid(surface, Vec3(1 / std::sqrt(s), 1 / std::sqrt(s), s));
    }
    const BoundingBox box = bounding_box(surface.vertices);
    check_length_in_range(src.file, "scale", "the surface's bounding-box diagonal",
                          (box.max - box.min).norm());
    return surface;
  } catch (const InputError& e) {
    throw at_case_key(src.where, e);
  }
}

TetMesh mesh_surface_part(const PartCase& part, real density, const TriangleSurface& surface,
                          SurfaceMeshing& info) {
  const SurfaceSource& src = *part.surface;
  try {
    TetMesh mesh = mesh_volume(surface, src.element_size, src.file); // checks the surface
    info.surface_volume = std::abs(enclosed_solid(surface).volume);
    info.meshed_volume = mesh_volume_of(mesh);
    if (src.mass) scale_to_volume(mesh, *src.mass / density);
    if (src.bottom_center) place_bottom_center(mesh, *src.bottom_center);
    return mesh;
  } catch (const InputError& e) {
    throw at_case_entry(src.where, e);
  }
}

void check_shape_part(const PartCase& part) {
  const ShapeSource& src = *part.shape;
  try {
    check_shape_dimensions(src, shape_kind_name(src));
  } catch (const InputError& e) {
    throw at_case_key(src.where, e);
  }
}

TetMesh mesh_shape_part(const PartCase& part) {
  check_shape_part(part);
  const ShapeSource& src = *part.shape;
  const std::string name = shape_kind_name(src);
  try {
    if (const auto* c = std::get_if<CylinderShape>(&src.shape))
      return mesh_cylinder(*c, src.element_size, name);
    if (const auto* b = std::get_if<BoxShape>(&src.shape))
      return mesh_box(*b, src.element_size, name);
    if (const auto* s = std::get_if<SphereShape>(&src.shape))
      return mesh_sphere(*s, src.element_size, name);
    return mesh_fist(std::get<FistShape>(src.shape), src.element_size, name);
  } catch (const InputError& e) {
    throw at_case_entry(src.where, e);
  }
}

} // namespace blunt
