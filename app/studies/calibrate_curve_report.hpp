// The curves of a calibration (the set's [[compare]] kind = "curve"): per case and curve, the
// ISO/TS 18571 rating and the peak force before (the baseline run), at the full fit and held out
// (the final model's solver runs at the parameters fitted to every case, and to every case but
// this one), and which cases' curves each fit saw. The rating is reported, never fitted
// (docs/calibration.md, "Curves as targets").
#pragma once

#include "app/studies/calibrate_outcome.hpp"
#include "app/studies/calibration_set.hpp"

#include <nlohmann/json.hpp>
#include <ostream>

namespace blunt {

// Nothing (null) when the set has no curve comparison.
nlohmann::ordered_json curves_json(const CalibrationSet& set, const CalibrationOutcome& o);

// A section of calibration.md; nothing when the set has no curve comparison.
void md_curves(std::ostream& md, const CalibrationSet& set, const CalibrationOutcome& o);

} // namespace blunt
