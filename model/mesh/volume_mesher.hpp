// Tetrahedral meshes of closed organ surfaces, through Gmsh: the surface is split into patches
// Gmsh can parametrize, re-meshed at the element size, and filled with tetrahedra (Delaunay by
// default, see TetAlgorithm in gmsh_tets.hpp).
#pragma once

#include "model/core/types.hpp"
#include "model/io/surface_reader.hpp"
#include "model/mesh/block_generator.hpp"
#include "model/mesh/gmsh_tets.hpp"

#include <string>

namespace blunt {

// Linear tetrahedra filling `surface` (SI coordinates, one closed, manifold, consistently
// oriented piece; an inward surface is flipped first) with edges of about `element_size`.
// Nodes are numbered densely from 0; every tetrahedron is positively oriented. The boundary of
// the result is a re-meshed approximation of the surface, not the surface's own triangles: the
// volume differs from the surface's by a discretization error that shrinks with element_size.
//
// Throws InputError naming `source_name` when the surface is not closed (require_closed_manifold),
// has more than one piece, the element size is not a positive number, Gmsh fails, or the
// tetrahedra fill less than 90 % or more than 110 % of the surface's volume.
TetMesh mesh_volume(const TriangleSurface& surface, real element_size,
                    const std::string& source_name,
                    TetAlgorithm algorithm = TetAlgorithm::Delaunay);

// Scales `surface` uniformly about the centroid of the solid it encloses so that density times
// the enclosed volume equals target_mass; returns the length factor. The surface must be
// closed and consistently oriented (either way round). Throws InputError naming `source_name`
// when it is not, or when density or target_mass is not a positive number.
real scale_to_mass(TriangleSurface& surface, real density, real target_mass,
                   const std::string& source_name = "");

} // namespace blunt
