// The step budget: a run is estimated to take end_time over its first step, and refused before
// it starts when that exceeds [run] max_steps, as the element budget refuses a model too large to
// mesh. An absurd modulus (E = 1e308 gives a first step of 1e-149 us) or end time would otherwise
// start a run that never ends and says nothing.
#pragma once

#include "model/data/case.hpp"
#include "model/data/summary.hpp"

namespace blunt {

// Throws InputError at [run] max_steps when c.run.end_time / s.initial_dt > c.run.max_steps,
// naming the estimate, the first step, the part whose elements set it and the fixes.
void check_step_budget(const Case& c, const ModelSummary& s);

} // namespace blunt
