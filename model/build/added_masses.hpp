// [[added_mass]]: mass without stiffness on selected nodes (model/data/case.hpp AddedMassCase).
#pragma once

#include "model/build/node_selection.hpp"

namespace blunt {

// Adds each entry's mass to its selected deformable nodes in proportion to their own physical
// mass, and books it in the summary. Throws InputError when a selection holds no deformable
// node with mass.
void add_masses(const Case& c, const NodeSelector& selector, Model& m);

} // namespace blunt
