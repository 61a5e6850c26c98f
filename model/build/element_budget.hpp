// The element budget: every part's tetrahedra counted (blocks, mesh files) or estimated (shapes,
// surfaces: from the volume and the element size) before any part is meshed, and the model
// refused when the total exceeds [run] max_elements.
#pragma once

#include "model/build/assemble_parts.hpp"

#include <vector>

namespace blunt {

struct PartElementEstimate {
  double elements = 0; // tetrahedra
  bool exact = false;  // counted (block, mesh file) rather than estimated (shape, surface)
  real volume = 0;     // m^3, the solid's volume the estimate comes from (0 when exact)
  double bytes = 0;    // memory of the model and solver state for these tetrahedra
};

// One per part of `c`, in order. `m` holds the parts and materials.
std::vector<PartElementEstimate> estimate_part_elements(const Case& c, const Model& m,
                                                        const PartInputs& inputs);

// Throws InputError when the estimates add up to more than c.run.max_elements: the message
// names the largest part, its estimate, the model's total and its memory, and the fix (a
// coarser element size, or a higher max_elements).
void check_element_budget(const Case& c, const std::vector<PartElementEstimate>& estimates);

// Bytes the Model and SolverState hold per tetrahedron of a part of material `mat` (see the
// count in element_budget.cpp).
double bytes_per_tet(const Material& mat);

} // namespace blunt
