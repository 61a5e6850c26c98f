// Memory order of the assembled mesh: each part's tetrahedra along a Morton (Z-order) curve of
// their centroids, and the nodes numbered in the order those tetrahedra first use them.
//
// Mesh generators number nodes and elements in the order they create them, which is far from
// spatial: on the 12 mm liver (5,974 tets) half of all element corners fell on a node that the
// other thread owns when elements and nodes were each split in two halves, so every step moved
// most node data between the cores. Along a space-filling curve neighbours in space are
// neighbours in memory: a thread's elements use mostly its own nodes, and one thread's element
// pass reuses the nodes it has just loaded.
//
// The order of a part depends on that part alone (its own bounding box, its own tets, the parts
// before it only through nodes they share), so a settling stage built from a subset of the parts
// numbers the settled parts' nodes in the same relative order as the full model.
#pragma once

#include "model/build/assemble_parts.hpp"

namespace blunt {

// Reorders a.part_tets[p] (every part) and renumbers a.nodes, the tets and a.node_sets. Call
// before anything takes node or element indices (part_nodes, contacts, blocks).
void order_for_locality(Assembly& a);

} // namespace blunt
