// The build stage of the effects on a part's boundary (model/data/surface_effects.hpp): each
// [[perfusion]] becomes a PressurisedVolume and each [[capsule]] a MembraneSet on the boundary
// faces of its part's tetrahedra, with corner slots after the tetrahedra's; a capsule's mass
// joins the nodes. Call after build_blocks and before build_gather_lists.
#pragma once

#include "model/build/assemble_parts.hpp"

namespace blunt {

void build_surface_effects(const Case& c, const PartIndex& parts, const Assembly& a, Model& m);

} // namespace blunt
