// The [[history]] stage of build_model: each entry resolved to a node, a part or a constraint.
#pragma once

#include "model/build/assemble_parts.hpp"

namespace blunt {

// Appends one HistoryChannel per c.histories entry. A node history takes the node nearest to
// its point, and refuses a point that lies off the model: one farther from that node than the
// longest edge of the tetrahedra around it. Every point inside a tetrahedron is within its
// longest edge of each of its corners, so any point on or in the model passes, and so does one
// up to one local element size outside it (a point given to the millimetre on a curved
// surface); a point in empty space does not. Needs the constraints and the topology built.
void add_histories(const Case& c, const PartIndex& part_index, Model& m);

} // namespace blunt
