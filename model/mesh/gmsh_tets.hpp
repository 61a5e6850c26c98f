// The steps every Gmsh-based mesh generator in blunt shares (volume_mesher: organ surfaces,
// shape_mesher: OpenCASCADE solids): the 3D mesh options, and reading the linear tetrahedra of
// the current Gmsh model back as a TetMesh. Call them inside a GmshSession.
#pragma once

#include "model/core/types.hpp"
#include "model/mesh/block_generator.hpp"

#include <string>

namespace blunt {

// Gmsh's 3D algorithms. Delaunay (Mesh.Algorithm3D = 1) gives the same mesh on every call.
// HXT (10, Gmsh's parallel Delaunay, run single-threaded here) is faster on fine meshes but, in
// Gmsh 4.8, not repeatable within one process: its Gmsh glue orders the boundary nodes by
// pointer (std::set<MVertex*>), so the second call on the same surface can give another mesh.
enum class TetAlgorithm { Delaunay, Hxt };

// Edges of about `element_size` everywhere (Mesh.MeshSizeMin = Max), the 3D algorithm, one
// thread.
void set_tet_mesh_options(real element_size, TetAlgorithm algorithm);

// gmsh::model::mesh::generate(3), with Gmsh's errors logged instead of thrown while it meshes;
// the first error logged is then thrown as std::string, as Gmsh's own errors are. Gmsh 4.8
// meshes the surfaces inside an OpenMP parallel region, where an error thrown (the API's
// General.AbortOnError = 2) cannot be caught and aborts the process (exit 134): a 10 mm x 1e30 mm
// plate did.
void generate_tet_mesh();

// The 4-node tetrahedra of the current model, nodes numbered densely from 0 in ascending Gmsh
// tag order (nodes no tetrahedron uses are dropped), every tetrahedron turned positive (Gmsh's
// own orientation convention is not relied upon), boundary cap slivers removed (cap_slivers.hpp).
// Throws InputError naming `source` when there are none or some are flat (zero volume to
// rounding).
TetMesh extract_tets(const std::string& source);

// The text of an error Gmsh threw (Gmsh 4.8 throws std::string), or its last logged error when
// the thrown string is empty.
std::string gmsh_error_text(const std::string& thrown);

// Sum of the (signed) tetrahedron volumes.
real mesh_volume_of(const TetMesh& mesh);

} // namespace blunt
