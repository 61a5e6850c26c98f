// OpenMP loops below this many iterations run on one thread: their fork/join costs more than
// the work. This changes no result: every loop writes disjoint slots and sums in a fixed order.
#pragma once

#include "model/core/types.hpp"

namespace blunt {
inline constexpr index_t parallel_threshold = 1024;
}
