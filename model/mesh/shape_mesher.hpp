// Built-in solids for impactors, supports and simple deformable parts: a cylinder, a rectangular
// plate and a rounded fist, built with Gmsh's OpenCASCADE kernel and filled with linear
// tetrahedra at an element size. Every solid is built in its own frame (axis along z, box
// centred on the origin) and then placed by a rotation and a translation of the nodes, so one
// code path orients all three.
#pragma once

#include "model/data/shapes.hpp"
#include "model/mesh/block_generator.hpp"

#include <string>

namespace blunt {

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
// The volume of a cylinder whose top edge is rounded with radius r.
real edge_rounded_cylinder_volume(real radius, real height, real r);

} // namespace blunt
