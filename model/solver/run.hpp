// The solver's entry point: run a built Model to its end time, handing frames and histories to
// an observer.
#pragma once

#include "model/data/model.hpp"
#include "model/data/observer.hpp"
#include "model/data/summary.hpp"

namespace blunt {

// Runs to the case's end time. Frames are pushed at the frame interval (first and last always),
// history rows at the history interval. An unstable run (inverted element, NaN, energy blow-up)
// pushes the frame at the time of failure, then returns with completed = false.
RunStatistics run_model(const Model& m, Observer& observer);

} // namespace blunt
