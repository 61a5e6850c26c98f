// Built-in solids for impactors, supports and simple deformable parts: a cylinder, a rectangular
// plate and a rounded fist, built with Gmsh's OpenCASCADE kernel and filled with linear
// tetrahedra at an element size. Every solid is built in its own frame (axis along z, box
// centred on the origin) and then placed by a rotation and a translation of the nodes, so one
// code path orients all three.
#pragma once

#include "model/core/types.hpp"
#include "model/mesh/block_generator.hpp"

#include <string>

namespace blunt {

struct CylinderShape {
  Vec3 base_center = Vec3::Zero(); // centre of the base disc, m
  Vec3 axis = Vec3::UnitZ();       // from the base towards the top; any length but zero
  real radius = 0;                 // m
  real height = 0;                 // m
};

struct BoxShape { // a rectangular plate or block, edges along x, y, z
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Zero(); // edge lengths along x, y, z, m
};

struct SphereShape { // a ball impactor, or the elastic sphere of a Hertz contact
  Vec3 center = Vec3::Zero();
  real radius = 0; // m
};

// A clenched fist as a box with every edge rounded: `size` is (width across the knuckles,
// height, depth from the knuckle face back to the wrist). The knuckle (striking) face is the
// flat face whose outward normal is `facing`; depth runs along `facing`, height along the world
// z axis made normal to `facing` (the world y axis when `facing` is within 1 degree of
// vertical), width along height x depth.
struct FistShape {
  Vec3 center = Vec3::Zero();
  Vec3 size = Vec3::Zero(); // width, height, depth, m
  real edge_radius = 0;     // fillet radius of all twelve edges, m; below half the smallest size
  Vec3 facing = -Vec3::UnitX();
};

// Linear tetrahedra (dense node ids from 0, every tetrahedron positive) with edges of about
// `element_size`, placed in the world. Curved faces are faceted: nodes lie on the exact surface,
// so a convex shape's tetrahedra fall short of its volume by a chord error that shrinks with
// (element_size / radius)^2.
//
// Throws InputError naming `source_name` when a dimension or the element size is not a positive
// number, the axis or facing is zero, the fillet does not fit, Gmsh fails, or the tetrahedra
// fill less than 90 % of the solid's volume (an element size far too coarse for the shape).
TetMesh mesh_cylinder(const CylinderShape& shape, real element_size,
                      const std::string& source_name);
TetMesh mesh_box(const BoxShape& shape, real element_size, const std::string& source_name);
TetMesh mesh_sphere(const SphereShape& shape, real element_size, const std::string& source_name);
TetMesh mesh_fist(const FistShape& shape, real element_size, const std::string& source_name);

// Exact volume of a box of edges a, b, c with every edge rounded at radius r (2r <= each
// edge): the Minkowski sum of an (a-2r, b-2r, c-2r) box and a ball of radius r.
real rounded_box_volume(const Vec3& size, real r);

} // namespace blunt
