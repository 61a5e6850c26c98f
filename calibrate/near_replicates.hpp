// The scatter between near-replicate cases: an error floor under any model of the declared inputs.
//
// Two cases whose declared inputs (the validation set's template parameters: organ mass, impact
// speed, ...) agree within a relative tolerance are near-replicates. A model that sees only
// those inputs, and changes smoothly with them, predicts nearly the same value for both, so the
// difference of their measurements is an error it cannot remove. For one prediction F of two
// measured values a and b, the sum of relative errors |F - a| / |a| + |F - b| / |b| is piecewise
// linear in F and smallest at the value of smaller magnitude, where it is
// |a - b| / max(|a|, |b|). Summed over disjoint pairs and divided by the number of cases, that
// is a floor under the set's mean absolute relative error for every model that gives each pair
// one value, fitted or not. (A pair of the same inputs makes it exact; within a tolerance it
// holds for a model whose prediction moves less across the pair than the measurements do, which
// the report shows beside it from the baseline's own runs.)
#pragma once

#include <cstddef>
#include <vector>

namespace blunt::calibrate {

struct NearReplicatePair {
  size_t first = 0, second = 0; // case indices
  double input_difference = 0;  // the largest relative difference of an input over the pair
  std::vector<double> floor;    // per target: |a - b| / max(|a|, |b|)
};

struct ReplicateFloor {
  std::vector<NearReplicatePair> pairs; // disjoint, the closest inputs first
  std::vector<double> mean_absolute;    // per target: the pairs' floors summed, over all cases
};

// The relative difference |x - y| / max(|x|, |y|) of two inputs (0 when both are 0).
double relative_difference(double x, double y);

// inputs [case][input], measured [case][target]; pairs whose every input differs by at most
// `tolerance` (relative), taken greedily from the closest so that no case is in two pairs.
ReplicateFloor near_replicate_floor(const std::vector<std::vector<double>>& inputs,
                                    const std::vector<std::vector<double>>& measured,
                                    double tolerance);

} // namespace blunt::calibrate
