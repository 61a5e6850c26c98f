#include "model/mesh/mesh_estimate.hpp"

#include "model/mesh/shape_mesher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

namespace blunt {
namespace {

// Tetrahedra per regular tetrahedron of the volume, measured on Gmsh 4.8 Delaunay meshes
// (Mesh.MeshSizeMin = Max = h) of blunt's shapes; actual / (volume / (h^3 / (6 sqrt 2))):
//   sphere r 50 mm:               h 10 mm 0.61, 5 mm 0.57, 3 mm 0.55
//   plate 150 x 150 x 10 mm:      h 10 mm 0.98, 5 mm 0.68, 2.5 mm 0.57
//   cylinder r 60, height 50 mm:  h 10 mm 0.62, 5 mm 0.56
//   fist (default size):          h 10 mm 0.69, 5 mm 0.56
//   liver surface (HL1, 1.588 kg): h 12 mm 0.69, 6 mm 0.61, 4 mm 0.56, 3 mm 0.55
// Gmsh's edges come out somewhat longer than h. The ratio falls to about 0.55 on fine meshes,
// the ones a limit is for; coarse ones (few elements across, where the surface's triangles
// dominate) hold more, up to 1 for a plate one element thick, but they are small. 0.6 errs
// towards refusing a little early on fine meshes.
constexpr double kGmshTetsPerRegularTet = 0.6;

std::string metres(real value) {
  std::ostringstream s;
  s.precision(4);
  s << value << " m";
  return s.str();
}

} // namespace

double estimated_gmsh_tets(real volume, real element_size) {
  const double regular_tet = std::pow(element_size, 3) / (6 * std::numbers::sqrt2);
  return kGmshTetsPerRegularTet * volume / regular_tet;
}

double block_tets(const BlockSource& block) {
  return 6.0 * block.divisions[0] * block.divisions[1] * block.divisions[2];
}

real shape_volume(const ShapeSource& shape) {
  if (const auto* c = std::get_if<CylinderShape>(&shape.shape))
    return std::numbers::pi * c->radius * c->radius * c->height;
  if (const auto* b = std::get_if<BoxShape>(&shape.shape)) return b->size.prod();
  if (const auto* s = std::get_if<SphereShape>(&shape.shape))
    return 4.0 / 3.0 * std::numbers::pi * std::pow(s->radius, 3);
  const FistShape& f = std::get<FistShape>(shape.shape);
  return rounded_box_volume(f.size, f.edge_radius);
}

void check_length_in_range(const std::string& source, const std::string& key,
                           const std::string& what, real value) {
  if (std::isfinite(value) && value >= kSmallestLength && value <= kLargestLength) return;
  throw InputError({source, 0, key},
                   what + " is " + metres(value) + ", outside what blunt meshes (" +
                       metres(kSmallestLength) + " to " + metres(kLargestLength) + ")",
                   "check the unit (\"mm\" or \"m\") and the number; a blunt-impact model is "
                   "measured in millimetres to metres");
}

// Gmsh 4.8's initial Delaunay triangulation of the boundary points slows down badly on an
// elongated solid: a 10 mm x 100 m x 10 mm plate at 5 mm (an estimated 400k tetrahedra) was
// still there after 3 minutes. An impactor or a tissue part is far from this.
constexpr real kLargestAspectRatio = 1000;

void check_aspect_ratio(const std::string& source, const std::string& key,
                        const std::vector<real>& dimensions) {
  const auto [shortest, longest] = std::minmax_element(dimensions.begin(), dimensions.end());
  if (*longest <= kLargestAspectRatio * *shortest) return;
  throw InputError({source, 0, key},
                   "the shape is " + metres(*longest) + " long and " + metres(*shortest) +
                       " across, more elongated than the 1000:1 blunt meshes through Gmsh",
                   "check the units of the dimensions; model a long bar as a block = { ... }");
}

void check_shape_dimensions(const ShapeSource& shape, const std::string& source) {
  check_length_in_range(source, "element_size", "the element size", shape.element_size);
  if (const auto* c = std::get_if<CylinderShape>(&shape.shape)) {
    check_length_in_range(source, "radius", "the radius", c->radius);
    check_length_in_range(source, "height", "the height", c->height);
    check_aspect_ratio(source, "height", {2 * c->radius, c->height});
  } else if (const auto* b = std::get_if<BoxShape>(&shape.shape)) {
    const char* names[3] = {"the size along x", "the size along y", "the size along z"};
    for (int i = 0; i < 3; ++i)
      check_length_in_range(source, "size", names[i], b->size[i]);
    check_aspect_ratio(source, "size", {b->size.x(), b->size.y(), b->size.z()});
  } else if (const auto* s = std::get_if<SphereShape>(&shape.shape)) {
    check_length_in_range(source, "radius", "the radius", s->radius);
  } else {
    const FistShape& f = std::get<FistShape>(shape.shape);
    const char* names[3] = {"the width", "the height", "the depth"};
    for (int i = 0; i < 3; ++i)
      check_length_in_range(source, "size", names[i], f.size[i]);
    check_length_in_range(source, "edge_radius", "the edge radius", f.edge_radius);
    check_aspect_ratio(source, "size", {f.size.x(), f.size.y(), f.size.z()});
  }
}

} // namespace blunt
