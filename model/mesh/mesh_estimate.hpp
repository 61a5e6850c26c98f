// How many tetrahedra a part will get, known before it is meshed: a case that asks for a billion
// tetrahedra is refused in a millisecond instead of meshing for minutes and running out of
// memory. Blocks are exact; Gmsh meshes are estimated from the volume and the element size.
#pragma once

#include "model/data/case.hpp"

#include <string>

namespace blunt {

// Gmsh's Delaunay tetrahedra (Mesh.MeshSizeMin = Max = h) of a solid of `volume`:
// kGmshTetsPerRegularTet * volume / (h^3 / (6 sqrt 2)), the volume over that of a regular
// tetrahedron of edge h. The factor is calibrated on real meshes (see mesh_estimate.cpp): a
// Delaunay mesh of target edge h holds more, flatter tetrahedra than regular ones of edge h.
double estimated_gmsh_tets(real volume, real element_size);

// 6 tetrahedra per cell.
double block_tets(const BlockSource& block);

// The exact volume of the built-in solid, m^3.
real shape_volume(const ShapeSource& shape);

// Lengths a Gmsh-meshed part may have: a blunt-impact model is far from both ends, and outside
// them Gmsh's geometric tolerance (1e-8 m, Geometry.Tolerance) or the element estimate lose
// meaning. Every dimension and element size of a shape and surface must lie in between.
inline constexpr real kSmallestLength = 1e-6; // 1 um
inline constexpr real kLargestLength = 100;   // m

// Throws InputError naming `source` (the shape's kind) and the shape's key (e.g. "radius") when
// a dimension or the element size of the shape is not a finite length in [kSmallestLength,
// kLargestLength], or the shape is more than 1000 times longer than it is wide.
void check_shape_dimensions(const ShapeSource& shape, const std::string& source);

// Throws InputError naming `source` (e.g. the surface file) and `key` when `what` (e.g. "the
// surface's bounding-box diagonal") is not a finite length in [kSmallestLength, kLargestLength].
void check_length_in_range(const std::string& source, const std::string& key,
                           const std::string& what, real value);

} // namespace blunt
