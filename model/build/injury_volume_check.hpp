// [injury] against the model as meshed: the guarded criterion's min_injured_volume must fit in the
// organ (a volume larger than the organ makes the guarded injury impossible, which reads as "not
// injured" without a word).
#pragma once

#include "model/data/case.hpp"
#include "model/data/summary.hpp"

namespace blunt {

// Throws InputError at injury.min_injured_volume when it exceeds the organ's meshed volume.
void check_injured_volume_fits_the_organ(const Case& c, const ModelSummary& s);

} // namespace blunt
