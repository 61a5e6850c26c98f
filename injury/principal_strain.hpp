// Principal logarithmic (Hencky) strains for the injury criteria.
//
// The strain of one deformation gradient, max_principal_log_strain(F) and
// principal_log_strains(F) (largest first), lives in model/core because the solver's failure
// criterion (element erosion) needs the same number and model/ may not depend on injury/; one
// definition keeps "the element eroded" and "the injury report's strain crossed the threshold"
// from ever disagreeing.
//
// Why log strain: LS-DYNA reports solid strain as the time integral of the rate of deformation
// D, and the tissue thresholds in the literature are quoted in those numbers. In a motion with
// fixed principal axes (uniaxial stretch, the usual material test) that integral is exactly
// ln(lambda); in general it depends on the path, while ln(lambda) depends on F alone.
#pragma once

#include "injury/strain_measure.hpp"
#include "model/core/principal_strain.hpp"
#include "model/data/frame.hpp"

#include <vector>

namespace blunt {

// Max principal strain (in `measure`, strain_measure.hpp) of every tet of a frame, from its
// reference and current node positions (F of a linear tet is uniform), so criteria and figures
// run on any saved frame. Throws std::invalid_argument when the frame's positions do not match
// the topology.
std::vector<real> max_principal_strain_per_tet(const FrameTopology& topology, const Frame& frame,
                                               StrainMeasure measure = StrainMeasure::log);

} // namespace blunt
