// Boundary cap slivers: tetrahedra with two or more faces on the mesh boundary and all four
// corners on it, flattened over a ridge of the surface mesh (altitude a few percent of the
// longest edge). A volume mesher cannot improve them by moving nodes, since every node is on the
// surface, and one of them sets the stable step of the whole part: in kidney 5 of the Umale set,
// a cap of altitude 0.195 mm under 3.8-6.1 mm edges (ratio 0.032) held the step at 73 ns where
// every other tet allows 423 ns, and the impact crushed it to 25 ns
// (docs/kidney5_time_step.md). Removing the cap makes its two inner faces the boundary; the
// surface moves inward by at most the cap's altitude at one ridge.
#pragma once

#include "model/mesh/block_generator.hpp"

namespace blunt {

// Below this smallest-altitude / longest-edge ratio a boundary cap is a sliver (a regular
// tetrahedron has 0.816; Gmsh's interior tets in the organ meshes stay above about 0.15).
inline constexpr real cap_sliver_ratio = 0.1;

// Removes the cap slivers (repeating while removals expose new ones, never emptying the mesh)
// and the nodes left without a tetrahedron, renumbering the rest in their order. Returns the
// number of tetrahedra removed.
long remove_cap_slivers(TetMesh& mesh, real ratio = cap_sliver_ratio);

} // namespace blunt
