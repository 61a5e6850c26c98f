// A curve comparison evaluated for one run: the simulated curve from histories.csv (the force
// channel, its sign or projection, the SAE J211 filter, against time or the travel since first
// contact), rated against the row's test mean by ISO/TS 18571 (calibrate/curve_rating.hpp), with
// both peaks and the share of the simulated curve inside the test corridor.
#pragma once

#include "app/case/csv_table.hpp"
#include "app/studies/validation_curve_set.hpp"

#include <optional>
#include <string>

namespace blunt {

struct CurveOutcome {
  calibrate::IsoRating rating;
  double measured_peak = 0, simulated_peak = 0; // N
  double shift = 0;                             // the phase shift in the abscissa's unit (s or m)
  std::optional<double> share_inside;           // of the corridor; none without a corridor
  double start = 0, end = 0;                    // the evaluation interval used
  calibrate::Curve simulated;                   // for the plot (SI)
};

struct CurveEvaluation {
  std::optional<CurveOutcome> outcome; // none: not rated (the note says why)
  std::string note;
};

// The simulated curve in SI: force against time or deflection. Throws InputError naming
// histories.csv when a column is missing.
calibrate::Curve simulated_curve(const CurveComparison& c, const CsvTable& histories);

CurveEvaluation evaluate_curve(const CurveComparison& c, const MeasuredCurves& measured,
                               const CsvTable& histories);

} // namespace blunt
