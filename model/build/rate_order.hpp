// Memory order for multi-rate stepping ([run] subcycling): each part's tetrahedra grouped by the
// bin they will most likely step in (model/solver/rate_bins.hpp), in their locality order within
// a group. The solver evaluates a bin's elements in chunks of contiguous elements of one block;
// in locality order alone the bins alternate along the curve, and on the coarse torso the chunks
// of the slow bins averaged 2-5 elements, too short for the batch kernel.
//
// The grouping is a guess from the reference geometry (each element's stable step with mass
// scaling, its nodes' smallest bin, without the contact participants the run adds); the run
// bins from the elements' own steps whatever the order, so a wrong guess costs time, never
// accuracy.
#pragma once

#include "model/build/assemble_parts.hpp"

namespace blunt {

// Reorders a.part_tets[p] of every deformable part (stable within a bin). Call after
// order_for_locality and before anything takes element indices (contacts, blocks); does
// nothing unless c.run.subcycling.
void order_by_rate(const Case& c, const Model& m, Assembly& a);

} // namespace blunt
