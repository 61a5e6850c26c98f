// The element stages of build_model: reference geometry (shape gradients, volumes, lumped
// masses and the per-part summary), the deformable parts' blocks with mass scaling and the
// initial stable step, and the node-corner gather lists.
#pragma once

#include "model/build/assemble_parts.hpp"

#include <vector>

namespace blunt {

// Per part, per tetrahedron: the reference shape gradients and volumes.
struct ReferenceGeometry {
  std::vector<std::vector<tet4::ShapeGradients>> grads;
  std::vector<std::vector<real>> volumes;
};

// From m.x0 (final reference positions): every tetrahedron's gradients and volume (an inverted
// or degenerate one is an InputError), the lumped masses (m.mass, sized to the nodes), each
// part's ascending nodes (a.part_nodes) and its summary (m.summary.parts).
ReferenceGeometry compute_reference_geometry(const Case& c, Assembly& a, Model& m);

// One block per deformable part, in part order, with its topology tets first in the output
// topology; mass scaling to c.run.mass_scaling_dt (the added mass goes to m.mass and the
// summary); m.summary.initial_dt.
void build_blocks(const Case& c, const Assembly& a, ReferenceGeometry& ref, Model& m);

// The node-corner gather lists of every tetrahedron, then of the surface effects (perfusion
// volumes, capsules): each node's corners in ascending order.
void build_gather_lists(Model& m);

} // namespace blunt
