// Node loops (velocities, positions) below this many nodes run on one thread: their fork/join
// costs more than the work. The element pass does not use it: it runs over fixed chunks of
// elements across all blocks (model/solver/element_forces.hpp), so many small parts share the
// threads like one large block. Nothing here changes a result: every loop writes disjoint slots
// and sums in a fixed order.
#pragma once

#include "model/core/types.hpp"

namespace blunt {
inline constexpr index_t parallel_threshold = 1024;
}
