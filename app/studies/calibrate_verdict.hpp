// The decision of a calibration and the sentences of its verdict: each candidate compared with
// the model it extends (calibrate/effect_selection.hpp), the winner checked for a bias, a
// parameter at a bound and a covariate its residual still follows, and what the verdict adds
// about the candidates set aside, the targets no model predicts and the scaling.
#pragma once

#include "app/studies/calibrate_outcome.hpp"

#include <string>
#include <vector>

namespace blunt {

// Compares each of `candidates` with the model `base` and decides: o.chosen, o.partial,
// o.unexplained and o.verdict. With no candidate, the verdict says that nothing was added.
void select_candidate(CalibrationOutcome& o, const std::vector<size_t>& candidates, size_t base);

// The selection's winner, checked at once: a winner whose held-out residual still follows a
// covariate or whose parameter sits at a bound becomes a partial explanation (o.partial).
void check_chosen(CalibrationOutcome& o);

// A sentence naming the candidates set aside because a designed run failed; empty if none.
std::string set_aside(const CalibrationOutcome& o);

// A sentence per target and scaling covariate where the final model scales unlike the data.
std::string scaling_mismatch(const CalibrationOutcome& o);

// A sentence per target that `m`, held out, predicts no better than no model at all.
std::string against_no_model(const CalibrationOutcome& o, const CalibrationModel& m);

} // namespace blunt
