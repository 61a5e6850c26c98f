// OpenCASCADE solids through Gmsh: build the solid in its own frame, mesh it with the same
// options as an organ surface (Delaunay, edges of about the element size), read the tetrahedra
// back and place them in the world.
#include "model/mesh/shape_mesher.hpp"

#include "model/core/error.hpp"
#include "model/io/gmsh_session.hpp"
#include "model/mesh/gmsh_tets.hpp"

#include <cmath>
#include <functional>
#include <gmsh.h>
#include <numbers>
#include <sstream>

namespace blunt {
namespace {

// The tetrahedra must fill at least this fraction of the exact volume; less means the element
// size is so coarse that the faceting eats the shape.
constexpr real kMinVolumeFraction = 0.9;
// A facing this close to vertical (cos 1 degree) takes the world y axis as the fist's height.
const real kVerticalCosine = std::cos(std::numbers::pi / 180);

[[noreturn]] void fail(const std::string& source, const std::string& what, const std::string& fix) {
  throw InputError({source, 0, ""}, what, fix);
}

std::string text(real value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

void require_positive(const std::string& source, const std::string& name, real value) {
  if (!(std::isfinite(value) && value > 0))
    fail(source, name + " must be a positive number, got " + text(value),
         "give a positive length in metres");
}

Vec3 unit_direction(const std::string& source, const std::string& name, const Vec3& v) {
  const real n = v.norm();
  if (!(std::isfinite(n) && n > 0))
    fail(source, name + " must be a non-zero direction", "give a direction such as [0, 0, 1]");
  return v / n;
}

// Columns: the world directions of the local x, y and z axes (a rotation).
struct Placement {
  Mat3 axes = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
};

// Builds the solid with `build` (OpenCASCADE calls, before synchronize), meshes it and places
// its nodes; checks the tetrahedra against `exact_volume`.
TetMesh mesh_solid(const std::function<void()>& build, real element_size,
                   const Placement& placement, real exact_volume, const std::string& source) {
  require_positive(source, "element size", element_size);
  TetMesh mesh;
  {
    GmshSession session; // serializes with every other Gmsh user in blunt
    try {
      gmsh::model::add("blunt_shape");
      build();
      gmsh::model::occ::synchronize();
      set_tet_mesh_options(element_size, TetAlgorithm::Delaunay);
      generate_tet_mesh();
      mesh = extract_tets(source);
    } catch (const std::string& gmsh_error) {
      fail(source, "Gmsh cannot build or mesh the shape: " + gmsh_error_text(gmsh_error),
           "check the dimensions; try a smaller element size");
    }
  }
  for (Vec3& p : mesh.nodes)
    p = placement.origin + placement.axes * p;
  const real volume = mesh_volume_of(mesh);
  if (volume < kMinVolumeFraction * exact_volume)
    fail(source,
         "the tetrahedra fill " + text(volume) + " m^3 of the shape's " + text(exact_volume) +
             " m^3 (element size " + text(element_size) + " m)",
         "use an element size well below the shape's smallest radius or thickness");
  return mesh;
}

// A rotation taking the local z axis to `axis` (unit).
Mat3 frame_along(const Vec3& axis) {
  // Start from the world axis least aligned with `axis`, so the cross product is well formed.
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Vec3 e1 = Vec3::Unit(least).cross(axis).normalized();
  Mat3 R;
  R << e1, axis.cross(e1), axis;
  return R;
}

} // namespace

real rounded_box_volume(const Vec3& size, real r) {
  const Vec3 core = size.array() - 2 * r;
  const real faces = core.x() * core.y() + core.y() * core.z() + core.x() * core.z();
  return core.prod() + 2 * r * faces + std::numbers::pi * r * r * core.sum() +
         4.0 / 3.0 * std::numbers::pi * r * r * r;
}

real edge_rounded_cylinder_volume(real radius, real height, real r) {
  // The fillet removes the corner of the (rho, z) section between the square of side r and its
  // quarter circle: area r^2 (1 - pi/4), centroid (10 - 3 pi) / (12 - 3 pi) r in from the
  // corner along each side; Pappus revolves it about the axis.
  const real pi = std::numbers::pi;
  const real removed_area = r * r * (1 - pi / 4);
  const real centroid_radius = radius - (10 - 3 * pi) / (12 - 3 * pi) * r;
  return pi * radius * radius * height - removed_area * 2 * pi * centroid_radius;
}

TetMesh mesh_cylinder(const CylinderShape& shape, real element_size,
                      const std::string& source_name) {
  require_positive(source_name, "radius", shape.radius);
  require_positive(source_name, "height", shape.height);
  const Vec3 axis = unit_direction(source_name, "axis", shape.axis);
  const real r = shape.edge_radius;
  if (!(std::isfinite(r) && r >= 0 && r < std::min(shape.radius, shape.height)))
    fail(source_name,
         "edge radius " + text(r) +
             " m does not fit: it must be at least 0 and below both the "
             "radius and the height (" +
             text(std::min(shape.radius, shape.height)) + " m)",
         "use a smaller edge_radius");
  const auto build = [&] {
    const int cylinder = gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, shape.height, shape.radius);
    if (r == 0) return;
    gmsh::model::occ::synchronize();
    // The top disc's rim: the one curve lying wholly above mid-height (the seam runs from the
    // base to the top, the base circle lies at z = 0).
    gmsh::vectorpair edges;
    gmsh::model::getEntities(edges, 1);
    std::vector<int> rim;
    for (const auto& [dim, tag] : edges) {
      double x0, y0, z0, x1, y1, z1;
      gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
      (void)x0, (void)y0, (void)x1, (void)y1, (void)z1;
      if (z0 > 0.5 * shape.height) rim.push_back(tag);
    }
    gmsh::vectorpair filleted;
    gmsh::model::occ::fillet({cylinder}, rim, {r}, filleted, /*removeVolume=*/true);
  };
  return mesh_solid(build, element_size, {frame_along(axis), shape.base_center},
                    edge_rounded_cylinder_volume(shape.radius, shape.height, r), source_name);
}

TetMesh mesh_sphere(const SphereShape& shape, real element_size, const std::string& source_name) {
  require_positive(source_name, "radius", shape.radius);
  const auto build = [&] { gmsh::model::occ::addSphere(0, 0, 0, shape.radius); };
  return mesh_solid(build, element_size, {Mat3::Identity(), shape.center},
                    4.0 / 3.0 * std::numbers::pi * std::pow(shape.radius, 3), source_name);
}

TetMesh mesh_box(const BoxShape& shape, real element_size, const std::string& source_name) {
  for (int i = 0; i < 3; ++i)
    require_positive(source_name, std::string("size along ") + "xyz"[i], shape.size[i]);
  const Vec3 half = shape.size / 2;
  const auto build = [&] {
    gmsh::model::occ::addBox(-half.x(), -half.y(), -half.z(), shape.size.x(), shape.size.y(),
                             shape.size.z());
  };
  return mesh_solid(build, element_size, {Mat3::Identity(), shape.center}, shape.size.prod(),
                    source_name);
}

TetMesh mesh_fist(const FistShape& shape, real element_size, const std::string& source_name) {
  const char* names[3] = {"width", "height", "depth"};
  for (int i = 0; i < 3; ++i)
    require_positive(source_name, names[i], shape.size[i]);
  require_positive(source_name, "edge radius", shape.edge_radius);
  if (!(2 * shape.edge_radius < shape.size.minCoeff()))
    fail(source_name,
         "edge radius " + text(shape.edge_radius) +
             " m does not fit: it must be below half the "
             "smallest of width, height and depth (" +
             text(shape.size.minCoeff() / 2) + " m)",
         "use a smaller edge_radius or a larger size");
  const Vec3 depth = unit_direction(source_name, "facing", shape.facing);
  const Vec3 up = std::abs(depth.z()) > kVerticalCosine ? Vec3::UnitY() : Vec3::UnitZ();
  const Vec3 height = (up - up.dot(depth) * depth).normalized();
  Mat3 axes;
  axes << height.cross(depth), height, depth;

  const Vec3 half = shape.size / 2;
  const auto build = [&] {
    const int box = gmsh::model::occ::addBox(-half.x(), -half.y(), -half.z(), shape.size.x(),
                                             shape.size.y(), shape.size.z());
    gmsh::model::occ::synchronize();
    gmsh::vectorpair edges;
    gmsh::model::getEntities(edges, 1); // the model holds only the box: its twelve edges
    std::vector<int> curves;
    for (const auto& [dim, tag] : edges)
      curves.push_back(tag);
    gmsh::vectorpair filleted;
    gmsh::model::occ::fillet({box}, curves, {shape.edge_radius}, filleted, /*removeVolume=*/true);
  };
  return mesh_solid(build, element_size, {axes, shape.center},
                    rounded_box_volume(shape.size, shape.edge_radius), source_name);
}

} // namespace blunt
